"""The paper's model as a policy: its variants, NaiveNearest, and the registry."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import terraclean
from terraclean import policies

MACRO_ID = "terraclean/TerritoryCleaningMacro-v0"
VELOCITY_ID = "terraclean/TerritoryCleaning-v0"


def run(env, policy, seed):
    observation, info = env.reset(seed=seed)
    policy.reset(seed)
    actions = []
    while True:
        action = policy.act(observation, info)
        actions.append(action)
        observation, _, terminated, truncated, info = env.step(action)
        if terminated or truncated:
            return terminated, info, actions


@pytest.mark.parametrize("name", ["primitive", "cost", "primitive-velocity", "naive"])
def test_clears_kegelring(name):
    mode = policies.spec(name).action_mode
    env = gymnasium.make(MACRO_ID if mode == "macro" else VELOCITY_ID)
    policy = policies.make(name, env)
    for seed in range(3):
        terminated, info, _ = run(env, policy, seed)
        assert terminated, f"{name} seed {seed}: {info}"


def test_algorithm_2_alone_pushes_along_t_min_only():
    env = gymnasium.make(MACRO_ID)
    policy = policies.make("minimal", env)
    bins = env.unwrapped._core.direction_bins
    for seed in range(3):
        _, info, actions = run(env, policy, seed)
        assert info["removed"] >= 6
        assert all(int(a) % bins == 0 for a in actions)  # T_min, or waiting on T_min when it fails


def test_velocity_policies_count_their_pushes():
    env = gymnasium.make(VELOCITY_ID)
    for policy in (policies.PrimitivePolicy(env), policies.NaiveNearest(env)):
        assert policy.pushes_attempted is None  # before the first act()
        terminated, info, _ = run(env, policy, 0)
        assert terminated and info["removed"] == 8
        assert policy.pushes_attempted >= policy.pushes_succeeded > 0
        if isinstance(policy, policies.NaiveNearest):
            # Its blind pushes also knock other cans out on the way.
            assert policy.pushes_succeeded <= 8
        else:
            # One push per can; the env ends the episode as the last can
            # leaves, before the executive has seen that push end.
            assert policy.pushes_succeeded in (7, 8)


def test_naive_nearest_ignores_the_conditions():
    # Fig. 10's closed ring: the model finds no start place it can reach and
    # stands still; the naive baseline drives at the cans regardless.
    env = gymnasium.make(VELOCITY_ID, scenario="fig10")
    terminated, info, actions = run(env, policies.NaiveNearest(env), 0)
    assert np.abs(np.array(actions)).sum() > 10
    assert info["path_length"] > 0.1


def test_registry_checks_names_and_modes():
    env = gymnasium.make(VELOCITY_ID)
    with pytest.raises(ValueError, match="needs a macro env"):
        policies.make("primitive", env)
    with pytest.raises(ValueError, match="unknown policy 'teleport'"):
        policies.make("teleport", env)
    with pytest.raises(ValueError, match="velocity"):
        policies.NaiveNearest(gymnasium.make(MACRO_ID))
    with pytest.raises(ValueError, match="order"):
        policies.PrimitivePolicy(env, order="random")
    assert {"primitive", "primitive-velocity", "minimal", "cost", "naive"} <= set(policies.names())


def test_primitive_policy_needs_a_terraclean_env():
    with pytest.raises(TypeError, match="TerritoryCleaningEnv"):
        policies.PrimitivePolicy(gymnasium.make("CartPole-v1"))


def test_the_package_exports_policies():
    assert terraclean.policies.PrimitivePolicy is policies.primitive.PrimitivePolicy


def test_the_extended_policy_drives_the_velocity_env():
    env = gymnasium.make("terraclean/TerritoryCleaning-v0", scenario="fig10")
    policy = terraclean.policies.make("extended", env)
    assert isinstance(policy, terraclean.policies.ExtendedPolicy) and policy.action_mode == "velocity"
    observation, info = env.reset(seed=0)
    for _ in range(3000):
        observation, reward, terminated, truncated, info = env.step(policy.act(observation, info))
        if terminated or truncated:
            break
    assert terminated, info
    # In macro mode it needs v1, whose actions hold its relocations and contact pushes.
    macro = gymnasium.make("terraclean/TerritoryCleaningMacro-v0")
    with pytest.raises(ValueError, match="needs terraclean/TerritoryCleaningMacro-v1"):
        terraclean.policies.ExtendedPolicy(macro)


@pytest.mark.parametrize("name", ["extended-macro", "ordered-macro"])
def test_the_extended_and_ordered_macro_policies_clear_the_papers_failure_cases(name):
    for scenario in ("fig9", "fig10"):
        env = gymnasium.make("terraclean/TerritoryCleaningMacro-v1", scenario=scenario)
        policy = terraclean.policies.make(name, env)
        observation, info = env.reset(seed=1)
        for _ in range(100):
            observation, _, terminated, truncated, info = env.step(policy.act(observation, info))
            assert info["macro_failure"] in ("", "objects_moved", "push_failed", "approach_timeout"), info
            if terminated or truncated:
                break
        assert terminated, (scenario, info)


def test_the_macro_model_clears_what_the_executive_clears_on_50_layouts():
    planning_reasons = {"object_absent", "no_clear_corridor", "start_outside", "start_blocked", "no_path"}
    rng = np.random.default_rng(0)
    for seed in range(50):
        scenario = terraclean.generate(seed=seed, objects=6 + seed % 4, territory="circle:0.5", robot_gap=0.02)
        run = terraclean.simulate(scenario, seed=seed)
        env = gymnasium.make(
            "terraclean/TerritoryCleaningMacro-v0", scenario=scenario, start_heading_jitter=0.0,
            start_position_jitter=0.0,
        )
        policy = policies.PrimitivePolicy(env)
        observation, info = env.reset(seed=seed)
        terminated = truncated = False
        while not (terminated or truncated):
            observation, reward, terminated, truncated, info = env.step(policy.act(observation, info))
            assert info["macro_failure"] not in planning_reasons, (seed, info)
        assert terminated == (run.outcome == "cleared"), (seed, run.outcome, info)
        if truncated:
            assert info["truncation"] == "nothing_pushable" and info["sim_time"] < scenario.time_limit
        # Any masked-in action pushes: a few random ones from the start.
        observation, info = env.reset(seed=seed)
        for _ in range(3):
            action = rng.choice(np.flatnonzero(env.unwrapped.action_masks()))
            observation, reward, terminated, truncated, info = env.step(action)
            assert info["macro_failure"] not in planning_reasons, (seed, action, info)
            if terminated or truncated:
                break
