#pragma once
// Where a run came from, recorded in summary.json "provenance" so that a
// result can be traced and replayed. All but the scenario's hash are fixed
// for a build, so the same build writes the same bytes.

#include <string>

namespace cartpole {

struct Provenance {
  // `git describe --always --dirty` at configure time, or the CMake project
  // version outside a git checkout.
  std::string version;
  std::string scenario_hash;  // FNV-1a 64 of the run's scenario.toml text (to_toml)
  int bullet = 0;             // BT_BULLET_VERSION (e.g. 324 = 3.24)
  std::string compiler;       // the compiler and its version
  std::string platform;       // the target system and processor (CMake)
};

// `scenario_hash`: the plan's (run_plan.h), FNV-1a 64 of its scenario.toml.
[[nodiscard]] Provenance provenance(const std::string& scenario_hash);
[[nodiscard]] const char* build_version();

}  // namespace cartpole
