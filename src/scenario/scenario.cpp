#include "cartpole/scenario/scenario.h"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include <toml++/toml.h>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "scenario_schema.h"

namespace cartpole {

namespace {

std::string join(std::initializer_list<std::string_view> names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += '"';
    out += n;
    out += '"';
  }
  return out;
}

std::string table_of(const std::string& key) {
  const std::size_t dot = key.rfind('.');
  return dot == std::string::npos ? std::string{} : key.substr(0, dot);
}

// All schema keys, for unknown-key messages.
class KeyCollector final : public FieldVisitor {
 public:
  std::vector<std::string> keys;
  void real(const std::string& k, double&, const Range&, std::string_view) override { keys.push_back(k); }
  void integer(const std::string& k, std::uint64_t&) override { keys.push_back(k); }
  void choice(const std::string& k, int&, std::initializer_list<std::string_view>) override {
    keys.push_back(k);
  }
  void text(const std::string& k, std::string&) override { keys.push_back(k); }
};

std::vector<std::string> schema_keys() {
  Scenario defaults;
  KeyCollector collector;
  visit_scenario(defaults, collector);
  return collector.keys;
}

std::string unknown_key_message(const std::string& key) {
  const std::string table = table_of(key);
  std::string siblings;
  for (const std::string& k : schema_keys()) {
    if (table_of(k) == table) siblings += (siblings.empty() ? "" : ", ") + k.substr(table.size() + 1);
  }
  if (siblings.empty()) {
    std::set<std::string> tables;
    for (const std::string& k : schema_keys()) tables.insert(k.substr(0, k.find('.')));
    for (const std::string& t : tables) siblings += (siblings.empty() ? "" : ", ") + t;
    return "unknown key '" + key + "'; the tables are " + siblings;
  }
  return "unknown key '" + key + "'; keys of [" + table + "] are " + siblings;
}

// Reads each schema key from a parsed TOML table.
class TomlReader final : public FieldVisitor {
 public:
  TomlReader(const toml::table& root, const std::string& origin) : root_(root), origin_(origin) {}

  std::set<std::string> seen;

  void real(const std::string& key, double& value, const Range& range, std::string_view) override {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    if (const auto* f = node->as_floating_point()) {
      value = f->get();
    } else if (const auto* i = node->as_integer()) {
      value = static_cast<double>(i->get());
    } else {
      fail(key, "must be " + range.describe() + ", got a " + type_name(*node));
    }
    if (!range.contains(value)) fail(key, "= " + format_toml_float(value) + ": must be " + range.describe());
  }

  void integer(const std::string& key, std::uint64_t& value) override {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto* i = node->as_integer();
    if (i == nullptr || i->get() < 0) {
      fail(key, "must be an integer in [0, 9223372036854775807], got " +
                    (i ? std::to_string(i->get()) : std::string("a ") + type_name(*node)));
    }
    value = static_cast<std::uint64_t>(i->get());
  }

  void choice(const std::string& key, int& index, std::initializer_list<std::string_view> names) override {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto* s = node->as_string();
    if (s == nullptr) fail(key, "must be one of " + join(names) + ", got a " + type_name(*node));
    int i = 0;
    for (std::string_view n : names) {
      if (n == s->get()) {
        index = i;
        return;
      }
      ++i;
    }
    fail(key, "= \"" + s->get() + "\": must be one of " + join(names));
  }

  void text(const std::string& key, std::string& value) override {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto* s = node->as_string();
    if (s == nullptr) fail(key, "must be a string, got a " + type_name(*node));
    value = s->get();
  }

 private:
  const toml::node* find(const std::string& key) {
    const toml::node* node = root_.at_path(key).node();
    if (node != nullptr) seen.insert(key);
    return node;
  }
  static std::string type_name(const toml::node& node) {
    switch (node.type()) {
      case toml::node_type::string: return "string";
      case toml::node_type::boolean: return "boolean";
      case toml::node_type::table: return "table";
      case toml::node_type::array: return "array";
      case toml::node_type::integer: return "integer";
      case toml::node_type::floating_point: return "float";
      default: return "date/time";
    }
  }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const {
    throw InputError(origin_ + ": " + key + " " + what);
  }

  const toml::table& root_;
  const std::string& origin_;
};

void collect_leaves(const toml::table& table, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [name, node] : table) {
    const std::string key = prefix.empty() ? std::string(name.str()) : prefix + "." + std::string(name.str());
    if (const auto* sub = node.as_table()) {
      collect_leaves(*sub, key, out);
    } else {
      out.push_back(key);
    }
  }
}

