// cartpole: sliding-mode control of a cart-pole on analytic and Bullet plants.
// Exit codes: 0 completed, 2 bad input or environment (a file, folder or
// disk the user can fix), 3 a rollout stopped early (diverged, track_limit),
// 4 `replay` found a difference, 130/143 interrupted by SIGINT/SIGTERM
// (what finished is kept), 1 an internal error or a failed `validate` check.
#include "command_line.h"
#include "stop_signal.h"

// LeakSanitizer hook (CARTPOLE_SANITIZE builds): Mesa keeps a few hundred
// bytes per destroyed OSMesa context, which is not this program's leak.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
// And no "Suppressions used" table at exit: an error stays one line on stderr.
extern "C" const char* __lsan_default_options() { return "print_suppressions=0"; }

int main(int argc, char** argv) {
  const std::atomic<bool>* stop = cartpole::cli::install_stop_handlers();
  const int code = cartpole::cli::run_command_line(argc, argv, stop);
  // An interrupted command exits 128 + the signal, whatever it returned.
  const int sig = cartpole::cli::stop_signal();
  return sig != 0 ? 128 + sig : code;
}
