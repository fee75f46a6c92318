// cartpole: sliding-mode control of a cart-pole on analytic and Bullet plants.
// Exit codes: 0 completed, 2 bad input or environment (a file, folder or
// disk the user can fix), 3 a rollout stopped early (diverged, track_limit),
// 4 `replay` found a difference, 130/143 interrupted by SIGINT/SIGTERM
// (what finished is kept), 1 an internal error or a failed `validate` check.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cartpole/base/errors.h"
#include "commands.h"
#include "render_command.h"
#include "stop_signal.h"

// LeakSanitizer hook (CARTPOLE_SANITIZE builds): Mesa keeps a few hundred
// bytes per destroyed OSMesa context, which is not this program's leak.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

namespace {

// An interrupted command exits 128 + the signal, whatever it returned.
int finish(int code) {
  const int sig = cartpole::cli::stop_signal();
  return sig != 0 ? 128 + sig : code;
}

int run(int argc, char** argv) {
  const std::atomic<bool>* stop = cartpole::cli::install_stop_handlers();
  CLI::App app{"cartpole: sliding-mode controllers on a cart-pole, analytic and Bullet plants"};
  app.require_subcommand(1);
  int exit_code = 0;
  cartpole::cli::add_run_command(app, exit_code, stop);
  cartpole::cli::add_sweep_command(app, exit_code, stop);
  cartpole::cli::add_merge_command(app, exit_code);
  cartpole::cli::add_fixed_time_command(app, exit_code, stop);
  cartpole::cli::add_compare_command(app, exit_code, stop);
  cartpole::cli::add_validate_command(app, exit_code);
  cartpole::cli::add_linearize_command(app, exit_code);
  cartpole::cli::add_list_command(app, exit_code);
  cartpole::cli::add_replay_command(app, exit_code);
  cartpole::cli::add_plot_command(app, exit_code);
  cartpole::cli::add_audit_command(app, exit_code, stop);
  cartpole::cli::add_render_command(app, stop);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command that already printed its error line
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s (see --help)\n", e.what());
    return 2;
  } catch (const cartpole::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) { return finish(run(argc, argv)); }
