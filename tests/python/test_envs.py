"""terraclean/TerritoryCleaning-v0, TerritoryCleaningMacro-v0 and -v1: the Gymnasium envs."""

from __future__ import annotations

import subprocess
import sys
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import terraclean  # noqa: F401  (registers the envs)
from terraclean import _core

ENV_ID = "terraclean/TerritoryCleaning-v0"
MACRO_ID = "terraclean/TerritoryCleaningMacro-v0"
MACRO_V1_ID = "terraclean/TerritoryCleaningMacro-v1"
BOTH = pytest.mark.parametrize("env_id", [ENV_ID, MACRO_ID])
EVERY = pytest.mark.parametrize("env_id", [ENV_ID, MACRO_ID, MACRO_V1_ID])
NO_JITTER = {"start_heading_jitter": 0.0, "start_position_jitter": 0.0}


@EVERY
@pytest.mark.parametrize("observation", ["vector", "image"])
def test_passes_gymnasiums_env_checker(env_id, observation):
    env = gymnasium.make(env_id, observation=observation, render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=False)


def test_observations_lie_in_their_space():
    env = gymnasium.make(ENV_ID)
    observation, info = env.reset(seed=1)
    assert observation.dtype == np.float32 and env.observation_space.contains(observation)
    assert info == {"removed": 0, "sim_time": 0.0, "path_length": 0.0}
    for _ in range(50):
        observation, reward, terminated, truncated, info = env.step(env.action_space.sample())
        assert env.observation_space.contains(observation)
        assert isinstance(reward, float)
    assert len(env.unwrapped.observation_names) == env.observation_space.shape[0]


def rollout(seed: int, steps: int) -> np.ndarray:
    env = gymnasium.make(ENV_ID)
    env.reset(seed=seed)
    actions = np.random.default_rng(seed).uniform(-1, 1, size=(steps, 2)).astype(np.float32)
    observations = []
    for action in actions:
        observation, _, terminated, truncated, _ = env.step(action)
        observations.append(observation)
        if terminated or truncated:
            env.reset(seed=seed)
    return np.stack(observations)


def test_same_seed_same_observations_over_1000_steps():
    first = rollout(4, 1000)
    assert np.array_equal(first, rollout(4, 1000))
    assert not np.array_equal(first, rollout(5, 1000))


def test_same_observations_in_a_fresh_process():
    code = (
        "import numpy as np, sys; sys.path.insert(0, {path!r}); import test_envs; "
        "sys.stdout.buffer.write(test_envs.rollout(4, 1000).tobytes())"
    ).format(path=str(__import__("pathlib").Path(__file__).parent))
    other = subprocess.run([sys.executable, "-c", code], capture_output=True, check=True).stdout
    assert other == rollout(4, 1000).tobytes()


def test_bad_actions_are_named():
    env = gymnasium.make(ENV_ID)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(2,\)"):
        env.step(np.zeros(3))
    with pytest.raises(ValueError, match="finite"):
        env.step(np.array([np.nan, 0.0]))


def test_driving_into_a_can_is_rewarded():
    scenario = terraclean.Scenario.from_dict({
        "format": "terraclean-scenario", "version": 1,
        "territory": {"circle": {"center": [0, 0], "radius": 0.5}},
        "robot": {"pose": [0.1, 0.0, 0.0], "maneuver_radius": _core.DEFAULT_MANEUVER_RADIUS},
        "objects": [{"id": "can", "position": [0.32, 0.0], "radius": 0.035}],
    })
    env = gymnasium.make(ENV_ID, scenario=scenario, **NO_JITTER)
    env.reset(seed=0)
    total, terminated = 0.0, False
    for _ in range(100):
        _, reward, terminated, _, info = env.step(np.array([0.6, 0.6], dtype=np.float32))
        total += reward
        if terminated:
            break
    assert terminated and info["removed"] == 1
    assert total > 10


def test_rgb_frames():
    env = gymnasium.make(ENV_ID, render_mode="rgb_array")
    env.reset(seed=0)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert terraclean._core.encode_png(frame)[:4] == b"\x89PNG"


