#pragma once
// Clean interruption. SIGINT and SIGTERM only set a flag (the program's one
// global, which a signal handler cannot do without); the flag is handed down
// as a stop token, `const std::atomic<bool>*`, that the rollout loop, the
// sweep workers and the render loop poll. The command then keeps what is
// finished, marks what is partial and returns; main exits 128 + the signal
// (130 for SIGINT, 143 for SIGTERM). A second signal kills at once (the
// handler is reset to the default after the first).

#include <atomic>

namespace cartpole::cli {

// Installs the handlers; returns the stop token.
[[nodiscard]] const std::atomic<bool>* install_stop_handlers();
// The signal that stopped the program, 0 if none.
[[nodiscard]] int stop_signal();

}  // namespace cartpole::cli
