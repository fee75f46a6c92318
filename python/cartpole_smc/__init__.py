"""cartpole-smc from Python.

The C++ testbed's scenarios, runs and loop, bound with pybind11:

    import cartpole_smc as cp
    s = cp.load_scenario("assets/scenarios/paper.toml", {"sim.duration": 2.0})
    r = cp.run(s, controller="aftsmc-do", plant="bullet")
    r.trajectory["theta"]      # numpy float64, a column of trajectory.csv
    r.summary["metrics"]       # summary.json as a dict
    r.save("renders/py-run")   # the run folder `cartpole run --out` writes
    cp.compare(s, {"mine": MyController(), "lqr": "lqr"}, out="renders/py-compare")
    cp.audit(s, plants=["exact"], out="renders/py-audit")   # `cartpole audit`'s folder
    cp.sweep(s, [MyController(), "lqr"], grid={"initial.theta": (0.1, 0.5, 5)}, out="renders/py-sweep")

Simulator steps the loop by hand; CartPoleEnv wraps it in the Gymnasium API.
Bad input raises ValueError (InputError) with the line the CLI prints.
"""

from ._core import (  # noqa: F401
    Constraints,
    Controller,
    ControllerContext,
    InputError,
    NominalModel,
    Observation,
    ReferenceSample,
    Renderer,
    Result,
    Scenario,
    Simulator,
    State,
    audit,
    compare,
    load_scenario,
    make_controller,
    metric_table,
    render_frames,
    render_video,
    run,
    sweep,
)
from .env import CartPoleEnv  # noqa: F401

__all__ = [
    "CartPoleEnv",
    "Constraints",
    "Controller",
    "ControllerContext",
    "InputError",
    "NominalModel",
    "Observation",
    "ReferenceSample",
    "Renderer",
    "Result",
    "Scenario",
    "Simulator",
    "State",
    "audit",
    "compare",
    "load_scenario",
    "make_controller",
    "metric_table",
    "render_frames",
    "render_video",
    "run",
    "sweep",
]