@EVERY
@pytest.mark.parametrize("observation", ["vector", "image"])
def test_passes_stable_baselines3s_env_checker(env_id, observation):
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    env = gymnasium.make(env_id, observation=observation)  # v0's "out of date" notice is not the checker's
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sb3_check_env(env.unwrapped, warn=True)


def test_ppo_trains_end_to_end():
    """A smoke test of the tool chain, not a quality bar."""
    from stable_baselines3 import PPO

    env = gymnasium.make(ENV_ID)
    model = PPO("MlpPolicy", env, n_steps=512, batch_size=128, n_epochs=2, seed=0, device="cpu", verbose=0)
    model.learn(total_timesteps=2048)
    action, _ = model.predict(env.reset(seed=0)[0], deterministic=True)
    assert env.action_space.contains(action)


# Macro mode ------------------------------------------------------------------


def macro_rollout(seed: int, steps: int) -> np.ndarray:
    """Observations of random masked macro actions, episodes restarted."""
    env = gymnasium.make(MACRO_ID)
    env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    observations = []
    for _ in range(steps):
        mask = env.unwrapped.action_masks()
        observation, _, terminated, truncated, _ = env.step(rng.choice(np.flatnonzero(mask)))
        observations.append(observation)
        if terminated or truncated:
            env.reset()
    return np.stack(observations)


def test_macro_same_seed_same_observations():
    first = macro_rollout(2, 60)
    assert np.array_equal(first, macro_rollout(2, 60))
    assert not np.array_equal(first, macro_rollout(3, 60))


def test_macro_action_space_is_slots_times_bins():
    env = gymnasium.make(MACRO_ID, object_slots=10, direction_bins=6)
    assert env.action_space == gymnasium.spaces.Discrete(60)
    env.reset(seed=0)
    mask = env.unwrapped.action_masks()
    assert mask.dtype == np.bool_ and mask.shape == (60,)
    assert mask[:8 * 6].any() and not mask[8 * 6:].any()  # Kegelring has 8 cans


def test_macro_v1_has_every_kind_of_push_and_v0_keeps_its_space():
    v1 = gymnasium.make(MACRO_V1_ID)
    assert v1.action_space == gymnasium.spaces.Discrete(16 * 6 * 8)  # out, 4 relocation distances, contact
    assert v1.unwrapped._core.macro_actions == "extended" and v1.unwrapped._core.contact_pushes == 12
    v1.reset(seed=0)
    mask = v1.unwrapped.action_masks().reshape(16, 6, 8)
    assert mask[:8, 0].any(axis=1).all(), "every Kegelring can has an out push"
    assert not mask[:8, 1:].any(), "no relocation or contact push where out pushes exist"
    assert not mask[8:].any()
    _, _, _, _, info = v1.step(int(np.flatnonzero(mask.reshape(-1))[0]))
    assert info["macro_failure"] == "" and info["removed"] == 1 and info["contact_pushes"] == 0
    _, _, _, _, info = v1.step((1 * 6 + 5) * 8)  # a contact push of slot 1 while out pushes exist
    assert info["macro_failure"] == "push_exists"
    v0 = gymnasium.make(MACRO_ID)
    assert v0.action_space == gymnasium.spaces.Discrete(16 * 8)
    assert v0.unwrapped._core.macro_actions == "out"


def test_macro_v1_opens_the_papers_closed_ring():
    # Example 2: v0 has nothing to push; v1's extended actions clear it.
    v0 = gymnasium.make(MACRO_ID, scenario="fig10")
    v0.reset(seed=0)
    assert v0.step(0)[4]["truncation"] == "nothing_pushable"
    env = gymnasium.make(MACRO_V1_ID, scenario="fig10")
    env.reset(seed=0)
    for _ in range(60):
        action = env.unwrapped._core.policy_action("extended")
        assert action is not None and env.unwrapped.action_masks()[action]
        _, _, terminated, truncated, info = env.step(action)
        assert info["macro_failure"] == ""
        if terminated or truncated:
            break
    assert terminated and info["removed"] == len(env.unwrapped.scenario.objects)


