#include "urdf_prescan.h"

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string_view>
#include <map>
#include <set>

#include <tinyxml.h>

#include "cartpole/base/errors.h"

namespace cartpole {

namespace {

// Length of the well-formed UTF-8 sequence at text[i], 0 when there is none
// (RFC 3629 table 3-7: no overlong forms, surrogates or code points past
// U+10FFFF; a sequence cut short by the end of the text is malformed).
std::size_t utf8_sequence_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80;  // allowed range of the second byte
  unsigned char high = 0xBF;
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // overlong
    if (lead == 0xED) high = 0x9F;  // surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;   // overlong
    if (lead == 0xF4) high = 0x8F;  // past U+10FFFF
  } else {
    return 0;  // a continuation byte, C0, C1 or F5..FF
  }
  if (text.size() - i < length) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  }
  return length;
}

}  // namespace

void check_urdf_text(const std::string& xml, const std::string& origin) {
  std::size_t elements = 0;
  for (std::size_t i = 0; i < xml.size();) {
    if (xml[i] == '<' && (i + 1 == xml.size() || (xml[i + 1] != '/' && xml[i + 1] != '!' && xml[i + 1] != '?')) &&
        ++elements > kMaxUrdfElements) {
      throw InputError(origin + ": not a valid URDF: more than " + std::to_string(kMaxUrdfElements) +
                       " elements (a cart-pole has tens; deeper nesting would overflow the XML parser's stack)");
    }
    if (xml[i] == '\0') {
      throw InputError(origin + ": not a valid URDF: a NUL byte at byte offset " + std::to_string(i));
    }
    const std::size_t length = utf8_sequence_length(xml, i);
    if (length == 0) {
      throw InputError(origin + ": not a valid URDF: not UTF-8 text (malformed sequence at byte offset " +
                       std::to_string(i) + ")");
    }
    i += length;
  }
}

namespace {

// Every element of the document, depth first, without recursion (the
// nesting depth is the input's to choose).
void check_attributes(const TiXmlDocument& doc, const std::string& origin) {
  const TiXmlNode* node = doc.FirstChild();
  while (node != nullptr) {
    if (const TiXmlElement* e = node->ToElement(); e != nullptr) {
      for (const TiXmlAttribute* a = e->FirstAttribute(); a != nullptr; a = a->Next()) {
        if (std::strchr(a->Value(), '%') != nullptr) {
          throw InputError(origin + ": not a valid URDF: attribute '" + a->Name() + "' of <" + e->Value() +
                           "> holds a '%' (urdfdom would read it as a printf directive)");
        }
      }
    }
    if (node->FirstChild() != nullptr) {
      node = node->FirstChild();
      continue;
    }
    while (node != nullptr && node->NextSibling() == nullptr) node = node->Parent();
    if (node != nullptr) node = node->NextSibling();
  }
}

void check_joint_tree(const TiXmlElement* robot, const std::string& origin) {
  std::map<std::string, std::string> parent_of;  // child link -> parent link
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* p = parent != nullptr ? parent->Attribute("link") : nullptr;
    const char* c = child != nullptr ? child->Attribute("link") : nullptr;
    if (p == nullptr || c == nullptr) continue;  // urdfdom reports it
    if (!parent_of.emplace(c, p).second) {
      throw InputError(origin + ": not a valid URDF: link '" + std::string(c) + "' is the child of two joints");
    }
  }
  for (const auto& entry : parent_of) {
    std::set<std::string> seen{entry.first};
    for (std::string link = entry.second;; ) {
      if (!seen.insert(link).second) {
        throw InputError(origin + ": not a valid URDF: the joints form a cycle through link '" + link + "'");
      }
      const auto up = parent_of.find(link);
      if (up == parent_of.end()) break;  // reached the root
      link = up->second;
    }
  }
}

// Whether `text` (surrounding blanks allowed) is a finite number.
bool finite_number(std::string_view text) {
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.front()))) text.remove_prefix(1);
  while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  double value = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size() && std::isfinite(value);
}

// Each link's mass and inertia as written: urdfdom reads "nan", "inf" or
// "abc" as 0, which the truth's checks would then report as "0 kg".
void check_inertial_numbers(const TiXmlElement* robot, const std::string& origin) {
  for (const TiXmlElement* link = robot->FirstChildElement("link"); link != nullptr;
       link = link->NextSiblingElement("link")) {
    const TiXmlElement* inertial = link->FirstChildElement("inertial");
    if (inertial == nullptr) continue;
    const char* name = link->Attribute("name");
    const std::string who = "link '" + std::string(name != nullptr ? name : "") + "' ";
    if (const TiXmlElement* mass = inertial->FirstChildElement("mass"); mass != nullptr) {
      const char* value = mass->Attribute("value");
      if (value != nullptr && !finite_number(value)) {
        throw InputError(origin + ": " + who + "mass is \"" + value + "\" kg; allowed: finite and > 0");
      }
    }
    if (const TiXmlElement* inertia = inertial->FirstChildElement("inertia"); inertia != nullptr) {
      for (const char* key : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
        const char* value = inertia->Attribute(key);
        if (value != nullptr && !finite_number(value)) {
          throw InputError(origin + ": " + who + "inertia " + key + " is \"" + value + "\" kg m^2; allowed: finite");
        }
      }
    }
  }
}

}  // namespace

void prescan_urdf(const std::string& xml, const std::string& origin) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return;
  check_attributes(doc, origin);
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return;
  check_joint_tree(robot, origin);
  check_inertial_numbers(robot, origin);
}

}  // namespace cartpole
