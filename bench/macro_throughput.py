#!/usr/bin/env python3
"""Macro steps per second of terraclean/TerritoryCleaningMacro-v0 (or -v1),
and the time of one macro step split into planning (Conditions 1-3 and the
A* path for the chosen push, then the examination of the state it leaves)
and physics (control and Box2D until the push ends).

    .venv/bin/python bench/macro_throughput.py [--episodes 50] [--policy primitive|random|extended]
        [--env v0|v1] [--scenario kegelring | --clutter]

`primitive` steps the paper's model (PrimitivePolicy), one push per step;
`extended` the extended planner's choice (v1 only); `random` takes a
uniformly random action that the mask allows, and also times
action_masks(). Episodes are the Kegelring example with seeded starts, or
with --clutter generated Kegelring-like clutter (6-9 cans in a 1 m ring).
On v1 the step examines the state it leaves (to end a hopeless episode), and
action_masks() then reads that examination: its time is in the step's
planning. Prints medians over the steps; one core.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium
import numpy as np

import terraclean  # noqa: F401  (registers the envs)
from terraclean.policies import ExtendedPolicy, PrimitivePolicy


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--policy", choices=["primitive", "random", "extended"], default="primitive")
    parser.add_argument("--env", choices=["v0", "v1"], default="v0")
    parser.add_argument("--scenario", default="kegelring")
    parser.add_argument("--clutter", action="store_true", help="generated 6-9 cans in a 1 m ring instead")
    args = parser.parse_args()

    where = {"scenario": args.scenario}
    if args.clutter:
        where = {"scenario": None, "generator": {"objects": 8, "territory": "circle:0.5", "robot_gap": 0.02}}
        args.scenario = "clutter"
    env = gymnasium.make(f"terraclean/TerritoryCleaningMacro-{args.env}", disable_env_checker=True, **where)
    policy = ExtendedPolicy(env) if args.policy == "extended" else PrimitivePolicy(env)
    rng = np.random.default_rng(0)
    step_times, planning, physics, masks, sim_seconds = [], [], [], [], []
    steps = 0
    began = time.perf_counter()
    for episode in range(args.episodes):
        observation, info = env.reset(seed=episode)
        done = False
        while not done:
            if args.policy != "random":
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

    print(f"{args.policy} policy on {args.scenario}, {args.env}: {args.episodes} episodes, {steps} macro steps in {elapsed:.2f} s")
    print(f"  macro steps/s (whole loop, policy included): {steps / elapsed:,.0f}")
    print(f"  median env.step:  {ms(step_times)}  (simulates a median {statistics.median(sim_seconds):.2f} s)")
    print(f"    planning:       {ms(planning)}")
    print(f"    physics:        {ms(physics)}  (control + Box2D)")
    if masks:
        print(f"  median action_masks(): {ms(masks)}")


if __name__ == "__main__":
    main()
