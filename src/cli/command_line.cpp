#include "command_line.h"

#include <cstdio>
#include <exception>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/base/errors.h"
#include "commands.h"

namespace cartpole::cli {

namespace {

constexpr const char* kSetHelp = "Override a scenario key: KEY=VALUE (repeatable)";
constexpr const char* kNoNoteHelp = "Leave out the frames' note of the run's non-default truth, actuator, sensor and track options";

void add_render_flags(CLI::App& cmd, RenderRequest& request) {
  cmd.add_flag("--video", request.video, "Also render video.mp4 (H.264, 1280x720, 60 fps; needs ffmpeg)");
  cmd.add_flag("--render", request.frames, "Also render PNG frames (frames/frame_000001.png ...)");
  cmd.add_flag("--no-note", request.no_note, kNoNoteHelp);
}

void add_run(CLI::App& app, const Registry& registry, int& exit_code, const std::atomic<bool>* stop) {
  auto o = std::make_shared<RunOptions>();
  CLI::App* cmd = app.add_subcommand("run", "Run one rollout and write trajectory.csv, summary.json, scenario.toml");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--controller", o->controller, registry.controllers.alternatives());
  cmd->add_option("--plant", o->plant, registry.plants.alternatives());
  cmd->add_option("--set", o->overrides, kSetHelp);
  cmd->add_option("--out", o->out,
                  "Output folder, replaced as a whole (default: a new renders/<scenario>/<controller>-<plant>[-N])");
  add_render_flags(*cmd, o->render);
  cmd->callback([o, &exit_code, stop]() { exit_code = run_command(*o, stop); });
}

void add_sweep(CLI::App& app, const Registry& registry, int& exit_code, const std::atomic<bool>* stop) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a scenario over a grid and/or Monte Carlo samples of its keys; write sweep.csv and sweep.json");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--controllers", o->controllers, "Comma-separated controllers: " + registry.controllers.alternatives())
      ->capture_default_str();
  cmd->add_option("--plant", o->plant, registry.plants.alternatives() + " (default: the scenario's)");
  cmd->add_option("--set", o->overrides, "Override a scenario key for every rollout: KEY=VALUE (repeatable)");
  cmd->add_option("--grid", o->grid, "Grid axis KEY=LO:HI:N, N points from LO to HI inclusive (repeatable)");
  cmd->add_option("--random", o->random, "Random key KEY=uniform(LO,HI) or KEY=normal(MU,SD) (repeatable)");
  cmd->add_option("--samples", o->samples, "Random samples per grid point")->capture_default_str();
  cmd->add_option("--seed", o->seed, "Seed of the random samples")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: the number of cores); results do not depend on it");
  cmd->add_option("--shard", o->shard, "Run only slice K of N (rollouts with index % N == K - 1); merge them later");
  cmd->add_option("--metric", o->metric,
                  "Metrics (comma-separated) of the Monte Carlo histogram/CDF plots and of the 1-D grid plots")
      ->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "Do not draw the robustness plots");
  cmd->add_option("--out", o->out, "Output folder (default: a new renders/<scenario>/sweep[-N])");
  cmd->add_flag("--resume", o->resume,
                "Finish an interrupted sweep in --out (default: the newest default folder); same arguments");
  cmd->callback([o, &exit_code, stop]() { exit_code = sweep_command(*o, stop); });
}

void add_merge(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "merge", "Combine the shard folders of one sweep into the sweep.csv and sweep.json of the whole sweep");
  cmd->add_option("dirs", o->dirs, "Shard folders (each with sweep.csv and sweep.json)")->required();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->add_option("--metric", o->metric, "Metric of the Monte Carlo histogram/CDF plots")->capture_default_str();
  cmd->add_flag("--no-plots", o->no_plots, "Do not draw the robustness plots");
  cmd->callback([o, &exit_code]() { exit_code = merge_command(*o); });
}

