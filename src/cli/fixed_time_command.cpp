// cartpole fixed-time SCENARIO [--box THETA,THETA_DOT]... [--plant P] [--controllers A[,B]]
//   [--set KEY=VALUE]... [--points N] [--s-band S] [--jobs J] [--out DIR]
#include <nlohmann/json.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cartpole/analysis/fixed_time_study.h"
#include "cartpole/analysis/plot.h"
#include "cartpole/analysis/sweep_io.h"
#include "cartpole/base/errors.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "commands.h"

namespace cartpole::cli {

int fixed_time_command(const FixedTimeCliOptions& c, const std::atomic<bool>* stop) {
  std::optional<OutputFolder> folder;  // --out: claimed (locked) before any rollout
  if (!c.out.empty()) folder = claim_output_folder({c.out, "", "fixed-time"});
  analysis::FixedTimeOptions o;
  o.scenario_path = c.scenario;
  o.overrides = c.overrides;
  o.plant = c.plant;
  o.controllers = c.controllers;
  for (const std::string& b : c.boxes) o.boxes.push_back(analysis::parse_box(b));
  if (c.points < 2) throw InputError("--points " + std::to_string(c.points) + ": must be an integer >= 2");
  o.points = static_cast<std::size_t>(c.points);
  o.s_band = c.s_band;
  o.jobs = c.jobs > 0 ? c.jobs : std::max(1u, std::thread::hardware_concurrency());
  o.stop = stop;
  const std::size_t boxes = o.boxes.empty() ? analysis::kDefaultBoxes.size() : o.boxes.size();
  std::size_t controllers = 1 + static_cast<std::size_t>(std::count(c.controllers.begin(), c.controllers.end(), ','));
  analysis::ProgressLine progress("fixed-time", boxes * controllers * o.points * o.points);
  const analysis::FixedTimeStudy study = analysis::run_fixed_time_study(o, progress);
  if (!folder) {
    folder = claim_output_folder({"",
                                  "renders/" + std::filesystem::path(c.scenario).stem().string() + "/fixed-time-" +
                                      study.base.plant.name,
                                  "fixed-time"});
  }
  const std::string out = folder->path;
  bool drawn = false;
  {
    StagedDir staged(out, "--out");
    write_output_marker(staged.path(), "fixed-time");
    drawn = analysis::write_fixed_time_outputs(staged.path(), study);
    staged.publish();
  }
  if (study.interrupted) {
    std::printf("interrupted: %zu finished rollouts kept in %s (fixed_time.json \"status\": \"interrupted\")\n",
                study.runs.size(), out.c_str());
    return 0;
  }
  if (!drawn) std::fprintf(stderr, "note: %s\n", analysis::Gnuplot::missing_message().c_str());
  std::printf("bound: settle into |e1| < %g rad within %.4g s (sup T_s %.4g s + T_e %.4g s; standard %.4g s)\n",
              study.bound.band, study.bound.total_sup, study.bound.reach_sup, study.bound.band_time,
              study.bound.total_standard);
  for (std::size_t b = 0; b < study.boxes.size(); ++b) {
    for (const std::string& ctrl : study.controllers) {
      double worst = 0.0;
      std::size_t ok = 0, settled = 0, runs = 0;
      for (const auto& r : study.runs) {
        if (r.box != b || r.controller != ctrl) continue;
        ++runs;
        ok += r.status == "ok";
        settled += r.settling_time.has_value();
        worst = std::max(worst, r.settling_time.value_or(study.base.sim.duration));
      }
      std::printf("box |e1| <= %-6g |e2| <= %-6g %-10s %zu/%zu settled, worst settling %.4g s\n",
                  study.boxes[b].theta, study.boxes[b].theta_dot, ctrl.c_str(), settled, runs, worst);
    }
  }
  std::printf("-> %s/fixed_time.md\n", out.c_str());
  return 0;
}

}  // namespace cartpole::cli
