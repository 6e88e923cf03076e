#!/usr/bin/env python3
"""Steps per second of terraclean/TerritoryCleaning-v0 against Gymnasium's
LunarLander-v3 (pybox2d), and of terraclean's native vector env against the
single env, in the same run: random actions, no rendering, episodes reset as
they end.

    .venv/bin/pip install ".[bench]"      # Box2D and pygame for LunarLander
    .venv/bin/python bench/env_throughput.py [--steps 50000] [--repeats 5]
                                             [--num-envs 8] [--threads 2]

Prints the median steps per second of each and their ratios:

- the single env (``gymnasium.make``) and LunarLander-v3, on one core;
- the single env with image observations (96 x 96 RGB) against the same
  env with vector observations: the cost of a step with its image;
- ``terraclean.vector.TerritoryCleaningVectorEnv`` with ``--num-envs`` envs
  stepped by ``--threads`` C++ threads (the calling thread is one of them);
- ``gymnasium.vector.SyncVectorEnv`` over the same number of single envs, the
  slower baseline (one Python call per env per step, one core);
- a loop with a policy's forward pass (a 64-64 tanh MLP in torch, on one
  thread) between steps: synchronous, ``actions = policy(observations)``
  then ``step(actions)`` on one vector env of ``--num-envs`` envs, against
  the asynchronous pattern of EnvPool, two such vector envs in turn, where
  the policy computes one's actions while the other steps
  (``send``/``recv``). Both count env steps at the same batch size.

For a fair comparison, every contender takes the same total number of env
steps (``--steps``; a vector env takes ``--steps / --num-envs`` batch steps
and counts ``N`` env steps per batch), on the same scenario, with random
actions drawn from its action space before the clock starts, so that
sampling is not timed; episode resets (the vector envs' autoresets) are
timed in all of them. The default of 8 envs is a common batch size for
on-policy training and enough for the threads to have work to share; more
envs amortise the per-batch Python cost further.
"""

from __future__ import annotations

import argparse
import statistics
import time

import gymnasium
import numpy as np
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import terraclean  # noqa: F401  (registers the env)
from terraclean.vector import TerritoryCleaningVectorEnv

ENV_ID = "terraclean/TerritoryCleaning-v0"


def steps_per_second(env_id: str, steps: int, seed: int, **kwargs) -> float:
    """Steps per second of gymnasium.make(env_id, **kwargs), resetting as episodes end."""
    env = gymnasium.make(env_id, **kwargs)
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


