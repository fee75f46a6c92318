// compare(): the CLI's `compare`, with controllers given by label: registered
// names or Python controllers, run by the same engine (app/compare.h) into the
// same folder: run folders, compare.json, compare.md, figures/, report.md.
#include <nlohmann/json.hpp>
#include <filesystem>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cartpole/analysis/compare_figures.h"
#include "cartpole/analysis/compare_report.h"
#include "cartpole/analysis/compare_set.h"
#include "cartpole/app/claims_file.h"
#include "cartpole/app/claims_output.h"
#include "cartpole/app/compare.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "interruptible.h"
#include "labelled_controllers.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

py::dict compare(const py::object& scenario, const py::object& controllers, const std::vector<std::string>& plants,
                 const py::object& overrides, std::size_t seeds, const py::object& claims, const py::object& out) {
  PyScenario s = as_scenario(scenario);
  apply_overrides(s.scenario, overrides);
  CompareSpec spec;
  spec.scenario_path = s.origin;
  spec.controllers = labelled_controllers(controllers, *s.scenario.registry);
  spec.base = compile(s.scenario, s.origin);
  for (const std::string& p : plants) spec.plants.push_back(spec.base.scenario.registry->plants.at(p, "plants").name);
  // The seeds and the claims checked before any folder exists, as the CLI checks them.
  spec.seeds = seeds;
  std::vector<std::string> labels;
  for (const CompareController& c : spec.controllers) labels.push_back(c.label);
  spec.claims = claims.is_none() ? default_claims(spec.base.scenario, labels) : read_claims_file(fspath(claims));
  check_compare_spec(spec);
  const std::string out_dir = fspath(out);
  const std::string default_dir = "renders/" + std::filesystem::path(s.origin).stem().string() + "/compare";
  std::string chosen;
  // Written in a staging folder and published whole once everything is
  // written, as the CLI does; stopped (Ctrl-C), nothing is published: `out`
  // keeps what it held, as run() leaves it.
  const CompareResult result = run_interruptibly<CompareResult>([&](const std::atomic<bool>* stop) {
    const OutputFolder folder = claim_output_folder({out_dir, default_dir, "compare"});
    StagedDir staged(folder.path, "--out");
    CompareSpec run = spec;
    run.out_dir = staged.path();
    run.stop = stop;
    CompareResult done = run_compare(run);
    if (done.interrupted) return done;
    const analysis::CompareSet set = analysis::compare_set(run, done);
    (void)analysis::write_compare_figures(set, stop);
    if (stop->load()) return done;
    analysis::write_compare_report(set);
    staged.publish();
    chosen = folder.path;
    return done;
  });
  py::dict d;
  d["dir"] = chosen;
  d["compare"] = to_python(compare_json(spec, result));  // the document compare.json holds, node by node
  d["all_ok"] = result.all_ok;
  return d;
}

}  // namespace

void bind_compare(py::module_& m) {
  m.def("compare", &compare, py::arg("scenario"), py::arg("controllers"),
        py::arg("plants") = std::vector<std::string>{"paper", "exact", "bullet"}, py::arg("overrides") = py::none(),
        py::arg("seeds") = 1, py::arg("claims") = py::none(), py::arg("out") = py::none(),
        "`cartpole compare`: every controller on every plant, into the folder that command writes (out, default\n"
        "renders/<scenario>/compare): '<label>-<plant>/' run folders, compare.json, compare.md, figures/ and report.md.\n"
        "controllers: {label: registered name or Python controller} (or a list of names). seeds: as --seeds, runs each\n"
        "pair with seeds 0 .. seeds-1 (seed k adds k to disturbance.seed and sensor.seed; seed k >= 1 in\n"
        "seeds/<k>/) and reports mean, sd and 95 % interval. claims: a claims file's path, as --claims (the claims name\n"
        "controllers by label); None: the paper's claims for the paper's scenario with 'aftsmc-do' and 'afotvsmc'\n"
        "compared, else none. A bad seed count or claims file raises ValueError with the CLI's line, before any folder.\n"
        "A Python controller is copied (copy.deepcopy) for each run and recorded as 'python:<Class>'. The runs are\n"
        "made one after another; the loop and the files run without the GIL, which a Python controller takes for each\n"
        "call. The folder is written in a staging folder beside it and published whole at the end. Returns {'dir',\n"
        "'compare' (compare.json's document), 'all_ok'}. Ctrl-C stops it within a control period and raises\n"
        "KeyboardInterrupt, publishing nothing: out is left as it was (absent, or the earlier folder untouched).");
}

}  // namespace cartpole::python
