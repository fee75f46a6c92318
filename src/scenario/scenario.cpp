#include "cartpole/scenario/scenario.h"

#include <charconv>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>
#include <sstream>

#include <toml++/toml.h>

#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/toml_nesting.h"
#include "cartpole/base/number_format.h"
#include "scenario_schema.h"

namespace cartpole {

namespace {

std::string join(const std::vector<std::string_view>& names) {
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

// Collects every schema key (schema_keys).
class KeyCollector final : public ParamVisitor {
 public:
  std::vector<std::string> keys;
  void real(const std::string& k, double&, const Range&, std::string_view) override { keys.push_back(k); }
  void integer(const std::string& k, std::uint64_t&, std::uint64_t, std::uint64_t) override { keys.push_back(k); }
  void choice(const std::string& k, int&, const std::vector<std::string_view>&) override {
    keys.push_back(k);
  }
  void text(const std::string& k, std::string&) override { keys.push_back(k); }
  void boolean(const std::string& k, bool&) override { keys.push_back(k); }
};

}  // namespace

std::vector<std::string> schema_keys(const Scenario& scenario) {
  Scenario copy = scenario;
  KeyCollector collector;
  visit_scenario(copy, collector);
  return collector.keys;
}

namespace {

std::string integer_range(std::uint64_t min, std::uint64_t max) {
  return "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
}

std::string unknown_key_message(const Scenario& scenario, const std::string& key) {
  const std::string table = table_of(key);
  const std::vector<std::string> keys = schema_keys(scenario);
  std::string children;  // when `key` is a table given as a value ([[sim]], sim = 1)
  for (const std::string& k : keys) {
    if (table_of(k) == key) children += (children.empty() ? "" : ", ") + k.substr(key.size() + 1);
  }
  if (!children.empty()) {
    return "'" + key + "' is a table ([" + key + "]), not a value or an array of tables; keys of [" + key +
           "] are " + children;
  }
  std::string siblings;
  for (const std::string& k : keys) {
    if (table_of(k) == table) siblings += (siblings.empty() ? "" : ", ") + k.substr(table.size() + 1);
  }
  if (siblings.empty()) {
    std::set<std::string> tables;
    for (const std::string& k : keys) tables.insert(k.substr(0, k.find('.')));
    for (const std::string& t : tables) siblings += (siblings.empty() ? "" : ", ") + t;
    return "unknown key '" + key + "'; the tables are " + siblings;
  }
  return "unknown key '" + key + "'; keys of [" + table + "] are " + siblings;
}

// Reads each schema key from a parsed TOML table.
class TomlReader final : public ParamVisitor {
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

  void integer(const std::string& key, std::uint64_t& value, std::uint64_t min, std::uint64_t max) override {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto* i = node->as_integer();
    if (i == nullptr || i->get() < 0 || static_cast<std::uint64_t>(i->get()) < min ||
        static_cast<std::uint64_t>(i->get()) > max) {
      fail(key, "must be " + integer_range(min, max) + ", got " +
                    (i ? std::to_string(i->get()) : std::string("a ") + type_name(*node)));
    }
    value = static_cast<std::uint64_t>(i->get());
  }

  void boolean(const std::string& key, bool& value) override {
    const toml::node* node = find(key);
    if (node == nullptr) return;
    const auto* b = node->as_boolean();
    if (b == nullptr) fail(key, "must be true or false, got a " + type_name(*node));
    value = b->get();
  }