def vector_steps_per_second(envs: gymnasium.vector.VectorEnv, steps: int, seed: int) -> float:
    """Env steps per second (batch steps times num_envs); the vector env autoresets."""
    batches = max(1, steps // envs.num_envs)
    envs.reset(seed=seed)
    envs.action_space.seed(seed)
    actions = [envs.action_space.sample() for _ in range(batches)]
    began = time.perf_counter()
    for action in actions:
        envs.step(action)
    elapsed = time.perf_counter() - began
    envs.close()
    return batches * envs.num_envs / elapsed


def image_cost_ratio(steps: int, seed: int) -> float:
    """Seconds per step with image observations over seconds per step with vector ones."""
    vector = steps_per_second(ENV_ID, steps, seed, observation="vector")
    image = steps_per_second(ENV_ID, steps, seed, observation="image")
    return vector / image


def mlp_policy(observation_size: int):
    """A policy's forward pass: SB3's default 64-64 tanh actor, in torch on one thread."""
    import torch

    torch.set_num_threads(1)
    torch.manual_seed(0)
    net = torch.nn.Sequential(
        torch.nn.Linear(observation_size, 64), torch.nn.Tanh(), torch.nn.Linear(64, 64), torch.nn.Tanh(),
        torch.nn.Linear(64, 2), torch.nn.Tanh(),
    )

    def act(observations: np.ndarray) -> np.ndarray:
        with torch.inference_mode():
            return net(torch.from_numpy(observations)).numpy()

    return act


def policy_loop_rates(num_envs: int, threads: int, steps: int, seed: int) -> tuple[float, float]:
    """Env steps per second of the synchronous and the asynchronous policy loop."""
    batches = max(2, steps // num_envs)
    envs = TerritoryCleaningVectorEnv(num_envs, num_threads=threads)
    act = mlp_policy(envs.single_observation_space.shape[0])
    observations, _ = envs.reset(seed=seed)
    began = time.perf_counter()
    for _ in range(batches):
        observations = envs.step(act(observations))[0]
    synchronous = batches * num_envs / (time.perf_counter() - began)
    envs.close()

    first = TerritoryCleaningVectorEnv(num_envs, num_threads=threads)
    second = TerritoryCleaningVectorEnv(num_envs, num_threads=threads)
    first_observations, _ = first.reset(seed=seed)
    second_observations, _ = second.reset(seed=seed + num_envs)
    began = time.perf_counter()
    first.send(act(first_observations))
    for _ in range(batches // 2):
        second.send(act(second_observations))  # while the first steps
        first_observations = first.recv()[0]
        first.send(act(first_observations))  # while the second steps
        second_observations = second.recv()[0]
    first.recv()
    asynchronous = (batches // 2 * 2 + 1) * num_envs / (time.perf_counter() - began)
    first.close()
    second.close()
    return synchronous, asynchronous


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=50000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--num-envs", type=int, default=8, help="envs in each vector env (default 8)")
    parser.add_argument("--threads", type=int, default=2, help="C++ threads of the native vector env (default 2)")
    args = parser.parse_args()
    ours, lunar, native, sync, image_ratio, loop_sync, loop_async = [], [], [], [], [], [], []
    for repeat in range(args.repeats):
        image_ratio.append(image_cost_ratio(args.steps // 4, repeat))
        synchronous, asynchronous = policy_loop_rates(args.num_envs, args.threads, args.steps, repeat)
        loop_sync.append(synchronous)
        loop_async.append(asynchronous)
        ours.append(steps_per_second(ENV_ID, args.steps, repeat))
        lunar.append(steps_per_second("LunarLander-v3", args.steps, repeat))
        native.append(
            vector_steps_per_second(
                TerritoryCleaningVectorEnv(args.num_envs, num_threads=args.threads), args.steps, repeat
            )
        )
        sync.append(
            vector_steps_per_second(
                SyncVectorEnv(
                    [lambda: gymnasium.make(ENV_ID) for _ in range(args.num_envs)],
                    autoreset_mode=AutoresetMode.NEXT_STEP,
                ),
                args.steps,
                repeat,
            )
        )
    ours_median, lunar_median = statistics.median(ours), statistics.median(lunar)
    native_median, sync_median = statistics.median(native), statistics.median(sync)
    print(f"terraclean/TerritoryCleaning-v0: {ours_median:10.0f} steps/s (median of {args.repeats})")
    print(f"LunarLander-v3:                  {lunar_median:10.0f} steps/s")
    print(f"ratio: {ours_median / lunar_median:.2f}x")
    native_label = f"TerritoryCleaningVectorEnv ({args.num_envs} envs, {args.threads} threads):"
    sync_label = f"SyncVectorEnv ({args.num_envs} single envs):"
    width = max(len(native_label), len(sync_label))
    print(f"{native_label:<{width}} {native_median:10.0f} env steps/s, {native_median / ours_median:.2f}x the single env")
    print(f"{sync_label:<{width}} {sync_median:10.0f} env steps/s, {sync_median / ours_median:.2f}x the single env")
    print(f"native vector env / SyncVectorEnv: {native_median / sync_median:.2f}x")
    print(f"image observations: a step costs {statistics.median(image_ratio):.2f}x a vector-mode step")
    sync_loop, async_loop = statistics.median(loop_sync), statistics.median(loop_async)
    print(f"policy loop, synchronous step():        {sync_loop:10.0f} env steps/s")
    print(f"policy loop, send()/recv() on two envs: {async_loop:10.0f} env steps/s, {async_loop / sync_loop:.2f}x")


if __name__ == "__main__":
    main()
