"""The scripted baselines of terraclean.policies.scripted: RandomMacro, Sweep, Star."""

from __future__ import annotations

import doctest

import gymnasium
import numpy as np
import pytest

import terraclean  # noqa: F401  (registers the envs)
from terraclean import policies
from terraclean.policies import RandomMacro, Star, Sweep, scripted

ENV_ID = "terraclean/TerritoryCleaning-v0"
MACRO_ID = "terraclean/TerritoryCleaningMacro-v0"
SEEDS = range(5)
POLICIES = {"random": (RandomMacro, MACRO_ID), "sweep": (Sweep, ENV_ID), "star": (Star, ENV_ID)}
BY_NAME = pytest.mark.parametrize("name", sorted(POLICIES))


def episode(name: str, seed: int, *, max_steps: int | None = None, scenario="kegelring", **env_kwargs):
    """One episode: (actions, observations, masks or None, terminated, last info)."""
    env_id = POLICIES[name][1]
    env = gymnasium.make(env_id, scenario=scenario, **env_kwargs)
    policy = policies.make(name, env)
    observation, info = env.reset(seed=seed)
    policy.reset(seed=seed)
    actions, observations, masks = [], [observation], []
    terminated = truncated = False
    while not (terminated or truncated) and (max_steps is None or len(actions) < max_steps):
        if name == "random":
            masks.append(env.unwrapped.action_masks().copy())
        action = policy.act(observation, info)
        actions.append(action)
        observation, _, terminated, truncated, info = env.step(action)
        observations.append(observation)
    return actions, np.stack(observations), masks, terminated, info


@BY_NAME
def test_make_by_name_gives_the_class(name):
    cls, env_id = POLICIES[name]
    policy = policies.make(name, gymnasium.make(env_id))
    assert isinstance(policy, cls)
    assert policy.action_mode == policies.spec(name).action_mode
    assert name in policies.names()


@BY_NAME
def test_a_mode_mismatch_raises(name):
    cls, env_id = POLICIES[name]
    other = MACRO_ID if env_id == ENV_ID else ENV_ID
    env = gymnasium.make(other)
    with pytest.raises(ValueError, match="env"):
        policies.make(name, env)
    with pytest.raises(ValueError, match="env"):
        cls(env)


@pytest.mark.parametrize("cls", [Sweep, Star])
def test_velocity_scripts_need_the_vector_observation(cls):
    with pytest.raises(ValueError, match="vector"):
        cls(gymnasium.make(ENV_ID, observation="image", image_size=(16, 16)))


@BY_NAME
def test_actions_lie_in_the_action_space(name):
    env = gymnasium.make(POLICIES[name][1])
    actions, *_ = episode(name, 3, max_steps=400)
    assert actions
    for action in actions:
        assert env.action_space.contains(action), action


@BY_NAME
def test_the_same_seed_gives_the_same_episode_bit_for_bit(name):
    first_actions, first_observations, *_ = episode(name, 7)
    second_actions, second_observations, *_ = episode(name, 7)
    assert np.array_equal(np.asarray(first_actions), np.asarray(second_actions))
    assert first_observations.tobytes() == second_observations.tobytes()


@pytest.mark.parametrize("name", ["sweep", "star"])
def test_velocity_scripts_remove_cans_from_kegelring(name):
    # Measured: all 8 cans out on each of 20 seeds (sweep about 39 s, star 54 s of 120 s).
    removed = []
    for seed in SEEDS:
        _, _, _, terminated, info = episode(name, seed)
        removed.append(info["removed"])
        assert info["sim_time"] <= 120.0 + 1e-6
    assert min(removed) >= 5, removed
    assert sum(removed) >= 35, removed


@pytest.mark.parametrize("name", ["sweep", "star"])
def test_velocity_scripts_remove_objects_from_a_square(name):
    # A polygon territory: the scripts only know its bounding box. Measured: all 8 out on 5 of 5 seeds.
    removed = [
        episode(name, seed, scenario=None, generator={"objects": 8, "territory": "square:1.0"})[4]["removed"]
        for seed in range(3)
    ]
    assert sum(removed) >= 12, removed


def test_random_macro_takes_only_unmasked_actions_and_clears_kegelring():
    for seed in SEEDS:
        actions, _, masks, terminated, info = episode("random", seed)
        assert all(mask[int(action)] for action, mask in zip(actions, masks))
        assert terminated and info["removed"] == 8, (seed, info)


def test_random_macro_reset_seeds_and_reset_none_keeps_the_stream():
    env = gymnasium.make(MACRO_ID)
    env.reset(seed=0)
    policy = RandomMacro(env)
    policy.reset(seed=5)
    first = [policy.act(None, {}) for _ in range(20)]
    policy.reset(seed=5)
    assert [policy.act(None, {}) for _ in range(20)] == first
    policy.reset(seed=5)
    policy.act(None, {})
    policy.reset(None)  # keeps the stream: the next draw is the second one, not the first again
    assert [policy.act(None, {}) for _ in range(19)] == first[1:]
    policy.reset(seed=6)
    assert [policy.act(None, {}) for _ in range(20)] != first


@pytest.mark.parametrize("cls", [Sweep, Star])
def test_velocity_scripts_start_afresh_each_episode(cls):
    env = gymnasium.make(ENV_ID)
    policy = cls(env)
    runs = []
    for _ in range(2):
        observation, info = env.reset(seed=2)
        policy.reset(seed=2)
        actions = []
        for _ in range(100):
            actions.append(policy.act(observation, info))
            observation, *_ , info = env.step(actions[-1])
        runs.append(np.asarray(actions))
    assert np.array_equal(runs[0], runs[1])


def test_module_docstring_example_runs():
    assert doctest.testmod(scripted, raise_on_error=True).attempted > 0
