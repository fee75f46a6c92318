#pragma once
// The fixed-time check: does the worst settling time stay bounded as the
// initial conditions grow?
//
// For each box |e1(0)| <= THETA, |e2(0)| <= THETA_DOT (e1 = theta - x_d,
// e2 = theta_dot - x_d_dot at t = 0, so with a constant reference the box is
// on theta(0) and theta_dot(0) themselves) the study runs a points x points
// grid of initial errors spanning the box, its boundary and corners
// included, for each controller, and records per run the settling time of
// |e1| into the scenario's settle band, the time after which |s| stays within
// s_band, and the ideal reaching time predicted from s(0) (fixed_time_bound.h).
// Per box and controller it keeps the worst settling time and where it
// happened, to set against the bound for AFTSMC-DO's gains.

#include <atomic>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cartpole/analysis/fixed_time_bound.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/scenario/scenario.h"

namespace cartpole::analysis {

struct Box {
  double theta = 0.0;      // half-width of e1(0) [rad]
  double theta_dot = 0.0;  // half-width of e2(0) [rad/s]
};

// "THETA,THETA_DOT", both finite and > 0. Throws InputError.
[[nodiscard]] Box parse_box(std::string_view text);

struct FixedTimeOptions {
  std::string scenario_path;
  std::vector<std::string> overrides;  // --set, applied to the file first
  std::string plant;                   // empty: the scenario's
  std::string controllers = "aftsmc-do";  // comma-separated
  std::vector<Box> boxes;              // empty: kDefaultBoxes
  std::size_t points = 5;              // per axis, >= 2
  double s_band = 0.01;                // |s| band for the reaching time [rad/s]
  unsigned jobs = 1;
  const std::atomic<bool>* stop = nullptr;  // stop token: unfinished rollouts are left out
};

inline const std::vector<Box> kDefaultBoxes = {{0.1, 0.2}, {0.3, 0.5}, {0.6, 1.0}, {1.0, 2.0}};

struct FixedTimeRun {
  std::size_t box = 0;
  std::string controller;
  double e1_0 = 0.0;  // [rad]
  double e2_0 = 0.0;  // [rad/s]
  std::string status;  // ok | diverged
  std::optional<double> settling_time;  // [s]; none: never entered and stayed in the band
  std::optional<double> s_time;         // [s]; |s| <= s_band from then on
  std::optional<double> ideal_s_time;   // AFTSMC-DO runs: T_s(s0) - T_s(s_band) of (17), (19) [s]
  double max_abs_u = 0.0;               // [N]
  std::optional<double> stopped_at;     // [s]
};

struct FixedTimeStudy {
  FixedTimeOptions options;
  Scenario base;                  // scenario with overrides, plant set
  std::vector<std::string> controllers;
  std::vector<Box> boxes;
  FixedTimeBound bound;           // for base.aftsmc_do and base.metrics.settle_band
  std::vector<FixedTimeRun> runs; // box-major, then controller, then initial condition
  bool interrupted = false;       // stopped: `runs` holds only the finished rollouts
};

// Checks the options (throws InputError) and runs every rollout on
// options.jobs threads.
[[nodiscard]] FixedTimeStudy run_fixed_time_study(const FixedTimeOptions& options, ProgressLine& progress);

// Writes fixed_time.csv, fixed_time.json, fixed_time.md and the plot
// fixed_time.png (with its .gp and fixed_time_plot.csv) into `dir`.
// Returns false when gnuplot is missing (the script is still written).
bool write_fixed_time_outputs(const std::string& dir, const FixedTimeStudy& study);

}  // namespace cartpole::analysis
