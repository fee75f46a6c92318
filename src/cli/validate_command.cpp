// cartpole validate [--dt DT] [--duration T] [--urdf FILE] [--out DIR]
#include <nlohmann/json.hpp>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cartpole/app/builtin_registry.h"
#include "cartpole/app/run_plan.h"
#include "cartpole/app/validate.h"
#include "cartpole/base/atomic_file.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "commands.h"

namespace cartpole::cli {

int validate_command(const ValidateOptions& o) {
  if (!(o.dt > 0.0 && o.dt <= 0.01)) throw InputError("--dt must be in (0, 0.01] s");
  if (!(o.duration > 0.0 && o.duration <= 1000.0)) throw InputError("--duration must be in (0, 1000] s");
  Scenario scenario = default_scenario();
  scenario.truth.urdf = o.urdf;
  const ValidationReport report = validate_bullet(compile(scenario, "--urdf").scenario.truth.params, o.dt, o.duration);
  std::printf("Bullet plant vs exact equations (dt = %g s, %g s each)\n\n%s\n%s\n", o.dt, o.duration,
              report.table().c_str(), report.passed() ? "all checks passed" : "SOME CHECKS FAILED");
  if (!o.out.empty()) {
    const OutputFolder folder = claim_output_folder({o.out, "", "validate"});
    StagedDir staged(folder.path, "--out");
    write_output_marker(staged.path(), "validate");
    write_file_atomically(staged.path() + "/validate.json", report.json().dump(2) + "\n");
    write_file_atomically(staged.path() + "/validate.md", report.table());
    staged.publish();
  }
  return report.passed() ? 0 : 1;
}

}  // namespace cartpole::cli
