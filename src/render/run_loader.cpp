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
#include "cartpole/render/scene.h"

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

// A number of scenario.toml's table; NaN (meaning "from the URDF") or
// absent gives nothing.
std::optional<double> number_at(const toml::table& table, const fs::path& path, const char* section,
                                const char* key, const char* unit) {
  const toml::node_view node = table[section][key];
  if (!node) return std::nullopt;
  const std::optional<double> value = node.value<double>();
  if (!value) throw InputError(path.string() + ": " + section + "." + key + " must be a number in " + unit);
  if (std::isnan(*value)) return std::nullopt;
  return value;
}

// truth.pole_length, truth.tip_mass, track.half_length and track.end_stop
// from scenario.toml; what is absent keeps its default.
void read_rig(const fs::path& path, RunToRender& run) {
  if (!fs::exists(path)) return;
  toml::table table;
  try {
    const std::string text = read_file(path.string());
    check_toml_nesting(text, path.string());
    table = toml::parse(text, path.string());
  } catch (const toml::parse_error& e) {
    throw InputError(path.string() + ": not valid TOML (" + std::string(e.description()) + ")");
  }
  if (const auto length = number_at(table, path, "truth", "pole_length", "m")) {
    if (!(*length > 0.0) || !(*length < 100.0)) {
      throw InputError(path.string() + ": truth.pole_length must be in (0, 100) m, got " + format_number(*length));
    }
    run.pole_length = *length;
  }
  if (const auto tip = number_at(table, path, "truth", "tip_mass", "kg")) {
    if (!(*tip >= 0.0) || !std::isfinite(*tip)) {
      throw InputError(path.string() + ": truth.tip_mass must be a finite mass >= 0 kg, got " + format_number(*tip));
    }
    run.rig.tip_mass = *tip;
  }
  if (const auto half = number_at(table, path, "track", "half_length", "m")) {
    if (!(*half >= 0.0) || !std::isfinite(*half)) {
      throw InputError(path.string() + ": track.half_length must be a finite length >= 0 m, got " +
                       format_number(*half));
    }
    run.rig.half_length = *half;
  }
  const toml::node_view end_stop = table["track"]["end_stop"];
  if (end_stop) {
    const std::optional<std::string> kind = end_stop.value<std::string>();
    if (!kind || (*kind != "stop" && *kind != "bumper")) {
      throw InputError(path.string() + ": track.end_stop must be \"stop\" or \"bumper\"");
    }
    run.rig.bumpers = *kind == "bumper";
  }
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
    if (has_x && !(std::fabs(x[r]) <= kMaxDrawableX)) {
      throw InputError(source + ": x = " + format_number(x[r]) + " m" + row + " cannot be drawn; allowed: |x| <= " +
                       format_number(kMaxDrawableX) + " m");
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
  const fs::path csv = dir / "trajectory.csv";
  if (!fs::is_regular_file(csv)) {
    throw InputError("RUN_DIR " + run_dir + ": no trajectory.csv in it (is it a run folder?)");
  }
  RunToRender run;
  run.name = fs::weakly_canonical(dir).filename().string();
  run.trajectory = read_trajectory_csv(csv.string());
  validate_run_trajectory(run.trajectory, csv.string());
  read_summary(dir / "summary.json", run);
  read_rig(dir / "scenario.toml", run);
  return run;
}

}  // namespace cartpole