  void choice(const std::string& key, int& index, const std::vector<std::string_view>& names) override {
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
class OverrideWriter final : public ParamVisitor {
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
  void integer(const std::string& key, std::uint64_t& value, std::uint64_t min, std::uint64_t max) override {
    if (key != key_) return;
    matched = true;
    std::int64_t parsed = 0;
    const char* end = value_.data() + value_.size();
    const auto result = std::from_chars(value_.data(), end, parsed);
    if (value_.empty() || result.ec != std::errc() || result.ptr != end || parsed < 0 ||
        static_cast<std::uint64_t>(parsed) < min || static_cast<std::uint64_t>(parsed) > max) {
      fail("must be " + integer_range(min, max));
    }
    value = static_cast<std::uint64_t>(parsed);
  }
  void boolean(const std::string& key, bool& value) override {
    if (key != key_) return;
    matched = true;
    if (value_ != "true" && value_ != "false") fail("must be true or false");
    value = value_ == "true";
  }
  void choice(const std::string& key, int& index, const std::vector<std::string_view>& names) override {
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
class TomlWriter final : public ParamVisitor {
 public:
  std::ostringstream out;

  void real(const std::string& key, double& value, const Range&, std::string_view unit) override {
    line(key, format_toml_float(value), unit);
  }
  void integer(const std::string& key, std::uint64_t& value, std::uint64_t, std::uint64_t) override {
    line(key, std::to_string(value), {});
  }
  void boolean(const std::string& key, bool& value) override { line(key, value ? "true" : "false", {}); }
  void choice(const std::string& key, int& index, const std::vector<std::string_view>& names) override {
    std::string quoted(1, '"');
    quoted.append(names.at(static_cast<std::size_t>(index)));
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

Scenario parse_scenario(std::string_view toml_text, const std::string& origin,
                        std::shared_ptr<const Registry> registry) {
  toml::table root;
  check_toml_nesting(toml_text, origin);
  try {
    root = toml::parse(toml_text, origin);
  } catch (const toml::parse_error& e) {
    throw InputError(origin + ":" + std::to_string(e.source().begin.line) + ":" +
                     std::to_string(e.source().begin.column) + ": TOML syntax error: " +
                     std::string(e.description()));
  }
  Scenario scenario = make_scenario(std::move(registry));
  TomlReader reader(root, origin);
  visit_scenario(scenario, reader);
  std::vector<std::string> leaves;
  collect_leaves(root, "", leaves);
  for (const std::string& key : leaves) {
    if (reader.seen.count(key) == 0) throw InputError(origin + ": " + unknown_key_message(scenario, key));
  }
  return scenario;
}

Scenario load_scenario(const std::string& path, std::shared_ptr<const Registry> registry) {
  return parse_scenario(read_file(path), path, std::move(registry));
}

void apply_override(Scenario& scenario, std::string_view assignment) {
  const std::size_t eq = assignment.find('=');
  if (eq == std::string_view::npos || eq == 0) {
    throw InputError("--set " + std::string(assignment) + ": expected KEY=VALUE, e.g. sim.duration=5");
  }
  const std::string key(assignment.substr(0, eq));
  OverrideWriter writer(key, std::string(assignment.substr(eq + 1)));
  visit_scenario(scenario, writer);
  if (!writer.matched) {
    throw InputError("--set " + std::string(assignment) + ": " + unknown_key_message(scenario, key));
  }
}

void validate_scenario(const Scenario& s, const std::string& origin) {
  validate_scenario(s, controller_context(s), origin);
}

void validate_scenario(const Scenario& s, const ControllerContext& context, const std::string& origin) {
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
  if (s.log.every < 1) fail("log.every = 0 must be at least 1 (1 = every control period)");
  if (s.actuator.delay_periods > 100000) {
    fail("actuator.delay_periods = " + std::to_string(s.actuator.delay_periods) + " must be at most 100000");
  }
  const ControllerEntry& controller = s.controller_entry();
  const std::string problem =
      controller.check(s.selected_controller_params(), context, "controller." + controller.name + ".");
  if (!problem.empty()) fail(problem);
}

ControllerContext controller_context(const Scenario& s) {
  return ControllerContext{NominalModel(s.nominal.kind, s.nominal.params), s.sim.control_period, s.constraints};
}

std::optional<KeyValue> key_value(const Scenario& scenario, std::string_view key) {
  class ValueFinder final : public ParamVisitor {
   public:
    explicit ValueFinder(std::string_view k) : key_(k) {}
    std::optional<KeyValue> value;
    void real(const std::string& k, double& v, const Range&, std::string_view) override { take(k, v); }
    void integer(const std::string& k, std::uint64_t& v, std::uint64_t, std::uint64_t) override { take(k, v); }
    void choice(const std::string& k, int& index, const std::vector<std::string_view>& names) override {
      take(k, std::string(names.at(static_cast<std::size_t>(index))));
    }
    void text(const std::string& k, std::string& v) override { take(k, v); }
    void boolean(const std::string& k, bool& v) override { take(k, v); }

   private:
    void take(const std::string& k, KeyValue v) {
      if (k == key_) value = std::move(v);
    }
    std::string_view key_;
  };
  Scenario copy = scenario;
  ValueFinder finder(key);
  visit_scenario(copy, finder);
  return finder.value;
}

bool is_integer_key(const Scenario& scenario, std::string_view key) {
  const std::optional<KeyValue> value = key_value(scenario, key);
  return value && std::holds_alternative<std::uint64_t>(*value);
}

std::string to_toml(const Scenario& scenario) {
  Scenario copy = scenario;
  TomlWriter writer;
  writer.out << "# Resolved cartpole-smc scenario: every key with its value. Units are SI.\n";
  visit_scenario(copy, writer);
  return writer.out.str();
}

namespace {

template <class Entry>
Selection default_selection(const ComponentList<Entry>& list) {
  if (list.entries().empty()) throw std::logic_error("no " + list.kind() + " is registered");
  Selection selection{list.entries().front().name, {}};
  for (const Entry& e : list.entries()) selection.params.push_back(e.params);
  return selection;
}

template <class Entry>
std::size_t checked_index(const ComponentList<Entry>& list, std::string_view name) {
  const std::size_t i = list.index_of(name);
  if (i == ComponentList<Entry>::npos) {
    throw std::logic_error(list.kind() + " '" + std::string(name) + "' is not registered");
  }
  return i;
}

// Lists every key a visitor sees, with its value as TOML text.
class KeyDescriber final : public ParamVisitor {
 public:
  std::vector<KeyInfo> keys;
  void real(const std::string& k, double& v, const Range& range, std::string_view unit) override {
    keys.push_back({k, format_toml_float(v), std::string(unit), range.describe()});
  }
  void integer(const std::string& k, std::uint64_t& v, std::uint64_t min, std::uint64_t max) override {
    keys.push_back({k, std::to_string(v), {}, integer_range(min, max)});
  }
  void choice(const std::string& k, int& index, const std::vector<std::string_view>& names) override {
    keys.push_back({k, "\"" + std::string(names.at(static_cast<std::size_t>(index))) + "\"", {},
                    "one of " + join(names)});
  }
  void text(const std::string& k, std::string& v) override { keys.push_back({k, "\"" + v + "\"", {}, "a string"}); }
  void boolean(const std::string& k, bool& v) override {
    keys.push_back({k, v ? "true" : "false", {}, "true or false"});
  }
};

}  // namespace

ParamSet& Scenario::controller_params(std::string_view name) {
  return controller.params.at(checked_index(registry->controllers, name));
}
const ParamSet& Scenario::controller_params(std::string_view name) const {
  return controller.params.at(checked_index(registry->controllers, name));
}
ParamSet& Scenario::plant_params(std::string_view name) {
  return plant.params.at(checked_index(registry->plants, name));
}
ParamSet& Scenario::reference_params(std::string_view name) {
  return reference.params.at(checked_index(registry->references, name));
}
ParamSet& Scenario::disturbance_params(std::string_view name) {
  return disturbance.params.at(checked_index(registry->disturbances, name));
}

const ControllerEntry& Scenario::controller_entry() const {
  return registry->controllers.entries().at(checked_index(registry->controllers, controller.name));
}
const PlantEntry& Scenario::plant_entry() const {
  return registry->plants.entries().at(checked_index(registry->plants, plant.name));
}
const ReferenceEntry& Scenario::reference_entry() const {
  return registry->references.entries().at(checked_index(registry->references, reference.name));
}
const DisturbanceEntry& Scenario::disturbance_entry() const {
  return registry->disturbances.entries().at(checked_index(registry->disturbances, disturbance.name));
}
const ParamSet& Scenario::selected_controller_params() const {
  return controller.params.at(checked_index(registry->controllers, controller.name));
}
const ParamSet& Scenario::selected_plant_params() const {
  return plant.params.at(checked_index(registry->plants, plant.name));
}
const ParamSet& Scenario::selected_reference_params() const {
  return reference.params.at(checked_index(registry->references, reference.name));
}
const ParamSet& Scenario::selected_disturbance_params() const {
  return disturbance.params.at(checked_index(registry->disturbances, disturbance.name));
}

void Scenario::select_controller(std::string_view name, const std::string& what) {
  controller.name = registry->controllers.at(name, what).name;
}
void Scenario::select_plant(std::string_view name, const std::string& what) {
  plant.name = registry->plants.at(name, what).name;
}

Scenario make_scenario(std::shared_ptr<const Registry> registry) {
  if (registry == nullptr) throw std::logic_error("make_scenario: no registry");
  Scenario s;
  s.controller = default_selection(registry->controllers);
  s.plant = default_selection(registry->plants);
  s.reference = default_selection(registry->references);
  s.disturbance = default_selection(registry->disturbances);
  s.registry = std::move(registry);
  return s;
}

std::vector<KeyInfo> describe_keys(const ParamSet& params) {
  ParamSet copy = params;
  KeyDescriber describer;
  copy.visit(describer);
  return describer.keys;
}

std::vector<KeyInfo> describe_keys(const Scenario& scenario) {
  Scenario copy = scenario;
  KeyDescriber describer;
  visit_scenario(copy, describer);
  return describer.keys;
}

}  // namespace cartpole
