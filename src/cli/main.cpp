// cartpole: sliding-mode control of a cart-pole on analytic and Bullet plants.
// Exit codes: 0 completed, 2 bad input, 3 a rollout stopped early (diverged,
// track_limit), 1 an internal error or a failed `validate` check.
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

#include "cartpole/base/errors.h"
#include "commands.h"
#include "render_command.h"

// LeakSanitizer hook (CARTPOLE_SANITIZE builds): Mesa keeps a few hundred
// bytes per destroyed OSMesa context, which is not this program's leak.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }

int main(int argc, char** argv) {
  CLI::App app{"cartpole: sliding-mode controllers on a cart-pole, analytic and Bullet plants"};
  app.require_subcommand(1);
  int exit_code = 0;
  cartpole::cli::add_run_command(app, exit_code);
  cartpole::cli::add_sweep_command(app, exit_code);
  cartpole::cli::add_merge_command(app, exit_code);
  cartpole::cli::add_fixed_time_command(app, exit_code);
  cartpole::cli::add_compare_command(app, exit_code);
  cartpole::cli::add_validate_command(app, exit_code);
  cartpole::cli::add_linearize_command(app, exit_code);
  cartpole::cli::add_list_command(app, exit_code);
  cartpole::cli::add_plot_command(app, exit_code);
  cartpole::cli::add_render_command(app);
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