void add_fixed_time(CLI::App& app, const Registry& registry, int& exit_code, const std::atomic<bool>* stop) {
  auto o = std::make_shared<FixedTimeCliOptions>();
  CLI::App* cmd = app.add_subcommand(
      "fixed-time", "Worst settling time over growing boxes of initial conditions, against the fixed-time bound");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--box", o->boxes,
                  "Box THETA,THETA_DOT: |e1(0)| <= THETA rad, |e2(0)| <= THETA_DOT rad/s (repeatable)");
  cmd->add_option("--plant", o->plant, registry.plants.alternatives() + " (default: the scenario's)");
  cmd->add_option("--controllers", o->controllers, "Comma-separated controllers: " + registry.controllers.alternatives())
      ->capture_default_str();
  cmd->add_option("--set", o->overrides, kSetHelp);
  cmd->add_option("--points", o->points, "Initial conditions per axis and box (>= 2)")->capture_default_str();
  cmd->add_option("--s-band", o->s_band, "|s| band for the measured reaching time [rad/s]")->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Worker threads (default: the number of cores)");
  cmd->add_option("--out", o->out, "Output folder (default renders/<scenario>/fixed-time-<plant>)");
  cmd->callback([o, &exit_code, stop]() { exit_code = fixed_time_command(*o, stop); });
}

void add_compare(CLI::App& app, const Registry& registry, int& exit_code, const std::atomic<bool>* stop) {
  auto o = std::make_shared<CompareOptions>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Run every controller on every plant with the same seed; write compare.json and compare.md");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--controllers", o->controllers, "Comma-separated controllers: " + registry.controllers.alternatives())
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--plants", o->plants, "Comma-separated plants: " + registry.plants.alternatives())
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--set", o->overrides, kSetHelp);
  cmd->add_option("--out", o->out, "Output folder (default: a new renders/<scenario>/compare[-N])");
  cmd->add_option("--claims", o->claims,
                  "Claims file (TOML, docs/claims.md) judged in report.md, compare.md and compare.json "
                  "(default: assets/claims/paper.toml for the paper's scenario, else none)");
  cmd->add_option("--seeds", o->seeds,
                  "Seeds of the disturbance and the sensor noise per run: seed k adds k to disturbance.seed and "
                  "sensor.seed; the tables give mean, sd and a 95 % interval")
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs, "Runs in parallel (default: the number of cores); results do not depend on it");
  add_render_flags(*cmd, o->render);
  cmd->callback([o, &exit_code, stop]() { exit_code = compare_command(*o, stop); });
}

void add_validate(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ValidateOptions>();
  CLI::App* cmd =
      app.add_subcommand("validate", "Check the Bullet plant against the exact equations; non-zero exit on failure");
  cmd->add_option("--dt", o->dt, "Physics step [s]")->capture_default_str();
  cmd->add_option("--duration", o->duration, "Length of each trajectory check [s]")->capture_default_str();
  cmd->add_option("--urdf", o->urdf, "Truth URDF (default assets/cartpole.urdf)");
  cmd->add_option("--out", o->out, "Also write validate.json and validate.md here");
  cmd->callback([o, &exit_code]() { exit_code = validate_command(*o); });
}

void add_linearize(CLI::App& app, const Registry& registry, int& exit_code) {
  auto o = std::make_shared<LinearizeOptions>();
  CLI::App* cmd = app.add_subcommand(
      "linearize", "Print the nominal model's A, B, ZOH Ad, Bd and eigenvalues at a point; --plant compares an engine");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--set", o->overrides, kSetHelp);
  cmd->add_option("--at", o->at, "Operating point x,x_dot,theta,theta_dot (default 0,0,0,0: upright)");
  cmd->add_option("--force", o->force, "Operating cart force U [N] (default 0)");
  cmd->add_option("--plant", o->plant, "Also measure the Jacobians on this plant: " + registry.plants.alternatives());
  cmd->add_flag("--json", o->json, "Print one JSON object");
  cmd->callback([o, &exit_code]() { exit_code = linearize_command(*o); });
}

