#pragma once
// Runs the cartpole program with an argument vector (posix_spawn, no shell)
// and captures its exit code, stdout and stderr, for CLI tests.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cartpole/base/staged_dir.h"
#include "fresh_dir.h"

namespace cartpole::testing {

struct CliResult {
  int exit_code = -1;
  std::string out;
  std::string err;
  bool killed_by_test = false;  // still running after kPatience, so SIGKILLed (wait_cli)
};

// How long a test waits for a program or for a file it makes: far more than
// any of them takes on a loaded machine, so that only a hang reaches it.
inline constexpr std::chrono::seconds kPatience{120};

// Polls `ready` every 5 ms until it holds or kPatience has passed; whether it held.
template <typename Ready>
bool wait_until(Ready ready) {
  const auto deadline = std::chrono::steady_clock::now() + kPatience;
  while (!ready()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    usleep(5000);
  }
  return true;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shipped paper scenario.
inline const std::string kPaperScenario = std::string(CARTPOLE_ASSET_DIR) + "/scenarios/paper.toml";


// Where a sweep into `out` works until it is finished (analysis/sweep_journal.h).
inline std::string pending_sweep_of(const std::string& out) { return hidden_sibling(out, ".pending"); }

inline int line_count(const std::string& text) {
  int n = 0;
  for (char c : text) n += c == '\n';
  return n;
}

inline CliResult run_cli(const std::vector<std::string>& args) {
  const std::string dir = std::filesystem::temp_directory_path() / ("cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  const std::string out_path = dir + "/stdout", err_path = dir + "/stderr";
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> full{CARTPOLE_CLI_PATH};
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : full) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  CliResult result;
  if (posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0) {
    int status = 0;
    waitpid(pid, &status, 0);
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  posix_spawn_file_actions_destroy(&actions);
  result.out = slurp(out_path);
  result.err = slurp(err_path);
  return result;
}

}  // namespace cartpole::testing

namespace cartpole::testing {

// A cartpole process started in the background (to signal or race it).
struct RunningCli {
  pid_t pid = -1;
  std::string out_path;
  std::string err_path;
};

// Starts the program like run_cli, without waiting; `cwd` (if not empty) is
// its working directory. `tag` keeps the output files of parallel starts apart.
inline RunningCli start_cli(const std::vector<std::string>& args, const std::string& tag,
                            const std::string& cwd = "") {
  const std::string dir = std::filesystem::temp_directory_path() / ("cli_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  RunningCli running{-1, dir + "/stdout_" + tag, dir + "/stderr_" + tag};
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (!cwd.empty()) posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  posix_spawn_file_actions_addopen(&actions, 1, running.out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, running.err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<std::string> full{CARTPOLE_CLI_PATH};
  full.insert(full.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : full) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (posix_spawn(&running.pid, argv[0], &actions, nullptr, argv.data(), environ) != 0) running.pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return running;
}

// Waits for it, at most kPatience: one still running then is SIGKILLed and
// marked killed_by_test. Exit code, or 128 + the signal that killed it.
inline CliResult wait_cli(const RunningCli& running) {
  CliResult result;
  int status = 0;
  pid_t waited = -1;
  if (running.pid > 0) {
    result.killed_by_test = !wait_until([&] { return (waited = waitpid(running.pid, &status, WNOHANG)) != 0; });
    if (result.killed_by_test) {
      kill(running.pid, SIGKILL);
      waited = waitpid(running.pid, &status, 0);
    }
  }
  if (waited == running.pid) result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = slurp(running.out_path);
  result.err = slurp(running.err_path);
  return result;
}

// Runs in `cwd`.
inline CliResult run_cli_in(const std::string& cwd, const std::vector<std::string>& args) {
  return wait_cli(start_cli(args, "in", cwd));
}

}  // namespace cartpole::testing
