// run(): the CLI's `run`, with the result in memory, or with its rows
// streamed into a run folder (out=DIR) so that memory does not grow with the
// duration; Result.save writes the run folder the CLI writes.
#include <nlohmann/json.hpp>
#include <memory>
#include <span>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "bindings.h"
#include "cartpole/app/outside_controllers.h"
#include "cartpole/app/plants.h"
#include "cartpole/app/run_output.h"
#include "cartpole/app/run_scenario.h"
#include "cartpole/base/output_folder.h"
#include "cartpole/base/staged_dir.h"
#include "cartpole/base/run_folder.h"
#include "cartpole/sim/metric_table.h"
#include "interruptible.h"
#include "python_controller.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

py::dict trajectory_dict(const Trajectory& tr) {
  py::dict columns;
  for (std::size_t c = 0; c < tr.column_count(); ++c) {
    const std::span<const double> values = tr.column(c);
    columns[py::str(tr.column_name(c))] = py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
  }
  return columns;
}

// `cartpole run --out DIR`'s claim on DIR: a run's folder or a new one,
// locked against every other writer (the CLI, another thread) until the
// returned folder is destroyed; refused with the CLI's message.
OutputFolder claim_run_folder(const std::string& dir) { return claim_output_folder({dir, "", "run"}); }

// The run streamed into a staging folder published as `out` (the CLI's
// `run --out`): the folder holds either the old run or this one, and stays
// as it was when `stop` is set (Ctrl-C: the run is dropped).
RunOutcome run_into(const RunPlan& plan, const std::string& out, const std::atomic<bool>* stop) {
  const OutputFolder folder = claim_run_folder(out);
  StagedDir staged(folder.path, "--out");
  RunOutcome outcome = run_plan_into(plan, staged.path(), stop);
  if (!stop->load()) staged.publish();
  return outcome;
}

PyResult run(const py::object& scenario, const py::object& controller, const py::object& plant,
             const py::object& overrides, const py::object& out) {
  PyScenario s = as_scenario(scenario);
  apply_overrides(s.scenario, overrides);
  if (!controller.is_none()) select_controller(s.scenario, controller);
  if (!plant.is_none()) s.scenario.select_plant(plant.cast<std::string>());
  const RunPlan plan = compile(s.scenario, s.origin);
  const std::string dir = fspath(out);
  // The loop runs without the GIL; a Python controller takes it for each call.
  RunOutcome outcome = run_interruptibly<RunOutcome>([&](const std::atomic<bool>* stop) {
    return dir.empty() ? run_plan(plan, stop) : run_into(plan, dir, stop);
  });
  return {std::move(outcome), s.origin, dir};
}

}  // namespace

void select_controller(Scenario& scenario, const py::handle& controller) {
  if (py::isinstance<py::str>(controller)) {
    scenario.select_controller(controller.cast<std::string>());
    return;
  }
  const std::string name = python_controller_name(controller);
  scenario = with_controllers(
      scenario, {python_controller_entry(name, py::reinterpret_borrow<py::object>(controller), false)});
  scenario.select_controller(name);
}

Trajectory PyResult::trajectory() const {
  return dir.empty() ? outcome.result.trajectory : read_trajectory_csv(run_file_path(dir, RunFile::kTrajectory));
}

