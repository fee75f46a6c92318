#include "cartpole/base/run_folder.h"
#include "cartpole/render/run_loader.h"

#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "cartpole/app/json_text.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "cartpole/base/toml_nesting.h"

namespace cartpole {

namespace {

namespace fs = std::filesystem;

// A label from summary.json: a string, or an object's "name"/"type" string.
std::optional<std::string> label_field(const nlohmann::json& summary, const char* key) {
  const auto it = summary.find(key);
  if (it == summary.end()) return std::nullopt;
  if (it->is_string()) return it->get<std::string>();
  if (it->is_object()) {
    for (const char* inner : {"name", "type"}) {
      const auto sub = it->find(inner);
      if (sub != it->end() && sub->is_string()) return sub->get<std::string>();
    }
  }
  return std::nullopt;
}

void read_summary(const fs::path& path, RunToRender& run) {
  if (!fs::exists(path)) return;  // labels fall back to the folder name
  nlohmann::json summary;
  try {
    summary = parse_json(read_file(path.string()));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
  if (!summary.is_object()) throw InputError(path.string() + ": expected a JSON object");
  if (auto controller = label_field(summary, "controller")) run.controller = *controller;
  if (auto plant = label_field(summary, "plant")) run.plant = *plant;
  if (auto status = label_field(summary, "status")) run.status = *status;
}

// truth.pole_length from scenario.toml; NaN (meaning "from the URDF") or
// absent keeps the default.
void read_pole_length(const fs::path& path, RunToRender& run) {
  if (!fs::exists(path)) return;
  toml::table table;
  try {
    const std::string text = read_file(path.string());
    check_toml_nesting(text, path.string());
    table = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(path.string() + ": not valid TOML (" + std::string(e.description()) + ")");
  }
  const toml::node_view node = table["truth"]["pole_length"];
  if (!node) return;
  const std::optional<double> value = node.value<double>();
  if (!value) throw InputError(path.string() + ": truth.pole_length must be a number in m");
  if (std::isnan(*value)) return;
  if (!(*value > 0.0) || !(*value < 100.0)) {
    throw InputError(path.string() + ": truth.pole_length must be in (0, 100) m, got " +
                     format_number(*value));
  }
  run.pole_length = *value;
}

}  // namespace

bool has_cart_position(const Trajectory& trajectory) {
  for (const double x : trajectory.column(Column::kX)) {
    if (!std::isnan(x)) return true;
  }
  return false;
}

void validate_run_trajectory(const Trajectory& trajectory, const std::string& source) {
  if (trajectory.rows() == 0) throw InputError(source + ": the trajectory has no rows");
  const bool has_x = has_cart_position(trajectory);
  const auto& t = trajectory.column(Column::kT);
  const auto& x = trajectory.column(Column::kX);
  const auto& theta = trajectory.column(Column::kTheta);
  for (std::size_t r = 0; r < trajectory.rows(); ++r) {
    const std::string row = " at data row " + std::to_string(r + 1);
    if (!std::isfinite(t[r])) throw InputError(source + ": t is not finite" + row);
    if (r > 0 && !(t[r] > t[r - 1])) {
      throw InputError(source + ": t must increase strictly, but " + format_number(t[r]) +
                       " follows " + format_number(t[r - 1]) + row);
    }
    if (has_x && !std::isfinite(x[r])) {
      throw InputError(source + ": x is missing or not finite" + row +
                       " (a run has x in every row or in none)");
    }
    if (!std::isfinite(theta[r])) {
      throw InputError(source + ": theta is missing or not finite" + row);
    }
  }
}

RunToRender load_run(const std::string& run_dir) {
  const fs::path dir(run_dir);
  if (!fs::is_directory(dir)) {
    throw InputError("RUN_DIR " + run_dir + ": not a directory");
  }
  const fs::path csv = run_file_path(run_dir, RunFile::kTrajectory);
  if (!fs::is_regular_file(csv)) {
    throw InputError("RUN_DIR " + run_dir + ": no " + run_file_name(RunFile::kTrajectory) +
                     " in it (is it a run folder?)");
  }
  RunToRender run;
  run.name = fs::weakly_canonical(dir).filename().string();
  run.trajectory = read_trajectory_csv(csv.string());
  validate_run_trajectory(run.trajectory, csv.string());
  read_summary(run_file_path(run_dir, RunFile::kSummary), run);
  read_pole_length(run_file_path(run_dir, RunFile::kScenario), run);
  return run;
}

}  // namespace cartpole
