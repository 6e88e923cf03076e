#!/usr/bin/env python3
"""Environment steps per second while Stable-Baselines3 trains: PPO on
terraclean/TerritoryCleaning-v0 (velocity) against the same PPO on
Gymnasium's LunarLander-v3, in the same run, and MaskablePPO on
terraclean/TerritoryCleaningMacro-v1.

    .venv/bin/pip install ".[bench]"      # Box2D for LunarLander
    .venv/bin/python bench/train_throughput.py [--timesteps 65536] [--repeats 3]
        [--num-envs 16] [--threads 2] [--macro-timesteps 1024]

The figure a user feels is not the raw env step but training: rollouts
(the policy's forward pass and the env steps) and the updates together.
Both PPO runs use the same settings, chosen for fast environments as
EnvPool's benchmarks are: ``--num-envs`` envs, 128 steps per env and
rollout, minibatches of half a rollout, 4 epochs, the default 64-64 MLP,
torch on ``--threads`` threads. terraclean's envs are the native vector env
(``TerritoryCleaningVectorEnv(...).to_sb3()``, stepped by ``--threads`` C++
threads); LunarLander's are SB3's DummyVecEnv, its default. Each run trains
``--timesteps`` env steps from scratch (model construction and the first
reset are not timed) and the median of ``--repeats`` runs is reported, with
the ratio. MaskablePPO on the macro env (one push per step, milliseconds
each) has no peer; its figure is env steps (pushes) per second.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium
import torch
from sb3_contrib import MaskablePPO
from stable_baselines3 import PPO
from stable_baselines3.common.env_util import make_vec_env
from tqdm import tqdm

import terraclean  # noqa: F401  (registers the envs)
from terraclean.vector import TerritoryCleaningVectorEnv


def ppo_settings(num_envs: int) -> dict:
    """The PPO settings both velocity runs share."""
    n_steps = 128
    return {"n_steps": n_steps, "batch_size": n_steps * num_envs // 2, "n_epochs": 4, "device": "cpu", "verbose": 0}


def timed_learn(model, timesteps: int) -> float:
    """Env steps per second of model.learn(timesteps)."""
    began = time.perf_counter()
    model.learn(total_timesteps=timesteps)
    return model.num_timesteps / (time.perf_counter() - began)


def terraclean_ppo(args: argparse.Namespace, seed: int) -> float:
    envs = TerritoryCleaningVectorEnv(args.num_envs, num_threads=args.threads).to_sb3()
    model = PPO("MlpPolicy", envs, seed=seed, **ppo_settings(args.num_envs))
    try:
        return timed_learn(model, args.timesteps)
    finally:
        envs.close()


def lunar_lander_ppo(args: argparse.Namespace, seed: int) -> float:
    envs = make_vec_env("LunarLander-v3", n_envs=args.num_envs, seed=seed)
    model = PPO("MlpPolicy", envs, seed=seed, **ppo_settings(args.num_envs))
    try:
        return timed_learn(model, args.timesteps)
    finally:
        envs.close()


def macro_maskable_ppo(args: argparse.Namespace, seed: int) -> float:
    envs = TerritoryCleaningVectorEnv(
        args.num_envs, num_threads=args.threads, action_mode="macro", macro_actions="extended"
    ).to_sb3()
    n_steps = max(1, args.macro_timesteps // (2 * args.num_envs))
    model = MaskablePPO(
        "MlpPolicy", envs, seed=seed, n_steps=n_steps, batch_size=n_steps * args.num_envs // 2, n_epochs=4,
        device="cpu", verbose=0,
    )
    try:
        return timed_learn(model, args.macro_timesteps)
    finally:
        envs.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timesteps", type=int, default=65536, help="env steps per PPO run (default 65536)")
    parser.add_argument("--macro-timesteps", type=int, default=1024, help="env steps of the MaskablePPO run")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--num-envs", type=int, default=16)
    parser.add_argument("--threads", type=int, default=2, help="torch threads and C++ env threads (default 2)")
    args = parser.parse_args()
    torch.set_num_threads(args.threads)
    gymnasium.make("LunarLander-v3").close()  # fail early without Box2D

    ours, lunar, macro = [], [], []
    runs = [("terraclean PPO", terraclean_ppo, ours), ("LunarLander PPO", lunar_lander_ppo, lunar),
            ("terraclean MaskablePPO", macro_maskable_ppo, macro)]
    with tqdm(total=args.repeats * len(runs), desc="training runs", unit="run") as progress:
        for repeat in range(args.repeats):
            for name, run, rates in runs:
                progress.set_postfix_str(name)
                rates.append(run(args, repeat))
                progress.update()
    ours_median, lunar_median = statistics.median(ours), statistics.median(lunar)
    print(f"PPO, {args.num_envs} envs, {args.timesteps} steps a run, median of {args.repeats}:")
    print(f"  terraclean/TerritoryCleaning-v0 (native vector env): {ours_median:8.0f} env steps/s")
    print(f"  LunarLander-v3 (DummyVecEnv):                        {lunar_median:8.0f} env steps/s")
    print(f"  ratio: {ours_median / lunar_median:.2f}x")
    print(f"MaskablePPO on terraclean/TerritoryCleaningMacro-v1, {args.macro_timesteps} steps a run: "
          f"{statistics.median(macro):.1f} env steps (pushes)/s")


if __name__ == "__main__":
    main()
