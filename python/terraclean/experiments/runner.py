"""The worker's side: run a chunk of episodes of one policy on one scenario.

Everything here is picklable and imports nothing heavy, so that the process
pool and Ray can run ``run_chunk`` in a fresh interpreter.
"""

from __future__ import annotations

import time
import warnings
from dataclasses import dataclass
from typing import Any, Callable

import gymnasium

import terraclean
from terraclean.experiments.scenarios import ScenarioSpec
from terraclean.experiments.seeds import episode_seed
from terraclean.policies import registry

__all__ = ["PolicyRef", "Chunk", "run_chunk", "ENV_IDS", "GENERATOR_RETRIES"]

ENV_IDS = {"velocity": "terraclean/TerritoryCleaning-v0", "macro": "terraclean/TerritoryCleaningMacro-v0"}

#: Seeds tried per episode when the generator cannot pack a scenario.
GENERATOR_RETRIES = 20


@dataclass(frozen=True)
class PolicyRef:
    """A policy as a worker makes it."""

    label: str                      # the table's "policy" column
    action_mode: str                # "velocity" or "macro"
    name: str | None = None         # a registered name ("ppo:model.zip"), made by the registry
    factory: Callable[[gymnasium.Env], Any] | None = None  # or factory(env) -> policy
    env_kwargs: tuple[tuple[str, Any], ...] = ()  # env settings the policy needs (macro_actions, ...)

    def make_env(self, scenario: ScenarioSpec) -> gymnasium.Env:
        """The env of the policy's action mode and settings on ``scenario``."""
        with warnings.catch_warnings():
            # v0 stays for the policies and saved models made for it: no need to say v1 exists.
            warnings.filterwarnings("ignore", message=".*is out of date", category=DeprecationWarning)
            return gymnasium.make(
                ENV_IDS[self.action_mode], disable_env_checker=True, **dict(self.env_kwargs), **scenario.env_kwargs()
            )

    def make(self, env: gymnasium.Env):
        if self.factory is not None:
            return self.factory(env)
        return registry.make(self.name, env)


@dataclass(frozen=True)
class Chunk:
    """Episodes ``episodes`` (indices) of ``policy`` on ``scenario``."""

    policy: PolicyRef
    scenario: ScenarioSpec
    seed: int
    episodes: tuple[int, ...]


def _reset(env: gymnasium.Env, chunk: Chunk, episode: int):
    error: Exception | None = None
    for attempt in range(GENERATOR_RETRIES if chunk.scenario.generator is not None else 1):
        seed = episode_seed(chunk.seed, chunk.scenario.key, episode, attempt)
        try:
            observation, info = env.reset(seed=seed)
            return seed, observation, info
        except terraclean.GeneratorError as caught:
            error = caught
    raise terraclean.GeneratorError(
        f"scenario {chunk.scenario.label!r}, episode {episode}: the generator packed no scenario in "
        f"{GENERATOR_RETRIES} seeds (last: {error}); ask for fewer objects, a smaller gap or a larger territory"
    )


def _count(info: dict[str, Any], policy: Any, key: str) -> int | None:
    value = info.get(key)
    if value is None:
        value = getattr(policy, key, None)
    return None if value is None else int(value)


def _episode(env: gymnasium.Env, policy: Any, chunk: Chunk, episode: int) -> dict[str, Any]:
    wall = time.perf_counter()
    seed, observation, info = _reset(env, chunk, episode)
    if hasattr(policy, "reset"):
        policy.reset(seed=seed)
    scenario = env.unwrapped.scenario
    decision = 0.0
    steps = 0
    total = 0.0
    terminated = truncated = False
    while not (terminated or truncated):
        start = time.process_time()
        action = policy.act(observation, info)
        decision += time.process_time() - start
        observation, reward, terminated, truncated, info = env.step(action)
        total += float(reward)
        steps += 1
    count = len(scenario.objects)
    removed = int(info["removed"])
    return {
        "policy": chunk.policy.label,
        "action_mode": chunk.policy.action_mode,
        "scenario": chunk.scenario.label,
        **chunk.scenario.columns(),
        "episode": episode,
        "seed": seed,
        "object_count": count,
        "smallest_gap": float(scenario.smallest_gap),
        "time_limit": float(scenario.time_limit),
        "outcome": "cleared" if terminated else "timeout",
        "removed": removed,
        "removed_fraction": removed / count if count else 1.0,
        "sim_time": float(info["sim_time"]),
        "path_length": float(info["path_length"]),
        "pushes_attempted": _count(info, policy, "pushes_attempted"),
        "pushes_succeeded": _count(info, policy, "pushes_succeeded"),
        "episode_return": total,
        "steps": steps,
        "decision_cpu_time": decision / steps,
        "wall_time": time.perf_counter() - wall,
    }


def run_chunk(chunk: Chunk) -> list[dict[str, Any]]:
    """One row per episode of ``chunk``, in its order.

    One env and one policy serve the whole chunk; ``policy.reset(seed=...)``
    starts each episode, so a policy that reseeds there gives the same
    episode whatever chunk it falls in.
    """
    env = chunk.policy.make_env(chunk.scenario)
    try:
        policy = chunk.policy.make(env)
        return [_episode(env, policy, chunk, episode) for episode in chunk.episodes]
    finally:
        env.close()
