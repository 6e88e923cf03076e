"""terraclean/TerritoryCleaning-v0: the velocity-mode Gymnasium env."""

from __future__ import annotations

import subprocess
import sys
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import terraclean  # noqa: F401  (registers the envs)

ENV_ID = "terraclean/TerritoryCleaning-v0"


def test_passes_gymnasiums_env_checker():
    env = gymnasium.make(ENV_ID, render_mode="rgb_array")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        check_env(env.unwrapped, skip_render_check=False)


def test_observations_lie_in_their_space():
    env = gymnasium.make(ENV_ID)
    observation, info = env.reset(seed=1)
    assert observation.dtype == np.float32 and env.observation_space.contains(observation)
    assert info == {"removed": 0, "sim_time": 0.0}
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
        "robot": {"pose": [0.1, 0.0, 0.0], "maneuver_radius": 0.11},
        "objects": [{"id": "can", "position": [0.32, 0.0], "radius": 0.035}],
    })
    env = gymnasium.make(ENV_ID, scenario=scenario)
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


def test_passes_stable_baselines3s_env_checker():
    from stable_baselines3.common.env_checker import check_env as sb3_check_env

    with warnings.catch_warnings():
        warnings.simplefilter("error")
        sb3_check_env(gymnasium.make(ENV_ID).unwrapped, warn=True)


def test_ppo_trains_end_to_end():
    """A smoke test of the tool chain, not a quality bar."""
    from stable_baselines3 import PPO

    env = gymnasium.make(ENV_ID)
    model = PPO("MlpPolicy", env, n_steps=512, batch_size=128, n_epochs=2, seed=0, device="cpu", verbose=0)
    model.learn(total_timesteps=2048)
    action, _ = model.predict(env.reset(seed=0)[0], deterministic=True)
    assert env.action_space.contains(action)
