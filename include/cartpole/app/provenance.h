#pragma once
// Where a run came from, recorded in summary.json "provenance" so that a
// result can be traced and replayed:
//   version        `git describe --always --dirty` at configure time, or the
//                  CMake project version outside a git checkout
//   scenario_hash  FNV-1a 64 of the run's scenario.toml text (to_toml)
//   bullet         BT_BULLET_VERSION (e.g. 324 = 3.24)
//   compiler       the compiler and its version
//   platform       the target system and processor (CMake)
// All are fixed for a build, so the same build writes the same bytes.

#include <nlohmann/json.hpp>

#include <string>

namespace cartpole {

// `scenario_hash`: the plan's (run_plan.h), FNV-1a 64 of its scenario.toml.
[[nodiscard]] nlohmann::ordered_json provenance(const std::string& scenario_hash);
[[nodiscard]] const char* build_version();

}  // namespace cartpole
