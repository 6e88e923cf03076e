#!/usr/bin/env python3
"""Steps per second of terraclean/TerritoryCleaning-v0 against Gymnasium's
LunarLander-v3 (pybox2d), in the same run: random actions, no rendering, one
core, episodes reset as they end.

    .venv/bin/pip install ".[bench]"      # Box2D and pygame for LunarLander
    .venv/bin/python bench/env_throughput.py [--steps 20000] [--repeats 5]

Prints the median steps per second of each and their ratio.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium

import terraclean  # noqa: F401  (registers the env)


def steps_per_second(env_id: str, steps: int, seed: int) -> float:
    env = gymnasium.make(env_id)
    env.reset(seed=seed)
    env.action_space.seed(seed)
    actions = [env.action_space.sample() for _ in range(steps)]
    began = time.perf_counter()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    elapsed = time.perf_counter() - began
    env.close()
    return steps / elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=20000)
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    ours, lunar = [], []
    for repeat in range(args.repeats):
        ours.append(steps_per_second("terraclean/TerritoryCleaning-v0", args.steps, repeat))
        lunar.append(steps_per_second("LunarLander-v3", args.steps, repeat))
    ours_median, lunar_median = statistics.median(ours), statistics.median(lunar)
    print(f"terraclean/TerritoryCleaning-v0: {ours_median:10.0f} steps/s (median of {args.repeats})")
    print(f"LunarLander-v3:                  {lunar_median:10.0f} steps/s")
    print(f"ratio: {ours_median / lunar_median:.2f}x")


if __name__ == "__main__":
    main()