void add_predict(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PredictOptions>();
  CLI::App* cmd = app.add_subcommand(
      "predict", "k-step prediction of recordings: RMSE of theta and x per horizon, per model (docs/recordings.md)");
  cmd->add_option("recordings", o->recordings, "Recording files (CSV, read with [controller.replay]'s column map)")
      ->required();
  cmd->add_option("--scenario", o->scenario, "Scenario file (TOML): the rig")->required();
  cmd->add_option("--plant", o->plants, "Comma-separated models: nominal and/or plants with a cart")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--horizons", o->horizons, "Comma-separated horizons [s], increasing")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--stride", o->stride, "A window from every N-th recorded row")->capture_default_str();
  cmd->add_option("--set", o->overrides, kSetHelp);
  cmd->add_option("--jobs", o->jobs, "Worker threads")->capture_default_str();
  cmd->add_flag("--json", o->json, "Print the pooled RMSE as one JSON object instead of the table");
  cmd->add_option("--out", o->out, "Output folder (default renders/<scenario>/predict)");
  cmd->callback([o, &exit_code]() { exit_code = predict_command(*o); });
}

// The command as typed (for a report that says how to regenerate it);
// arguments with spaces or quotes in single quotes.
std::string typed_command(int argc, const char* const* argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    const bool quote = a.empty() || a.find_first_of(" \t'\"$*?") != std::string::npos;
    out += (i > 0 ? " " : "") + (quote ? "'" + a + "'" : a);
  }
  return out;
}

void add_identify(CLI::App& app, int& exit_code, const std::string& typed, const std::atomic<bool>* stop) {
  auto o = std::make_shared<IdentifyOptions>();
  o->command_line = typed;
  CLI::App* cmd = app.add_subcommand(
      "identify", "Fit truth and actuator keys to recordings by k-step prediction error (Ceres; docs/recordings.md)");
  cmd->add_option("recordings", o->recordings, "Recordings to fit (CSV)")->required();
  cmd->add_option("--scenario", o->scenario, "Scenario file (TOML): the rig and the prior")->required();
  cmd->add_option("--fit", o->fit, "Comma-separated real-valued keys to fit")->delimiter(',')->capture_default_str();
  cmd->add_option("--horizon", o->horizon, "Longest fitted horizon [s]")->capture_default_str();
  cmd->add_option("--horizons", o->horizons, "Comma-separated horizons [s], increasing: reported; fitted up to --horizon")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--holdout", o->holdout, "Recordings to report on but not fit");
  cmd->add_option("--plant", o->plant, "The plant whose truth is fitted (default: sim.plant)");
  cmd->add_option("--stride", o->stride, "A window from every N-th recorded row")->capture_default_str();
  cmd->add_option("--max-iterations", o->max_iterations, "Levenberg-Marquardt iterations at most")->capture_default_str();
  cmd->add_option("--set", o->overrides, kSetHelp);
  cmd->add_option("--jobs", o->jobs, "Worker threads")->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->callback([o, &exit_code, stop]() { exit_code = identify_command(*o, stop); });
}

void add_list(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<ListOptions>();
  CLI::App* cmd = app.add_subcommand(
      "list", "List the registered controllers, plants, references and disturbances with their parameters");
  cmd->add_option("kind", o->kind, "controllers | plants | references | disturbances (default: all)");
  cmd->add_flag("--json", o->json, "One JSON object keyed by kind, then by name");
  cmd->callback([o, &exit_code]() { exit_code = list_command(*o); });
}

void add_replay(CLI::App& app, int& exit_code) {
  auto dir = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "replay", "Re-run a saved run from its scenario.toml; exit 0 if every file is byte-identical, else 4");
  cmd->add_option("RUN_DIR", *dir, "Run folder written by `cartpole run`")->required();
  cmd->callback([dir, &exit_code]() { exit_code = replay_command(*dir); });
}

void add_plot(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand(
      "plot", "Overlay saved runs, one figure per signal; the legend names what differs between their scenarios");
  cmd->add_option("dirs", o->dirs, "Run folders (each with trajectory.csv and scenario.toml)")->required();
  cmd->add_option("--signals", o->signals, "Comma-separated trajectory.csv columns")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--labels", o->labels, "Comma-separated legend entries, one per run (default: the differences)")
      ->delimiter(',');
  cmd->add_option("--out", o->out, "Output folder")->required();
  cmd->callback([o, &exit_code]() { exit_code = plot_command(*o); });
}

