#include "urdf_prescan.h"

#include <map>
#include <set>

#include <tinyxml.h>

#include "cartpole/base/errors.h"

namespace cartpole {

void prescan_urdf_joints(const std::string& xml, const std::string& origin) {
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) return;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) return;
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

}  // namespace cartpole
