#pragma once
// `cartpole render RUN_DIR... [options]`: renders saved rollouts to an MP4
// video and/or PNG frames (see cartpole/render/render_runs.h).
//
// Bad input (options, run folders, a missing ffmpeg) prints one line
// "error: <message>" to stderr and ends parsing with CLI::RuntimeError(2),
// which CLI::App::exit() turns into exit code 2 without printing more.

#include <atomic>

#include <CLI/CLI.hpp>

namespace cartpole::cli {

// `stop`: the stop token (stop_signal.h); finished frames are kept.
void add_render_command(CLI::App& app, const std::atomic<bool>* stop = nullptr);

}  // namespace cartpole::cli
