#include "cartpole/base/run_folder.h"

namespace cartpole {

namespace {

// Ordered as RunFile.
constexpr RunFileInfo kRunFiles[] = {
    {RunFile::kScenario, "scenario.toml", "the resolved scenario, every key, to repeat the run"},
    {RunFile::kTrajectory, "trajectory.csv", "one row per control period"},
    {RunFile::kSummary, "summary.json", "status, reason, controller, gains, plant, metrics, provenance"},
};

}  // namespace

std::span<const RunFileInfo> run_files() { return kRunFiles; }

const char* run_file_name(RunFile file) { return kRunFiles[static_cast<std::size_t>(file)].name; }

std::string run_file_path(const std::string& dir, RunFile file) { return dir + "/" + run_file_name(file); }

}  // namespace cartpole
