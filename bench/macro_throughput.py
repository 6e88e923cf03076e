#!/usr/bin/env python3
"""Macro steps per second of terraclean/TerritoryCleaningMacro-v0, and the
time of one macro step split into planning (Conditions 1-3 and the A* path
for the chosen push) and physics (control and Box2D until the push ends).

    .venv/bin/python bench/macro_throughput.py [--episodes 50] [--policy primitive|random]

`primitive` steps the paper's model (PrimitivePolicy), one push per step;
`random` takes a uniformly random action that the mask allows, and also
times action_masks(). Episodes are the Kegelring example with seeded
starts. Prints medians over the steps; one core.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium
import numpy as np

import terraclean  # noqa: F401  (registers the envs)
from terraclean.policies import PrimitivePolicy


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--policy", choices=["primitive", "random"], default="primitive")
    parser.add_argument("--scenario", default="kegelring")
    args = parser.parse_args()

    env = gymnasium.make("terraclean/TerritoryCleaningMacro-v0", scenario=args.scenario)
    policy = PrimitivePolicy(env)
    rng = np.random.default_rng(0)
    step_times, planning, physics, masks, sim_seconds = [], [], [], [], []
    steps = 0
    began = time.perf_counter()
    for episode in range(args.episodes):
        observation, info = env.reset(seed=episode)
        done = False
        while not done:
            if args.policy == "primitive":
                action = policy.act(observation, info)
            else:
                mask_began = time.perf_counter()
                mask = env.unwrapped.action_masks()
                masks.append(time.perf_counter() - mask_began)
                action = rng.choice(np.flatnonzero(mask))
            before = info["sim_time"]
            step_began = time.perf_counter()
            observation, _, terminated, truncated, info = env.step(action)
            step_times.append(time.perf_counter() - step_began)
            planning.append(env.unwrapped.step_timing["planning_seconds"])
            physics.append(env.unwrapped.step_timing["physics_seconds"])
            sim_seconds.append(info["sim_time"] - before)
            steps += 1
            done = terminated or truncated
    elapsed = time.perf_counter() - began

    def ms(values: list[float]) -> str:
        return f"{1e3 * statistics.median(values):.3f} ms"

    print(f"{args.policy} policy on {args.scenario}: {args.episodes} episodes, {steps} macro steps in {elapsed:.2f} s")
    print(f"  macro steps/s (whole loop, policy included): {steps / elapsed:,.0f}")
    print(f"  median env.step:  {ms(step_times)}  (simulates a median {statistics.median(sim_seconds):.2f} s)")
    print(f"    planning:       {ms(planning)}")
    print(f"    physics:        {ms(physics)}  (control + Box2D)")
    if masks:
        print(f"  median action_masks(): {ms(masks)}")


if __name__ == "__main__":
    main()
