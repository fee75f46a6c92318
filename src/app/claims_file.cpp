#include "cartpole/app/claims_file.h"

#include <algorithm>
#include <cmath>

#include <toml++/toml.h>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/toml_nesting.h"

namespace cartpole {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::string metric_keys() {
  std::vector<std::string> keys;
  for (const MetricInfo& m : metric_table()) keys.emplace_back(m.key);
  return joined(keys);
}

// Reads one [[claim]] table, naming it in every error.
class ClaimReader {
 public:
  ClaimReader(const toml::table& table, std::string origin, std::size_t index)
      : table_(table), origin_(std::move(origin)), where_("claim " + std::to_string(index)) {}

  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(origin_ + ": " + where_ + ": " + key + ": " + what);
  }

  bool has(const char* key) const { return table_.contains(key); }

  std::string text(const char* key, bool required) {
    seen_.emplace_back(key);
    const toml::node* node = table_.get(key);
    if (node == nullptr) {
      if (required) fail(key, "missing (a string)");
      return {};
    }
    const auto* s = node->as_string();
    if (s == nullptr || s->get().empty()) fail(key, "must be a non-empty string");
    return s->get();
  }

  std::optional<double> number(const char* key, double lo, double hi, const char* range) {
    seen_.emplace_back(key);
    const toml::node* node = table_.get(key);
    if (node == nullptr) return std::nullopt;
    std::optional<double> v;
    if (const auto* f = node->as_floating_point()) v = f->get();
    if (const auto* i = node->as_integer()) v = static_cast<double>(i->get());
    if (!v || !std::isfinite(*v) || *v < lo || *v >= hi) fail(key, std::string("must be a number in ") + range);
    return v;
  }

  MetricId metric(const toml::node& node) const {
    const auto* s = node.as_string();
    const MetricInfo* m = s != nullptr ? find_metric(s->get()) : nullptr;
    if (m == nullptr) {
      fail("metric", (s != nullptr ? "\"" + s->get() + "\" is not a metric" : std::string("must be a metric's key")) +
                         " (allowed: " + metric_keys() + ")");
    }
    return m->id;
  }

  std::vector<MetricId> metrics(bool list_allowed) {
    seen_.emplace_back("metric");
    const toml::node* node = table_.get("metric");
    if (node == nullptr) fail("metric", "missing (allowed: " + metric_keys() + ")");
    std::vector<MetricId> out;
    if (const auto* list = node->as_array()) {
      if (!list_allowed) fail("metric", "a bound takes one metric, not a list");
      if (list->empty()) fail("metric", "an empty list (allowed: " + metric_keys() + ")");
      for (const toml::node& item : *list) out.push_back(metric(item));
    } else {
      out.push_back(metric(*node));
    }
    return out;
  }

  void only_known(const std::string& kind) const {
    for (const auto& [key, value] : table_) {
      const std::string k(key.str());
      if (std::find(seen_.begin(), seen_.end(), k) == seen_.end()) {
        fail(k, "not a key of a " + kind + " claim (allowed: " + joined(seen_) + ")");
      }
    }
  }

  void name(const std::string& n) { where_ += " (\"" + n + "\")"; }

 private:
  const toml::table& table_;
  std::string origin_;
  std::string where_;
  std::vector<std::string> seen_;
};

