#pragma once
// Each subcommand registers itself on the program's CLI11 app. A command's
// callback throws InputError for bad input (exit 2) and sets `exit_code` to
// the command's result otherwise.

// `stop` is the stop token (stop_signal.h): a command that sees it set keeps
// what it finished, marks what is partial and returns; main then exits
// 128 + the signal.

#include <atomic>

#include <CLI/CLI.hpp>

namespace cartpole::cli {

void add_run_command(CLI::App& app, int& exit_code, const std::atomic<bool>* stop);
void add_sweep_command(CLI::App& app, int& exit_code, const std::atomic<bool>* stop);
void add_merge_command(CLI::App& app, int& exit_code);
void add_fixed_time_command(CLI::App& app, int& exit_code, const std::atomic<bool>* stop);
void add_compare_command(CLI::App& app, int& exit_code, const std::atomic<bool>* stop);
void add_validate_command(CLI::App& app, int& exit_code);
void add_linearize_command(CLI::App& app, int& exit_code);
void add_list_command(CLI::App& app, int& exit_code);
void add_replay_command(CLI::App& app, int& exit_code);
void add_plot_command(CLI::App& app, int& exit_code);
void add_audit_command(CLI::App& app, int& exit_code, const std::atomic<bool>* stop);

}  // namespace cartpole::cli