// Sets one key from the text of --set KEY=VALUE.
class OverrideWriter final : public FieldVisitor {
 public:
  OverrideWriter(const std::string& key, const std::string& value) : key_(key), value_(value) {}
  bool matched = false;

  void real(const std::string& key, double& value, const Range& range, std::string_view) override {
    if (key != key_) return;
    matched = true;
    double parsed = 0.0;
    const char* end = value_.data() + value_.size();
    const auto result = std::from_chars(value_.data(), end, parsed);
    if (value_.empty() || result.ec != std::errc() || result.ptr != end) {
      fail("is not a number: must be " + range.describe());
    }
    if (!range.contains(parsed)) fail("must be " + range.describe());
    value = parsed;
  }
  void integer(const std::string& key, std::uint64_t& value) override {
    if (key != key_) return;
    matched = true;
    std::int64_t parsed = 0;
    const char* end = value_.data() + value_.size();
    const auto result = std::from_chars(value_.data(), end, parsed);
    if (value_.empty() || result.ec != std::errc() || result.ptr != end || parsed < 0) {
      fail("must be an integer in [0, 9223372036854775807]");  // TOML's integer range
    }
    value = static_cast<std::uint64_t>(parsed);
  }
  void choice(const std::string& key, int& index, std::initializer_list<std::string_view> names) override {
    if (key != key_) return;
    matched = true;
    int i = 0;
    for (std::string_view n : names) {
      if (n == value_) {
        index = i;
        return;
      }
      ++i;
    }
    fail("must be one of " + join(names));
  }
  void text(const std::string& key, std::string& value) override {
    if (key != key_) return;
    matched = true;
    value = value_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("--set " + key_ + "=" + value_ + ": " + what);
  }
  std::string key_;
  std::string value_;
};

// Writes every key as TOML, one [table] block per table in schema order.
class TomlWriter final : public FieldVisitor {
 public:
  std::ostringstream out;

  void real(const std::string& key, double& value, const Range&, std::string_view unit) override {
    line(key, format_toml_float(value), unit);
  }
  void integer(const std::string& key, std::uint64_t& value) override {
    line(key, std::to_string(value), {});
  }
  void choice(const std::string& key, int& index, std::initializer_list<std::string_view> names) override {
    std::string quoted(1, '"');
    quoted.append(*(names.begin() + index));
    quoted.push_back('"');
    line(key, quoted, join(names));
  }
  void text(const std::string& key, std::string& value) override {
    std::string quoted = "\"";
    for (char c : value) {
      if (c == '"' || c == '\\') quoted += '\\';
      quoted += c;
    }
    line(key, quoted + "\"", {});
  }

 private:
  void line(const std::string& key, const std::string& value, std::string_view comment) {
    const std::string table = table_of(key);
    if (table != current_table_) {
      out << (current_table_.empty() && out.tellp() == 0 ? "" : "\n") << "[" << table << "]\n";
      current_table_ = table;
    }
    out << key.substr(table.size() + 1) << " = " << value;
    if (!comment.empty()) out << "  # " << comment;
    out << '\n';
  }
  std::string current_table_;
};

}  // namespace

std::string_view to_string(PlantKind kind) {
  switch (kind) {
    case PlantKind::kPaper: return "paper";
    case PlantKind::kExact: return "exact";
    case PlantKind::kBullet: return "bullet";
    case PlantKind::kDoubleIntegrator: return "double-integrator";
  }
  return "?";
}

std::string_view to_string(ControllerKind kind) {
  switch (kind) {
    case ControllerKind::kAftsmcDo: return "aftsmc-do";
    case ControllerKind::kAfotvsmc: return "afotvsmc";
    case ControllerKind::kPassive: return "passive";
    case ControllerKind::kOpenLoop: return "open-loop";
  }
  return "?";
}

PlantKind parse_plant_kind(std::string_view name) {
  for (PlantKind k : {PlantKind::kPaper, PlantKind::kExact, PlantKind::kBullet,
                     PlantKind::kDoubleIntegrator}) {
    if (to_string(k) == name) return k;
  }
  throw InputError("--plant " + std::string(name) +
                   ": must be one of \"paper\", \"exact\", \"bullet\", \"double-integrator\"");
}

ControllerKind parse_controller_kind(std::string_view name) {
  for (ControllerKind k : {ControllerKind::kAftsmcDo, ControllerKind::kAfotvsmc,
                           ControllerKind::kPassive, ControllerKind::kOpenLoop}) {
    if (to_string(k) == name) return k;
  }
  throw InputError("--controller " + std::string(name) +
                   ": must be one of \"aftsmc-do\", \"afotvsmc\", \"passive\", \"open-loop\"");
}

