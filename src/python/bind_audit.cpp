// audit(): the CLI's `audit`, with the controllers the claims name given by
// label (registered names or Python controllers), into the same folder:
// audit.json and audit.md.
#include <nlohmann/json.hpp>
#include <algorithm>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cartpole/analysis/audit.h"
#include "cartpole/analysis/progress.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "interruptible.h"
#include "labelled_controllers.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

py::dict audit(const py::object& scenario, const std::vector<std::string>& plants, const py::object& overrides,
               const py::object& claims, const py::object& controllers, const std::optional<unsigned>& jobs,
               const py::object& out) {
  PyScenario s = as_scenario(scenario);
  apply_overrides(s.scenario, overrides);
  analysis::AuditSpec spec;
  spec.scenario_path = s.origin;
  if (!controllers.is_none()) spec.controllers = labelled_controllers(controllers, *s.scenario.registry);
  spec.base = compile(s.scenario, s.origin);
  for (const std::string& p : plants) spec.plants.push_back(spec.base.scenario.registry->plants.at(p, "plants").name);
  spec.jobs = jobs ? *jobs : std::max(1u, std::thread::hardware_concurrency());
  // The claims, their controllers and plants checked before any folder exists, as the CLI checks them.
  spec.claims = read_claims_file(claims.is_none() ? paper_claims_path() : fspath(claims));
  analysis::check_audit_spec(spec);
  const std::string out_dir = fspath(out);
  const std::string default_dir = "renders/" + std::filesystem::path(s.origin).stem().string() + "/audit";
  std::string chosen;
  // Written in a staging folder and published whole; stopped (Ctrl-C),
  // nothing is published, as run() and compare() leave their folders.
  const nlohmann::ordered_json doc = run_interruptibly<nlohmann::ordered_json>([&](const std::atomic<bool>* stop) {
    const OutputFolder folder = claim_output_folder({out_dir, default_dir, "audit"});
    StagedDir staged(folder.path, "--out");
    analysis::AuditSpec run = spec;
    run.out_dir = staged.path();
    run.stop = stop;
    analysis::ProgressLine quiet("audit", analysis::audit_runs(run), false);
    nlohmann::ordered_json done = analysis::run_audit(run, quiet);
    if (stop->load()) return done;
    staged.publish();
    chosen = folder.path;
    return done;
  });
  py::dict d;
  d["dir"] = chosen;
  d["audit"] = to_python(doc);
  return d;
}

}  // namespace

void bind_audit(py::module_& m) {
  m.def("audit", &audit, py::arg("scenario"), py::arg("plants") = std::vector<std::string>{"exact", "bullet"},
        py::arg("overrides") = py::none(), py::arg("claims") = py::none(), py::arg("controllers") = py::none(),
        py::arg("jobs") = py::none(), py::arg("out") = py::none(),
        "`cartpole audit`: which claims survive the choices the paper leaves open: every controller the claims\n"
        "name re-run on each plant under the audit's variants, into the folder that command writes (out, default\n"
        "renders/<scenario>/audit): audit.json and audit.md. claims: a claims file's path, as --claims; None: the\n"
        "paper's (assets/claims/paper.toml). The controllers are those the claims name, by label; controllers\n"
        "({label: registered name or Python controller}) chooses what runs under some of those labels (a label not\n"
        "given runs the registered controller of that name, as the CLI; a label the claims do not name raises\n"
        "ValueError). The variants move the paper's controllers' open choices (controller.aftsmc-do.*,\n"
        "controller.afotvsmc.*): any other controller, a Python one included, runs the same in every variant.\n"
        "jobs: runs in parallel (None: one per core, as --jobs); a Python controller is copied (copy.deepcopy) for\n"
        "each run and takes the GIL for each call. Bad input raises ValueError with the CLI's line before any folder.\n"
        "Returns {'dir', 'audit' (audit.json's document)}. The folder is written beside its place and published\n"
        "whole; Ctrl-C stops the runs within a control period and raises KeyboardInterrupt, publishing nothing.");
}

}  // namespace cartpole::python
