"""How the paper's AFTSMC-DO copes with a heavier or lighter pole on Bullet:
the IAE and peak force over truth.pole_mass.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/mass_sweep.py [--duration 2] [--masses 0.05,0.1,0.2]
"""

import argparse
import os

import cartpole_smc as cp


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--duration", type=float, default=2.0)
    parser.add_argument("--masses", default="0.05,0.08,0.1,0.12,0.15,0.2")
    args = parser.parse_args()
    base = cp.load_scenario(os.path.join(cp._core.ASSET_DIR, "scenarios", "paper.toml"),
                            {"sim.duration": args.duration})
    print(f"{'pole_mass':>10} {'status':>10} {'iae':>10} {'max|u|':>10}")
    for mass in (float(m) for m in args.masses.split(",")):
        r = cp.run(base, plant="bullet", overrides={"truth.pole_mass": mass})
        m = r.metrics
        print(f"{mass:10.3f} {r.status:>10} {m['iae']:10.4g} {m['max_abs_u']:10.4g}")


if __name__ == "__main__":
    main()
