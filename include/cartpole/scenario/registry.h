#pragma once
// Registries: one list per kind of component (controllers, plants,
// references, disturbances). Everything that names components (the scenario
// parser, --set, every --help text and error message, `list`, reports,
// sweeps, the Python module) reads them; no other list of names exists.
// The built-in components are listed in app/builtin_registry.cpp; a test or
// an embedding program can copy that registry and add its own.

#include <cstddef>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "cartpole/base/errors.h"
#include "cartpole/control/controller_entry.h"
#include "cartpole/plant/plant_entry.h"
#include "cartpole/sim/disturbance.h"
#include "cartpole/sim/reference.h"

namespace cartpole {

template <class Entry>
class ComponentList {
 public:
  static constexpr std::size_t npos = static_cast<std::size_t>(-1);

  // `kind` names the component kind in messages: "controller", "plant", ...
  explicit ComponentList(std::string kind) : kind_(std::move(kind)) {}

  // Throws std::logic_error on a duplicate or empty name.
  void add(Entry entry) {
    if (entry.name.empty() || index_of(entry.name) != npos) {
      throw std::logic_error(kind_ + " '" + entry.name + "' is registered twice or has no name");
    }
    entries_.push_back(std::move(entry));
  }
  [[nodiscard]] const std::string& kind() const { return kind_; }
  [[nodiscard]] const std::vector<Entry>& entries() const { return entries_; }
  [[nodiscard]] std::size_t index_of(std::string_view name) const {
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      if (entries_[i].name == name) return i;
    }
    return npos;
  }
  [[nodiscard]] std::vector<std::string_view> names() const {
    std::vector<std::string_view> out;
    for (const Entry& e : entries_) out.emplace_back(e.name);
    return out;
  }
  // "\"a\", \"b\", \"c\"", for messages.
  [[nodiscard]] std::string quoted_names() const {
    std::string out;
    for (const Entry& e : entries_) out += (out.empty() ? "\"" : ", \"") + e.name + "\"";
    return out;
  }
  // "a | b | c", for --help texts.
  [[nodiscard]] std::string alternatives() const {
    std::string out;
    for (const Entry& e : entries_) out += (out.empty() ? "" : " | ") + e.name;
    return out;
  }
  // The entry named `name`; throws InputError "<what> <name>: must be one of ..."
  // where `what` is e.g. "--controller".
  [[nodiscard]] const Entry& at(std::string_view name, const std::string& what) const {
    const std::size_t i = index_of(name);
    if (i == npos) {
      throw InputError(what + " " + std::string(name) + ": must be one of " + quoted_names());
    }
    return entries_[i];
  }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

struct Registry {
  ComponentList<ControllerEntry> controllers{"controller"};
  ComponentList<PlantEntry> plants{"plant"};
  ComponentList<ReferenceEntry> references{"reference"};
  ComponentList<DisturbanceEntry> disturbances{"disturbance"};
};

}  // namespace cartpole