void add_audit(CLI::App& app, const Registry& registry, int& exit_code, const std::atomic<bool>* stop) {
  auto o = std::make_shared<AuditOptions>();
  CLI::App* cmd = app.add_subcommand(
      "audit", "Re-run AFTSMC-DO vs AFOTVSMC over the paper's open choices; say which claims survive them");
  cmd->add_option("scenario", o->scenario, "Scenario file (TOML)")->required();
  cmd->add_option("--plants", o->plants, "Comma-separated plants: " + registry.plants.alternatives())
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--set", o->overrides, kSetHelp);
  cmd->add_option("--jobs", o->jobs, "Parallel runs")->capture_default_str();
  cmd->add_option("--claims", o->claims, "Claims file (TOML, docs/claims.md; default: assets/claims/paper.toml)");
  cmd->add_option("--out", o->out, "Output folder (default: a new renders/<scenario>/audit[-N])");
  cmd->callback([o, &exit_code, stop]() { exit_code = audit_command(*o, stop); });
}

void add_render(CLI::App& app, int& exit_code, const std::atomic<bool>* stop) {
  auto o = std::make_shared<RenderCommandOptions>();
  CLI::App* cmd = app.add_subcommand("render", "Render saved runs (trajectory.csv) to an MP4 video and/or PNG frames");
  cmd->add_option("RUN_DIR", o->run_dirs, "Run folders written by `cartpole run`")->required();
  cmd->add_flag("--video", o->video, "Write video.mp4 (H.264; needs ffmpeg). Default if no --frames");
  cmd->add_flag("--frames", o->frames, "Write frames/frame_000001.png ...");
  cmd->add_flag("--no-note", o->no_note, kNoNoteHelp);
  cmd->add_option("--width", o->render.width, "Image width [px], 16..8192, even for video")->capture_default_str();
  cmd->add_option("--height", o->render.height, "Image height [px], 16..8192, even for video")->capture_default_str();
  cmd->add_option("--fps", o->render.fps, "Output frames per second, (0, 1000]")->capture_default_str();
  cmd->add_option("--t0", o->render.t0, "Window start, trajectory time [s] (default: first sample)");
  cmd->add_option("--t1", o->render.t1, "Window end, trajectory time [s] (default: last sample)");
  cmd->add_option("--speed", o->render.speed, "Trajectory seconds per video second (0.25 = 4x slow motion), (0, 1000]")
      ->capture_default_str();
  cmd->add_option("--layout", o->layout, "Several runs: overlay (ghosts) or tiles")->capture_default_str();
  cmd->add_option("--camera", o->camera, "follow (cart centred) or fixed")->capture_default_str();
  cmd->add_option("--camera-x", o->render.fixed_camera_x, "Fixed camera position [m]")->capture_default_str();
  cmd->add_option("--crf", o->render.video_crf, "x264 quality 0..51, lower is better")->capture_default_str();
  cmd->add_option("--ffmpeg", o->render.ffmpeg_program, "ffmpeg program to run")->capture_default_str();
  cmd->add_option("--out", o->out, "Output folder (default: the run folder; several runs: <parent>/compare)");
  cmd->callback([o, &exit_code, stop]() { exit_code = render_command(*o, stop); });
}

}  // namespace

int run_command_line(int argc, const char* const* argv, const std::atomic<bool>* stop) {
  CLI::App app{"cartpole: sliding-mode controllers on a cart-pole, analytic and Bullet plants"};
  app.require_subcommand(1);
  int exit_code = 0;
  try {
    const std::shared_ptr<const Registry> registry = builtin_registry();
    add_run(app, *registry, exit_code, stop);
    add_sweep(app, *registry, exit_code, stop);
    add_merge(app, exit_code);
    add_fixed_time(app, *registry, exit_code, stop);
    add_compare(app, *registry, exit_code, stop);
    add_validate(app, exit_code);
    add_linearize(app, *registry, exit_code);
    add_list(app, exit_code);
    add_predict(app, exit_code);
    add_identify(app, exit_code, typed_command(argc, argv), stop);
    add_replay(app, exit_code);
    add_plot(app, exit_code);
    add_audit(app, *registry, exit_code, stop);
    add_render(app, exit_code, stop);
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s (see --help)\n", e.what());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}

}  // namespace cartpole::cli
