"""A PD controller written in Python on the Bullet plant with sensor noise;
plots theta and u (matplotlib, Agg) and saves the run folder.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/pd_bullet_noise.py [--duration 3] [--out DIR]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import cartpole_smc as cp  # noqa: E402


class PD:
    """u = -(kp (theta - theta_d) + kd (theta_dot - theta_d_dot)) on the measured angle."""

    def __init__(self, kp=40.0, kd=6.0):
        self.kp, self.kd = kp, kd

    def reset(self, obs, reference):
        pass

    def update(self, obs, reference, dt):
        return -(self.kp * (obs.theta - reference.value) + self.kd * (obs.theta_dot - reference.rate))


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--duration", type=float, default=3.0)
    parser.add_argument("--out", default="renders/python/pd-bullet-noise")
    args = parser.parse_args()
    scenario = cp.load_scenario(os.path.join(cp._core.ASSET_DIR, "scenarios", "paper.toml"),
                                {"sim.duration": args.duration, "sensor.theta_noise": 0.002,
                                 "sensor.theta_dot_noise": 0.02})
    result = cp.run(scenario, controller=PD(), plant="bullet")
    result.save(args.out)
    tr = result.trajectory
    fig, (a, b) = plt.subplots(2, 1, sharex=True, figsize=(7, 5))
    a.plot(tr["t"], tr["theta_meas"], lw=0.5, label="theta measured")
    a.plot(tr["t"], tr["theta"], label="theta")
    a.plot(tr["t"], tr["theta_ref"], "--", label="theta_ref")
    a.set_ylabel("rad")
    a.legend()
    b.plot(tr["t"], tr["u"])
    b.set_ylabel("u [N]")
    b.set_xlabel("t [s]")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "pd.png"), dpi=100)
    print(f"{result.status}: IAE {result.metrics['iae']:.4g}, max |u| {result.metrics['max_abs_u']:.4g} N -> {args.out}")


if __name__ == "__main__":
    main()
