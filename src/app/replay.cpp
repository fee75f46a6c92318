#include "cartpole/app/replay.h"

#include <algorithm>
#include <filesystem>

#include "cartpole/app/outside_controllers.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/run_folder.h"

namespace cartpole {

namespace {

std::string line_at(const std::string& text, std::size_t start) {
  if (start >= text.size()) return {};
  const std::size_t end = text.find('\n', start);
  return text.substr(start, end == std::string::npos ? std::string::npos : end - start);
}

}  // namespace

bool first_difference(const std::string& a, const std::string& b, FileDifference& at) {
  const auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  if (ia == a.end() && ib == b.end()) return false;
  const std::size_t offset = static_cast<std::size_t>(ia - a.begin());
  const std::size_t line_start = offset == 0 ? 0 : a.rfind('\n', offset - 1) == std::string::npos ? 0 : a.rfind('\n', offset - 1) + 1;
  at.line = static_cast<std::size_t>(std::count(a.begin(), a.begin() + static_cast<std::ptrdiff_t>(line_start), '\n')) + 1;
  at.column = offset - line_start + 1;
  at.saved = line_at(a, line_start);
  at.replayed = line_at(b, line_start);
  return true;
}

ReplayResult replay_run(const std::string& run_dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(run_dir, ec)) throw InputError("RUN_DIR " + run_dir + ": not a directory");
  const std::string scenario_path = run_file_path(run_dir, RunFile::kScenario);
  if (!fs::exists(scenario_path, ec)) {
    throw InputError("RUN_DIR " + run_dir + ": no " + run_file_name(RunFile::kScenario) +
                     " in it (is it a run folder?)");
  }
  const RunOutcome outcome = run_plan(compile(parse_run_scenario(read_file(scenario_path), scenario_path), scenario_path));
  ReplayResult result;
  for (const RunFileInfo& file : run_files()) {
    const std::string name = file.name;
    const std::string path = run_file_path(run_dir, file.id);
    if (!fs::exists(path, ec)) throw InputError("RUN_DIR " + run_dir + ": no " + name + " in it");
    const std::string saved = read_file(path, kMaxDataInputBytes);
    const std::string replayed = run_file_text(file.id, outcome);
    result.compared.emplace_back(name);
    if (first_difference(saved, replayed, result.first)) {
      result.first.file = name;
      result.identical = false;
      return result;
    }
  }
  return result;
}

}  // namespace cartpole