def test_macro_v1_same_seed_same_observations():
    def rollout(seed):
        env = gymnasium.make(MACRO_V1_ID, scenario="fig9")
        observation, _ = env.reset(seed=seed)
        observations = [observation]
        for _ in range(30):
            action = env.unwrapped._core.policy_action("extended")
            if action is None:
                break
            observation, _, terminated, truncated, _ = env.step(action)
            observations.append(observation)
            if terminated or truncated:
                break
        return np.stack(observations)

    first = rollout(4)
    assert np.array_equal(first, rollout(4))
    assert not np.array_equal(first, rollout(5))


def test_macro_v1_settings_are_checked():
    with pytest.raises(ValueError, match="macro_actions must be 'out'.*got 'relocate'"):
        gymnasium.make(MACRO_ID, macro_actions="relocate")
    env = gymnasium.make(MACRO_V1_ID, contact_pushes=0)
    assert env.unwrapped._core.contact_pushes == 0
    with pytest.raises(ValueError, match="naive has no planner"):
        env.unwrapped._core.policy_action("naive")
    with pytest.raises(ValueError, match="policy"):
        env.unwrapped._core.policy_action("fastest")


def test_macro_info_names_why_a_macro_failed():
    env = gymnasium.make(MACRO_ID)
    env.reset(seed=0)
    mask = env.unwrapped.action_masks()
    _, reward, _, _, info = env.step(15 * 8)  # an empty slot
    assert info["macro_failure"] == "object_absent" and reward < 0
    assert info["sim_time"] == pytest.approx(0.1, abs=1e-5)
    blocked = int(np.flatnonzero(~mask[: 8 * 8])[0])
    _, _, _, _, info = env.step(blocked)
    assert info["macro_failure"] in ("no_clear_corridor", "start_outside", "start_blocked", "no_path")
    before = info["sim_time"]
    _, reward, _, _, info = env.step(int(np.flatnonzero(mask)[0]))
    assert info["macro_failure"] == "" and info["removed"] == 1
    # +1 for the can out, less 0.1 per simulated second the push took.
    assert reward == pytest.approx(1.0 - 0.1 * (info["sim_time"] - before), abs=1e-9)
    timing = env.unwrapped.step_timing
    assert timing["planning_seconds"] > 0 and timing["physics_seconds"] > 0


@pytest.mark.parametrize(
    "action, message",
    [(128, r"\[0, 128\)"), (-1, r"\[0, 128\)"), (1.5, "integer"), (np.zeros(2, dtype=np.int64), "integer"), ("3", "integer")],
)
def test_bad_macro_actions_are_named(action, message):
    env = gymnasium.make(MACRO_ID)
    env.reset(seed=0)
    with pytest.raises(ValueError, match=message):
        env.step(action)


def test_macro_accepts_numpy_integers():
    with_numpy, with_int = gymnasium.make(MACRO_ID), gymnasium.make(MACRO_ID)
    with_numpy.reset(seed=0)
    with_int.reset(seed=0)
    for action in (np.int64(0), np.int32(1), np.array(2)):
        observation, *outcome, info = with_numpy.step(action)
        expected_observation, *expected_outcome, expected_info = with_int.step(int(action))
        np.testing.assert_array_equal(observation, expected_observation)  # the same macro action as the int
        assert outcome == expected_outcome and info == expected_info


# Episodes --------------------------------------------------------------------


def test_episodes_from_the_generator_follow_the_seed():
    env = gymnasium.make(ENV_ID, generator={"objects": 5, "min_gap": 0.1})
    env.reset(seed=1)
    first = env.unwrapped.scenario.to_json()
    assert len(env.unwrapped.scenario.objects) == 5
    env.reset(seed=2)
    assert env.unwrapped.scenario.to_json() != first
    env.reset(seed=1)
    assert env.unwrapped.scenario.to_json() == first


