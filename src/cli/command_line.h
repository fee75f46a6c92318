#pragma once
// The program's command line: every subcommand's options (CLI11), parsed
// into the options of commands.h and handed to the command's body.

#include <atomic>

namespace cartpole::cli {

// Parses `argv` (argv[0] the program) and runs the chosen subcommand.
// Returns the exit code: the command's own; 0 for --help; 2 for bad input,
// after one line "error: <message>" on stderr; 1 for an internal error.
// `stop` (may be null) is the stop token of stop_signal.h.
int run_command_line(int argc, const char* const* argv, const std::atomic<bool>* stop);

}  // namespace cartpole::cli
