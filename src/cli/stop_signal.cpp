#include "stop_signal.h"

#include <csignal>

namespace cartpole::cli {

namespace {

// The one global: what a signal handler may touch (lock-free atomics).
struct StopState {
  std::atomic<bool> requested{false};
  std::atomic<int> signal{0};
};
StopState g_stop;  // NOLINT: the signal handler's flag
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free);

extern "C" void on_stop_signal(int sig) {
  int expected = 0;
  g_stop.signal.compare_exchange_strong(expected, sig);
  g_stop.requested.store(true);
}

}  // namespace

const std::atomic<bool>* install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND | SA_RESTART;  // a second signal: the default action, at once
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return &g_stop.requested;
}

int stop_signal() { return g_stop.signal.load(); }

}  // namespace cartpole::cli