Claim read_claim(const toml::table& table, const std::string& origin, std::size_t index) {
  ClaimReader r(table, origin, index);
  Claim c;
  c.name = r.text("name", true);
  r.name(c.name);
  c.plant = r.text("plant", false);
  const bool estimation = r.has("check");
  const bool comparison = r.has("better") || r.has("than");
  std::string kind;
  if (estimation) {
    kind = "estimation";
    c.kind = ClaimKind::kEstimation;
    if (const std::string check = r.text("check", true); check != "estimation") {
      r.fail("check", "\"" + check + "\" is not a check (allowed: estimation)");
    }
    c.controller = r.text("controller", true);
    c.floor_factor = r.number("floor_factor", 1e-12, 1e12, "(0, 1e12)").value_or(c.floor_factor);
    c.ratio = r.number("ratio", 1e-12, 1e12, "(0, 1e12)").value_or(c.ratio);
  } else if (comparison) {
    kind = "comparison";
    c.kind = ClaimKind::kComparison;
    c.metrics = r.metrics(true);
    c.better = r.text("better", true);
    c.than = r.text("than", true);
    if (c.better == c.than) r.fail("than", "names the same controller as better (\"" + c.better + "\")");
    c.by = r.number("by", 0.0, 1.0, "[0, 1)").value_or(0.0);
    c.tie = r.number("tie", 0.0, 1.0, "[0, 1)").value_or(0.0);
  } else {
    kind = "bound";
    c.kind = ClaimKind::kBound;
    if (!r.has("controller")) {
      r.fail("controller", "missing: a claim is a bound (controller, metric, below or above), a comparison "
                           "(metric, better, than) or a check (check = \"estimation\", controller)");
    }
    c.controller = r.text("controller", true);
    c.metrics = r.metrics(false);
    c.below = r.number("below", -1e300, 1e300, "(-1e300, 1e300)");
    c.above = r.number("above", -1e300, 1e300, "(-1e300, 1e300)");
    if (c.below.has_value() == c.above.has_value()) r.fail("below", "a bound takes exactly one of below and above");
  }
  r.only_known(kind);
  return c;
}

}  // namespace

ClaimSet parse_claims(std::string_view toml_text, const std::string& origin) {
  check_toml_nesting(toml_text, origin);
  toml::table root;
  try {
    root = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " + std::string(e.description()));
  }
  ClaimSet set;
  set.source = origin;
  for (const auto& [key, value] : root) {
    const std::string k(key.str());
    const auto text = [&](std::string& into) {
      const auto* s = value.as_string();
      if (s == nullptr) throw InputError(origin + ": " + k + ": must be a string");
      into = s->get();
    };
    if (k == "title") {
      text(set.title);
    } else if (k == "description") {
      text(set.description);
    } else if (k == "holds") {
      text(set.holds);
    } else if (k == "fails") {
      text(set.fails);
    } else if (k != "claim") {
      throw InputError(origin + ": " + k + ": not a key of a claims file (allowed: title, description, holds, fails, "
                       "[[claim]])");
    }
  }
  const toml::node* claims = root.get("claim");
  const toml::array* list = claims != nullptr ? claims->as_array() : nullptr;
  if (list == nullptr || list->empty()) {
    throw InputError(origin + ": claim: no [[claim]] tables (a claims file lists at least one)");
  }
  for (std::size_t i = 0; i < list->size(); ++i) {
    const toml::table* t = (*list)[i].as_table();
    if (t == nullptr) throw InputError(origin + ": claim " + std::to_string(i + 1) + ": must be a [[claim]] table");
    Claim c = read_claim(*t, origin, i + 1);
    for (const Claim& earlier : set.claims) {
      if (earlier.name == c.name) {
        throw InputError(origin + ": claim " + std::to_string(i + 1) + ": name: \"" + c.name +
                         "\" is used twice (each claim is reported under its own name)");
      }
    }
    set.claims.push_back(std::move(c));
  }
  return set;
}

ClaimSet read_claims_file(const std::string& path) { return parse_claims(read_file(path), path); }

void check_claims_against(const ClaimSet& set, const std::vector<std::string>& controllers,
                          const std::vector<std::string>& plants) {
  for (std::size_t i = 0; i < set.claims.size(); ++i) {
    const Claim& c = set.claims[i];
    const std::string where = set.source + ": claim " + std::to_string(i + 1) + " (\"" + c.name + "\"): ";
    const auto check = [&](const char* key, const std::string& name, const std::vector<std::string>& allowed,
                           const char* what) {
      if (name.empty() || std::find(allowed.begin(), allowed.end(), name) != allowed.end()) return;
      throw InputError(where + key + ": \"" + name + "\" is not one of the " + what + " compared (allowed: " +
                       joined(allowed) + ")");
    };
    check("controller", c.controller, controllers, "controllers");
    check("better", c.better, controllers, "controllers");
    check("than", c.than, controllers, "controllers");
    check("plant", c.plant, plants, "plants");
  }
}

}  // namespace cartpole
