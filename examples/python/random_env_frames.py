"""Random actions in CartPoleEnv, a few rendered frames saved as PNG.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/random_env_frames.py [--steps 300] [--every 100] [--out DIR]
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import cartpole_smc as cp  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--steps", type=int, default=300)
    parser.add_argument("--every", type=int, default=100)
    parser.add_argument("--out", default="renders/python/random-env")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    env = cp.CartPoleEnv(render_mode="rgb_array", width=320, height=240)
    env.action_space.seed(0)
    obs, info = env.reset(seed=0)
    total, saved = 0.0, 0
    for k in range(args.steps):
        obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
        total += reward
        if k % args.every == 0:
            plt.imsave(os.path.join(args.out, f"frame-{k:05d}.png"), env.render())
            saved += 1
        if terminated or truncated:
            break
    env.close()
    print(f"{k + 1} steps, return {total:g}, {info['status']}, {saved} frames -> {args.out}")


if __name__ == "__main__":
    main()
