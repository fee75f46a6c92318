#pragma once
// The "must be one of ..." list a registry's entries make, spelled out from
// the entries themselves, so that a test naming every registered component
// keeps holding when a component is added.

#include <string>

#include "cartpole/scenario/registry.h"

namespace cartpole::test {

// "must be one of \"a\", \"b\", \"c\"", in registration order.
template <class Entry>
std::string must_be_one_of(const ComponentList<Entry>& list) {
  std::string names;
  for (const Entry& entry : list.entries()) names += (names.empty() ? "" : ", ") + ("\"" + entry.name + "\"");
  return "must be one of " + names;
}

}  // namespace cartpole::test