Scenario parse_scenario(std::string_view toml_text, const std::string& origin) {
  toml::table root;
  try {
    root = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  Scenario scenario;
  TomlReader reader(root, origin);
  visit_scenario(scenario, reader);
  std::vector<std::string> leaves;
  collect_leaves(root, "", leaves);
  for (const std::string& key : leaves) {
    if (reader.seen.count(key) == 0) throw InputError(origin + ": " + unknown_key_message(key));
  }
  validate_scenario(scenario, origin);
  return scenario;
}

Scenario load_scenario(const std::string& path) { return parse_scenario(read_file(path), path); }

void apply_override(Scenario& scenario, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError("--set " + std::string(assignment) + ": expected KEY=VALUE, e.g. sim.duration=5");
  }
  const std::string key(assignment.substr(0, eq));
  OverrideWriter writer(key, std::string(assignment.substr(eq + 1)));
  visit_scenario(scenario, writer);
  if (!writer.matched) throw InputError("--set " + std::string(assignment) + ": " + unknown_key_message(key));
}

void validate_scenario(const Scenario& s, const std::string& origin) {
  const auto fail = [&origin](const std::string& what) { throw InputError(origin + ": " + what); };
  const double ratio = s.sim.control_period / s.sim.dt;
  if (ratio < 1.0 - 1e-9 || std::abs(ratio - std::round(ratio)) > 1e-6 * ratio) {
    fail("sim.control_period = " + format_toml_float(s.sim.control_period) +
         " must be a whole multiple (>= 1) of sim.dt = " + format_toml_float(s.sim.dt));
  }
  if (s.sim.duration < s.sim.control_period) {
    fail("sim.duration = " + format_toml_float(s.sim.duration) + " must be at least sim.control_period = " +
         format_toml_float(s.sim.control_period));
  }
  const double periods = s.sim.duration / s.sim.control_period;
  if (std::abs(periods - std::round(periods)) > 1e-6 * periods) {
    fail("sim.duration = " + format_toml_float(s.sim.duration) + " must be a whole multiple of sim.control_period = " +
         format_toml_float(s.sim.control_period));
  }
  if (s.sim.duration / s.sim.dt > 1e8) {
    fail("sim.duration / sim.dt = " + format_toml_float(s.sim.duration / s.sim.dt) +
         " physics steps: at most 1e8 per rollout");
  }
  if (s.actuator.delay_periods > 100000) {
    fail("actuator.delay_periods = " + std::to_string(s.actuator.delay_periods) + " must be at most 100000");
  }
  const AftsmcDoParams& a = s.aftsmc_do;
  if (!(a.p > a.q)) {
    fail("controller.aftsmc-do.p = " + format_toml_float(a.p) + " must exceed controller.aftsmc-do.q = " +
         format_toml_float(a.q) + " (17)");
  }
  if (!(a.rho_hat0 < a.rho_max)) {
    fail("controller.aftsmc-do.rho_hat0 = " + format_toml_float(a.rho_hat0) +
         " must be below controller.aftsmc-do.rho_max = " + format_toml_float(a.rho_max) + " (23)");
  }
  if (!(a.tau > 0.5 * s.sim.control_period)) {
    fail("controller.aftsmc-do.tau = " + format_toml_float(a.tau) +
         " must exceed sim.control_period / 2 = " + format_toml_float(0.5 * s.sim.control_period) +
         " for the discrete observer to be stable");
  }
}

bool is_integer_key(std::string_view key) {
  class IntegerFinder final : public FieldVisitor {
   public:
    explicit IntegerFinder(std::string_view k) : key_(k) {}
    bool found = false;
    void real(const std::string&, double&, const Range&, std::string_view) override {}
    void integer(const std::string& k, std::uint64_t&) override { found = found || k == key_; }
    void choice(const std::string&, int&, std::initializer_list<std::string_view>) override {}
    void text(const std::string&, std::string&) override {}

   private:
    std::string_view key_;
  };
  Scenario defaults;
  IntegerFinder finder(key);
  visit_scenario(defaults, finder);
  return finder.found;
}

std::string to_toml(const Scenario& scenario) {
  Scenario copy = scenario;
  TomlWriter writer;
  writer.out << "# Resolved cartpole-smc scenario: every key with its value. Units are SI.\n";
  visit_scenario(copy, writer);
  return writer.out.str();
}

}  // namespace cartpole
