#pragma once
// The small sweep the sweep tests share: 2 controllers x (2 x 2 grid) x 2
// random samples = 16 rollouts on the paper plant.
#include <string>

#include "cartpole/analysis/sweep.h"

namespace cartpole::analysis {

inline SweepPlan small_sweep_plan(const std::string& duration) {
  SweepSpec spec;
  spec.grid = {parse_grid_axis("controller.aftsmc-do.k1=2:6:2"), parse_grid_axis("initial.theta_dot=-0.5:0.5:2")};
  spec.random = {parse_random_param("initial.theta=uniform(0.1,0.6)")};
  spec.samples = 2;
  spec.seed = 7;
  return make_sweep_plan(std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml", {"sim.duration=" + duration},
                         "aftsmc-do,afotvsmc", "paper", spec);
}

}  // namespace cartpole::analysis