def test_episodes_from_a_list_of_files(tmp_path):
    paths = []
    for seed in range(3):
        path = tmp_path / f"s{seed}.json"
        terraclean.generate(seed=seed, objects=seed + 2).save(path)
        paths.append(path)
    env = gymnasium.make(ENV_ID, scenario=paths)
    counts = set()
    for seed in range(20):
        env.reset(seed=seed)
        counts.add(len(env.unwrapped.scenario.objects))
    assert counts == {2, 3, 4}


def test_bad_settings_are_named():
    with pytest.raises(ValueError, match="action_mode"):
        gymnasium.make(ENV_ID, action_mode="teleport")
    with pytest.raises(ValueError, match="observation"):
        gymnasium.make(ENV_ID, observation="lidar")
    with pytest.raises(ValueError, match="direction_bins"):
        gymnasium.make(MACRO_ID, direction_bins=0)
    with pytest.raises(ValueError, match="image_width"):
        gymnasium.make(ENV_ID, observation="image", image_size=(8, 96))
    with pytest.raises(TypeError, match="gravity"):
        gymnasium.make(ENV_ID, gravity=9.81)
    with pytest.raises(TypeError, match="objects_count"):
        gymnasium.make(ENV_ID, generator={"objects_count": 3})
    with pytest.raises(ValueError, match="either scenario or generator"):
        gymnasium.make(ENV_ID, scenario="kegelring", generator={"objects": 3})


def test_image_observations_are_rgb_renderings():
    env = gymnasium.make(ENV_ID, observation="image", image_size=(128, 96))
    observation, _ = env.reset(seed=0)
    assert observation.shape == (96, 128, 3) and observation.dtype == np.uint8
    assert env.observation_space.contains(observation)
    moved, *_ = env.step(np.array([1.0, 1.0], dtype=np.float32))
    assert not np.array_equal(observation, moved)
    # Cans are drawn orange-red: more red than blue, in RGB order.
    red, blue = observation[..., 0].astype(int), observation[..., 2].astype(int)
    assert ((red - blue) > 80).sum() > 20


# The primitive policy ----------------------------------------------------------


def test_primitive_policy_clears_kegelring_in_macro_mode_for_every_seed():
    from terraclean.policies import PrimitivePolicy

    env = gymnasium.make(MACRO_ID)
    policy = PrimitivePolicy(env)
    for seed in range(20):
        observation, info = env.reset(seed=seed)
        policy.reset(seed)
        terminated = truncated = False
        while not (terminated or truncated):
            observation, _, terminated, truncated, info = env.step(policy.act(observation, info))
        assert terminated, f"seed {seed}: {info}"


def test_primitive_policy_clears_kegelring_in_velocity_mode():
    from terraclean.policies import PrimitivePolicy

    env = gymnasium.make(ENV_ID)
    policy = PrimitivePolicy(env)
    cleared = 0
    for seed in range(20):
        observation, info = env.reset(seed=seed)
        terminated = truncated = False
        while not (terminated or truncated):
            action = policy.act(observation, info)
            assert env.action_space.contains(action)
            observation, _, terminated, truncated, info = env.step(action)
        cleared += terminated
    assert cleared >= 19


def test_heuristic_demo_prints_and_returns_the_total_reward(capsys):
    from terraclean.policies import demo_heuristic

    total = demo_heuristic(seed=0)
    assert total > 10
    assert "cleared" in capsys.readouterr().out


def test_maskable_ppo_trains_on_the_macro_env():
    """A smoke test of the tool chain, not a quality bar."""
    from sb3_contrib import MaskablePPO

    env = gymnasium.make(MACRO_ID)
    model = MaskablePPO("MlpPolicy", env, n_steps=64, batch_size=32, n_epochs=2, seed=0, device="cpu", verbose=0)
    model.learn(total_timesteps=256)
    observation, _ = env.reset(seed=0)
    action, _ = model.predict(observation, action_masks=env.unwrapped.action_masks(), deterministic=True)
    assert env.unwrapped.action_masks()[action]