void bind_run(py::module_& m) {
  py::class_<PyResult>(m, "Result", "One finished rollout: the CLI's run folder, in memory or (out=DIR) on disk.")
      .def_property_readonly("trajectory", [](const PyResult& r) { return trajectory_dict(r.trajectory()); },
                             "{trajectory.csv column: 1-D float64 array}; NaN where the CSV is empty. Read from "
                             "out/trajectory.csv when the run streamed there.")
      .def_property_readonly("dir", [](const PyResult& r) { return r.dir.empty() ? py::object(py::none()) : py::object(py::str(r.dir)); },
                             "The run folder the rows streamed into (run(..., out=DIR)), else None.")
      .def_property_readonly("summary", [](const PyResult& r) { return to_python(summary_json(r.outcome)); },
                             "The summary.json document as a dict.")
      .def_property_readonly("metrics", [](const PyResult& r) { return to_python(metrics_json(r.outcome)); },
                             "summary['metrics'].")
      .def_property_readonly("status", [](const PyResult& r) { return std::string(to_string(r.outcome.result.status)); },
                             "'ok', 'diverged', 'track_limit' or 'controller_error'.")
      .def_property_readonly("reason", [](const PyResult& r) { return r.outcome.result.reason; },
                             "Why the run stopped; empty when ok.")
      .def_property_readonly("scenario", [](const PyResult& r) { return PyScenario{r.outcome.scenario, r.origin}; },
                             "The scenario as run, truth resolved.")
      .def("save",
           [](const PyResult& r, const std::string& dir) {
             const OutputFolder folder = claim_run_folder(dir);
             RunOutcome run = r.outcome;
             if (!r.dir.empty()) run.result.trajectory = r.trajectory();
             write_run(folder.path, run);
           },
           py::arg("dir"), "Writes trajectory.csv, summary.json and scenario.toml into dir, as `cartpole run --out dir`:\n"
           "a folder that command refuses (another command's, one of other files, one another writer holds)\n"
           "raises ValueError with its message and is left as it was.")
      .def("__repr__", [](const PyResult& r) {
        return "Result(" + std::string(to_string(r.outcome.result.status)) + ", " +
               std::to_string(r.outcome.result.samples) + " samples)";
      });

  m.def(
      "metric_table",
      [] {
        py::list table;
        for (const MetricInfo& info : metric_table()) {
          py::dict d;
          d["key"] = info.key;
          d["unit"] = info.unit;
          d["meaning"] = info.meaning;
          d["lower_is_better"] = info.lower_is_better;
          d["computed"] = info.computed;
          d["applies"] = info.applies;
          table.append(d);
        }
        return table;
      },
      "The metrics of Result.metrics (summary.json), in its order: key, unit, meaning, lower_is_better, "
      "computed (how) and applies (when it has a value; else None).");

  m.def("run", &run, py::arg("scenario"), py::arg("controller") = py::none(), py::arg("plant") = py::none(),
        py::arg("overrides") = py::none(), py::arg("out") = py::none(),
        "One rollout, as `cartpole run`: scenario (a Scenario or a file's path), overrides ({key: value}, as --set), then controller and plant\n"
        "selected by name, validated and run. `controller` may also be a Python controller: an object with\n"
        "update(obs, reference, dt) -> float (and optionally reset, configure, signals/telemetry, nominal_model: see\n"
        "PythonController in _core.pyi), or a callable f(obs, reference, dt); it is recorded as 'python:<Class>' (a\n"
        "function: 'python:<name>') in summary.json and scenario.toml, which `cartpole replay` refuses. An exception in\n"
        "it stops the run as 'controller_error' with the exception as the reason; KeyboardInterrupt and SystemExit\n"
        "propagate. With out=DIR the rows stream into DIR/trajectory.csv as `cartpole run --out DIR` writes it (memory\n"
        "does not grow with the duration) and Result.trajectory reads them from there; DIR is claimed as that command\n"
        "claims it (see Result.save). The loop runs without the GIL (a Python controller takes it for each call);\n"
        "Ctrl-C stops it within a control period and raises KeyboardInterrupt, publishing nothing.");

  py::class_<Controller, std::unique_ptr<Controller>>(m, "Controller", "A registered C++ controller.")
      .def_property_readonly("name", [](const Controller& c) { return std::string(c.name()); })
      .def("reset", &Controller::reset, py::arg("obs"), py::arg("reference"))
      .def("update", &Controller::update, py::arg("obs"), py::arg("reference"), py::arg("dt"));
  m.def("make_controller", [](const PyScenario& s) { return make_controller(compile(s.scenario, s.origin)); }, py::arg("scenario"),
        "The scenario's selected controller, built with its nominal model (for stepping a Simulator by hand).");
}

}  // namespace cartpole::python
