// sweep(): the CLI's `sweep`, with controllers given as registered names or
// Python controllers, run by the same flow (analysis/sweep_flow.h) into the
// same folder: sweep.csv, sweep.json, plots/.
#include <nlohmann/json.hpp>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "cartpole/analysis/sweep.h"
#include "cartpole/analysis/sweep_flow.h"
#include "cartpole/app/outside_controllers.h"
#include "cartpole/base/errors.h"
#include "cartpole/base/number_format.h"
#include "interruptible.h"
#include "python_controller.h"

namespace py = pybind11;

namespace cartpole::python {

namespace {

// A list of --grid / --random texts, or {key: value}: for the grid (lo, hi,
// n), for random parameters "uniform(a,b)" or "normal(mu,sd)".
std::vector<std::string> axis_texts(const py::object& axes, bool grid) {
  std::vector<std::string> texts;
  if (axes.is_none()) return texts;
  if (!py::isinstance<py::dict>(axes)) return axes.cast<std::vector<std::string>>();
  for (const auto& [key, value] : axes.cast<py::dict>()) {
    std::string text = py::str(key).cast<std::string>() + "=";
    if (grid && !py::isinstance<py::str>(value)) {
      const auto [lo, hi, n] = value.cast<std::tuple<double, double, long long>>();
      text += format_number(lo) + ":" + format_number(hi) + ":" + std::to_string(n);
    } else {
      text += py::str(value).cast<std::string>();
    }
    texts.push_back(text);
  }
  return texts;
}

// Each controller's name in the sweep's rows: a registered name, or
// "python:<Class>" for a Python controller, added to `scenario`'s registry.
// In a dict each label must be that name (the rows carry one name).
std::string controller_names(Scenario& scenario, const py::object& controllers) {
  std::vector<ControllerEntry> entries;
  std::string names;
  const auto add = [&](const std::optional<std::string>& label, const py::handle value) {
    std::string name;
    if (py::isinstance<py::str>(value)) {
      name = scenario.registry->controllers.at(value.cast<std::string>(), "controllers").name;
    } else {
      name = python_controller_name(value);
      // Rollouts overlap on the worker threads: each gets its own copy of the object.
      entries.push_back(python_controller_entry(name, py::reinterpret_borrow<py::object>(value), true));
    }
    if (label && *label != name) {
      throw InputError("controllers: label '" + *label + "': a sweep's rows name each controller by its name; use '" +
                       name + "'");
    }
    names += (names.empty() ? "" : ",") + name;
  };
  if (py::isinstance<py::dict>(controllers)) {
    for (const auto& [label, value] : controllers.cast<py::dict>()) add(py::str(label).cast<std::string>(), value);
  } else {
    for (const py::handle value : controllers) add(std::nullopt, value);
  }
  for (std::size_t i = 0; i < entries.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (entries[i].name == entries[j].name) throw InputError("controllers: " + entries[i].name + " is listed twice");
    }
  }
  if (!entries.empty()) scenario = with_controllers(scenario, std::move(entries));
  return names;
}

py::dict sweep(const py::object& scenario, const py::object& controllers, const py::object& grid,
               const py::object& random, std::uint64_t samples, std::uint64_t seed, const std::string& plant,
               const py::object& overrides, const std::string& shard, unsigned jobs, const std::string& metric,
               bool plots, bool resume, const py::object& out) {
  PyScenario s = as_scenario(scenario);
  const std::vector<std::string> set = override_lines(overrides);
  for (const std::string& line : set) apply_override(s.scenario, line);
  const std::string names = controller_names(s.scenario, controllers);
  analysis::check_metric_list(metric);
  analysis::SweepSpec spec;
  for (const std::string& g : axis_texts(grid, true)) spec.grid.push_back(analysis::parse_grid_axis(g));
  for (const std::string& r : axis_texts(random, false)) spec.random.push_back(analysis::parse_random_param(r));
  if (samples < 1) throw InputError("samples " + std::to_string(samples) + ": must be an integer >= 1");
  spec.samples = samples;
  spec.seed = seed;
  const analysis::SweepPlan plan = analysis::make_sweep_plan(s.scenario, s.origin, set, names, plant, spec);
  analysis::SweepRunOptions options;
  options.out = out.is_none() ? std::string() : py::module_::import("os").attr("fspath")(out).cast<std::string>();
  if (!shard.empty()) options.shard = analysis::parse_shard(shard);
  options.jobs = jobs;
  options.resume = resume;
  options.plots = plots;
  options.metric = metric;
  std::mutex log_mutex;
  std::string log;  // what the CLI prints on stdout
  options.messages.out = [&](const std::string& text) {
    const std::lock_guard<std::mutex> lock(log_mutex);
    log += text;
  };
  options.messages.err = [](const std::string& text) { std::fputs(text.c_str(), stderr); };
  const analysis::SweepRunResult result = run_interruptibly<analysis::SweepRunResult>(
      [&](const std::atomic<bool>* stop) { return analysis::run_sweep_into(plan, options, stop); });
  py::dict d;
  d["dir"] = result.out;
  d["status"] = analysis::to_string(result.end);
  d["log"] = log;
  d["sweep"] = result.end == analysis::SweepEnd::kFinished
                   ? to_python(nlohmann::ordered_json::parse(analysis::sweep_json_text(result.table)))
                   : py::object(py::none());
  return d;
}

}  // namespace

void bind_sweep(py::module_& m) {
  m.def("sweep", &sweep, py::arg("scenario"), py::arg("controllers"), py::arg("grid") = py::none(),
        py::arg("random") = py::none(), py::arg("samples") = 1, py::arg("seed") = 0, py::arg("plant") = "",
        py::arg("overrides") = py::none(), py::arg("shard") = "", py::arg("jobs") = 0,
        py::arg("metric") = metric_key(MetricId::kSettlingTime), py::arg("plots") = true, py::arg("resume") = false,
        py::arg("out") = py::none(),
        "`cartpole sweep`: each controller at every point of a grid and of random draws, into the folder that\n"
        "command writes (out, default renders/<scenario>/sweep): sweep.csv, sweep.json and plots/, staged beside it\n"
        "until done. controllers: a list of registered names and Python controllers, or a dict whose labels are\n"
        "those names (a Python controller is named 'python:<Class>' and copied for each rollout). grid: ['KEY=LO:HI:N']\n"
        "or {key: (lo, hi, n)}; random: ['KEY=uniform(A,B)'] or {key: 'normal(MU,SD)'}; overrides: {key: value}\n"
        "as --set. shard 'K/N', jobs, metric, plots, resume as the CLI's options. Returns {'dir', 'status'\n"
        "('finished', 'interrupted' or 'complete'), 'log' (what the CLI prints), 'sweep' (sweep.json as a dict, or\n"
        "None)}. Ctrl-C stops the rollouts under way within a control period and raises KeyboardInterrupt; the\n"
        "finished ones stay in the pending folder for resume=True.");
}

}  // namespace cartpole::python
