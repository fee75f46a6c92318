#pragma once
// The files of one run folder, listed once. The writers (app/run_output.h:
// streamed and in memory), replay (which compares every file listed here),
// the renderer's loader, plot and the compare report name them from here,
// so a new file is one entry, and replay compares it without being told.
//
//   scenario.toml    the resolved scenario, every key, to repeat the run
//   trajectory.csv   one row per control period (sim/trajectory.h)
//   summary.json     status, reason, controller, gains, plant, metrics, provenance
//
// Beside them, the folder's kind marker .cartpole-output (output_folder.h).

#include <span>
#include <string>

namespace cartpole {

enum class RunFile { kScenario, kTrajectory, kSummary };

struct RunFileInfo {
  RunFile id;
  const char* name;  // the file's name in the folder
  const char* what;  // one line
};

// Every file of a run folder, in the order replay compares them.
[[nodiscard]] std::span<const RunFileInfo> run_files();
[[nodiscard]] const char* run_file_name(RunFile file);
// `dir`/<name>.
[[nodiscard]] std::string run_file_path(const std::string& dir, RunFile file);

}  // namespace cartpole
