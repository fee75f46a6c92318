#pragma once
// The program's subcommands: each one's options, as its command line
// (command_line.cpp) fills them, and its body, in <name>_command.cpp.
//
// A body throws InputError for bad input (exit 2) and returns the command's
// exit code otherwise. `stop` is the stop token (stop_signal.h): a command
// that sees it set keeps what it finished, marks what is partial and
// returns; main then exits 128 + the signal.
//
// Only command_line.cpp includes CLI11: its header costs ~8 s of compile
// time in every file that includes it.

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "cartpole/analysis/sweep_flow.h"
#include "cartpole/render/render_options.h"
#include "cartpole/sim/metric_table.h"
#include "render_after_run.h"

namespace cartpole::cli {

// cartpole run SCENARIO [--controller NAME] [--plant NAME] [--set KEY=VALUE]... [--out DIR]
struct RunOptions {
  std::string scenario;
  std::string controller;
  std::string plant;
  std::vector<std::string> overrides;
  std::string out;
  RenderRequest render;
};
int run_command(const RunOptions& o, const std::atomic<bool>* stop);

// cartpole sweep SCENARIO [--grid KEY=LO:HI:N]... [--random KEY=DIST]... [--samples N] ...
struct SweepOptions {
  std::string scenario;
  std::string controllers = "aftsmc-do,afotvsmc";
  std::string plant;
  std::vector<std::string> overrides;
  std::vector<std::string> grid;
  std::vector<std::string> random;
  std::int64_t samples = 1;  // signed, so that --samples -1 is refused, not 2^64 - 1
  std::string seed = "0";    // text, so that --seed -1 is refused, not taken as 2^64 - 1
  unsigned jobs = 0;
  std::string shard;
  std::string metric = metric_key(MetricId::kSettlingTime);
  bool no_plots = false;
  std::string out;
  bool resume = false;
};
int sweep_command(const SweepOptions& o, const std::atomic<bool>* stop);
// The sweep's messages on stdout and stderr (sweep and merge).
[[nodiscard]] analysis::SweepMessages printed_messages();

// cartpole merge DIR... --out DIR [--metric NAME] [--no-plots]
struct MergeOptions {
  std::vector<std::string> dirs;
  std::string out;
  std::string metric = metric_key(MetricId::kSettlingTime);
  bool no_plots = false;
};
int merge_command(const MergeOptions& o);

// cartpole fixed-time SCENARIO [--box THETA,THETA_DOT]... [--plant P] [--controllers A[,B]] ...
// Cli: analysis::FixedTimeOptions is the study's own.
struct FixedTimeCliOptions {
  std::string scenario;
  std::vector<std::string> boxes;
  std::string plant;
  std::string controllers = "aftsmc-do";
  std::vector<std::string> overrides;
  std::int64_t points = 5;  // signed, so that --points -1 is refused, not 2^64 - 1
  double s_band = 0.01;
  unsigned jobs = 0;
  std::string out;
};
int fixed_time_command(const FixedTimeCliOptions& o, const std::atomic<bool>* stop);

// cartpole compare SCENARIO [--controllers A,B] [--plants P,Q,...] [--set KEY=VALUE]... [--out DIR]
struct CompareOptions {
  std::string scenario;
  std::vector<std::string> controllers{"aftsmc-do", "afotvsmc"};
  std::vector<std::string> plants{"paper", "exact", "bullet"};
  std::vector<std::string> overrides;
  std::string out;
  std::string claims;      // --claims FILE; empty: the paper's for the paper's scenario, else none
  std::size_t seeds = 1;   // --seeds N
  RenderRequest render;
};
int compare_command(const CompareOptions& o, const std::atomic<bool>* stop);

// cartpole validate [--dt S] [--duration S] [--urdf FILE] [--out DIR]
struct ValidateOptions {
  double dt = 1e-3;
  double duration = 10.0;
  std::string urdf;
  std::string out;
};
int validate_command(const ValidateOptions& o);

// cartpole linearize SCENARIO [--set KEY=VALUE]... [--at x,x_dot,theta,theta_dot] [--force U]
//                    [--plant P] [--json]
struct LinearizeOptions {
  std::string scenario;
  std::vector<std::string> overrides;
  std::string at;
  double force = 0.0;
  std::string plant;
  bool json = false;
};
int linearize_command(const LinearizeOptions& o);

// cartpole list [controllers|plants|references|disturbances] [--json]
struct ListOptions {
  std::string kind;
  bool json = false;
};
int list_command(const ListOptions& o);

// cartpole replay RUN_DIR
int replay_command(const std::string& run_dir);

// cartpole plot DIR... --out DIR [--signals A,B] [--labels A,B]
struct PlotOptions {
  std::vector<std::string> dirs;
  std::vector<std::string> signals = {"theta", "u"};
  std::vector<std::string> labels;
  std::string out;
};
int plot_command(const PlotOptions& o);

// cartpole audit SCENARIO [--plants P,Q,...] [--set KEY=VALUE]... [--jobs N] [--out DIR]
struct AuditOptions {
  std::string scenario;
  std::vector<std::string> plants{"exact", "bullet"};
  std::vector<std::string> overrides;
  std::string claims;  // --claims FILE; empty: the paper's
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::string out;
};
int audit_command(const AuditOptions& o, const std::atomic<bool>* stop);

// cartpole render RUN_DIR... [options]: saved rollouts to an MP4 video
// and/or PNG frames (see cartpole/render/render_runs.h).
struct RenderCommandOptions {
  std::vector<std::string> run_dirs;
  bool video = false;
  bool frames = false;
  bool no_note = false;  // --no-note: no options note in the frames
  std::string layout = "overlay";
  std::string camera = "follow";
  std::string out;
  RenderOptions render;
};
int render_command(const RenderCommandOptions& o, const std::atomic<bool>* stop);

// cartpole predict RECORDING... --scenario S [--plant P]... [--horizons 0.1,0.2,0.5] [--stride N]
//                  [--set KEY=VALUE]... [--jobs J] [--json] [--out DIR]
struct PredictOptions {
  std::vector<std::string> recordings;
  std::string scenario;
  std::vector<std::string> plants{"nominal", "exact", "bullet"};
  std::vector<double> horizons{0.1, 0.2, 0.5};
  std::int64_t stride = 1;  // signed, so that --stride -1 is refused
  std::vector<std::string> overrides;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  bool json = false;
  std::string out;
};
int predict_command(const PredictOptions& o);
// Throws InputError unless `horizons` are finite, > 0 and increasing (--horizons).
void check_horizons(const std::vector<double>& horizons);

// cartpole identify RECORDING... --scenario S [--fit KEY,...] [--horizon H] [--horizons H,...]
//                   [--holdout RECORDING...] [--plant P] [--stride N] [--jobs J] [--set KEY=VALUE]... --out DIR
struct IdentifyOptions {
  std::vector<std::string> recordings;
  std::string scenario;
  // The rig's default: what the recordings identify (docs/recordings.md).
  std::vector<std::string> fit{"actuator.gain", "truth.cart_viscous", "truth.pivot_viscous", "actuator.lag",
                               "truth.pole_length"};
  double horizon = 0.5;
  std::vector<double> horizons{0.1, 0.2, 0.5};
  std::vector<std::string> holdout;
  std::string plant;
  std::int64_t stride = 5;
  std::int64_t max_iterations = 50;
  std::vector<std::string> overrides;
  unsigned jobs = std::max(1u, std::thread::hardware_concurrency());
  std::string out;
  std::string command_line;  // the command as typed, for the report
};
// `stop` (SIGINT, SIGTERM) ends the fit at an iteration's end: identify.json
// and identify.md then say "interrupted" with the values reached, and no
// fitted.toml is written.
int identify_command(const IdentifyOptions& o, const std::atomic<bool>* stop);

}  // namespace cartpole::cli
