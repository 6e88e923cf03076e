"""terraclean.vector: the native vector env matches single envs bit for bit."""

from __future__ import annotations

import copy
import os
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv
from gymnasium.vector.utils import batch_space

import terraclean
from terraclean.envs import TerritoryCleaningEnv
from terraclean.vector import TerritoryCleaningVectorEnv

ENV_ID = "terraclean/TerritoryCleaning-v0"


def ring(time_limit: float) -> terraclean.Scenario:
    """Kegelring with a short time limit, so that episodes end within the test."""
    data = terraclean.Scenario.load("kegelring").to_dict()
    data["time_limit"] = time_limit
    return terraclean.Scenario.from_dict(data)


# Episodes of 30 or 20 steps; the reset seed picks the scenario, so envs end at different steps.
SHORT_RINGS = [ring(3.0), ring(2.0)]


def sync_reference(num_envs: int, **kwargs) -> SyncVectorEnv:
    """Gymnasium's own vector env over the single env: the reference."""
    return SyncVectorEnv(
        [lambda: gymnasium.make(ENV_ID, **kwargs) for _ in range(num_envs)], autoreset_mode=AutoresetMode.NEXT_STEP
    )


def assert_same_info(ours: dict, reference: dict) -> None:
    assert sorted(ours) == sorted(reference)
    for key, value in reference.items():
        assert ours[key].dtype == value.dtype, key
        assert np.array_equal(ours[key], value), key


def send_and_recv(envs: TerritoryCleaningVectorEnv, actions):
    """One step in two halves, with the caller's array overwritten in between (send copies it)."""
    envs.send(actions)
    assert envs._core.sent
    if isinstance(actions, np.ndarray):
        actions[...] = 0
    return envs.recv()


def run_both(num_envs: int, steps: int, seed: int, num_threads: int = 2, asynchronous: bool = False, **kwargs):
    """Steps our vector env and the reference with the same actions; returns our observations.

    With `asynchronous`, our env steps with send() and recv() instead of step().
    """
    ours = TerritoryCleaningVectorEnv(num_envs, num_threads=num_threads, **kwargs)
    reference = sync_reference(num_envs, **kwargs)
    observation, info = ours.reset(seed=seed)
    expected, expected_info = reference.reset(seed=seed)
    assert np.array_equal(observation, expected)
    assert_same_info(info, expected_info)
    ours.action_space.seed(seed)
    history, autoresets = [observation], 0
    for step in range(steps):
        if kwargs.get("action_mode") == "macro":
            masks = ours.action_masks()
            assert np.array_equal(masks, np.stack([e.unwrapped.action_masks() for e in reference.envs]))
            actions = np.array([np.flatnonzero(m)[step % max(1, m.sum())] if m.any() else 0 for m in masks])
        else:
            actions = ours.action_space.sample()
        pending = ours.autoreset_pending
        expected = reference.step(actions)
        result = send_and_recv(ours, actions.copy()) if asynchronous else ours.step(actions)
        for name, a, b in zip(("observation", "reward", "terminated", "truncated"), result[:4], expected[:4]):
            assert a.dtype == b.dtype, (step, name)
            assert np.array_equal(a, b), (step, name)
        assert_same_info(result[4], expected[4])
        autoresets += int(pending.sum())
        history.append(result[0])
    ours.close()
    reference.close()
    return np.stack(history), autoresets


def test_spaces_are_the_single_envs_batched():
    envs = TerritoryCleaningVectorEnv(3, scenario=SHORT_RINGS, num_threads=2)
    single = TerritoryCleaningEnv(SHORT_RINGS)
    assert envs.single_observation_space == single.observation_space
    assert envs.single_action_space == single.action_space
    assert envs.observation_space == batch_space(single.observation_space, 3)
    assert envs.action_space == batch_space(single.action_space, 3)
    assert envs.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    assert envs.num_envs == 3 and envs.num_threads == 2
    assert envs.observation_names == single.observation_names
    assert TerritoryCleaningVectorEnv(64).num_threads == min(64, os.cpu_count())


def test_observations_lie_in_their_space_and_arrays_are_fresh():
    envs = TerritoryCleaningVectorEnv(4, scenario=SHORT_RINGS)
    observation, info = envs.reset(seed=3)
    assert observation.dtype == np.float32 and envs.observation_space.contains(observation)
    envs.action_space.seed(3)
    previous = observation.copy()
    for _ in range(80):
        observation, reward, terminated, truncated, info = envs.step(envs.action_space.sample())
        assert envs.observation_space.contains(observation)
        assert reward.dtype == np.float64 and reward.shape == (4,)
        assert terminated.dtype == np.bool_ and truncated.dtype == np.bool_
        assert not np.shares_memory(observation, previous)
        previous = observation


def test_results_the_caller_holds_are_never_written_again():
    # The core writes a step into arrays that nobody holds any more: what a
    # caller keeps (whole results, single arrays, views of them) must stay
    # as it was, while the arrays let go are taken again.
    envs = TerritoryCleaningVectorEnv(4, scenario=SHORT_RINGS, num_threads=2)
    envs.reset(seed=5)
    envs.action_space.seed(5)
    kept = []
    for k in range(120):
        if k % 2:
            envs.send(envs.action_space.sample())
            result = envs.recv()
        else:
            result = envs.step(envs.action_space.sample())
        observation, reward, terminated, truncated, info = result
        if k % 7 == 0:
            kept.append((result, copy.deepcopy(result)))
        elif k % 5 == 0:
            kept.append((observation[1:3], observation[1:3].copy()))  # a view outlives its base
        elif k % 3 == 0:
            kept.append((info["sim_time"], info["sim_time"].copy()))
    for held, snapshot in kept:
        if isinstance(held, tuple):
            for now, then in zip(held[:4], snapshot[:4]):
                np.testing.assert_array_equal(now, then)
            assert held[4].keys() == snapshot[4].keys()
            for key in held[4]:
                np.testing.assert_array_equal(held[4][key], snapshot[4][key])
        else:
            np.testing.assert_array_equal(held, snapshot)


def test_matches_gymnasiums_sync_vector_env_across_autoresets():
    history, autoresets = run_both(3, 300, seed=11, scenario=SHORT_RINGS)
    assert autoresets >= 3 * 9  # episodes of 20 or 30 steps


def test_sub_env_i_is_a_single_env_seeded_with_seed_plus_i():
    envs = TerritoryCleaningVectorEnv(3, scenario=SHORT_RINGS, num_threads=2)
    observations, _ = envs.reset(seed=20)
    single = TerritoryCleaningEnv(SHORT_RINGS)
    expected, _ = single.reset(seed=22)
    assert np.array_equal(observations[2], expected)
    actions = np.random.default_rng(0).uniform(-1, 1, size=(70, 3, 2)).astype(np.float32)
    ended = False
    for action in actions:
        observation, reward, terminated, truncated, _ = envs.step(action)
        if ended:  # NEXT_STEP: this step reset the env
            expected, _ = single.reset()
            assert reward[2] == 0.0 and not terminated[2] and not truncated[2]
        else:
            expected, expected_reward, done, cut, _ = single.step(action[2])
            assert reward[2] == expected_reward and terminated[2] == done and truncated[2] == cut
        assert np.array_equal(observation[2], expected)
        ended = bool(terminated[2] or truncated[2])


def test_results_do_not_depend_on_the_thread_count():
    one, _ = run_both(4, 120, seed=5, num_threads=1, scenario=SHORT_RINGS)
    two, _ = run_both(4, 120, seed=5, num_threads=2, scenario=SHORT_RINGS)
    assert np.array_equal(one, two)


def test_send_and_recv_match_step_whatever_the_thread_count():
    one, autoresets = run_both(4, 150, seed=8, num_threads=1, asynchronous=True, scenario=SHORT_RINGS)
    two, _ = run_both(4, 150, seed=8, num_threads=2, asynchronous=True, scenario=SHORT_RINGS)
    stepped, _ = run_both(4, 150, seed=8, num_threads=2, scenario=SHORT_RINGS)
    assert autoresets >= 4 * 4
    assert np.array_equal(one, two) and np.array_equal(one, stepped)


def test_send_and_recv_in_macro_mode_match_gymnasiums_sync_vector_env():
    run_both(2, 6, seed=4, asynchronous=True, scenario=SHORT_RINGS, action_mode="macro")


def test_send_and_recv_refuse_calls_out_of_order():
    envs = TerritoryCleaningVectorEnv(2, scenario=SHORT_RINGS, num_threads=2)
    actions = np.full((2, 2), 0.3, dtype=np.float32)
    with pytest.raises(gymnasium.error.ResetNeeded):
        envs.send(actions)
    envs.reset(seed=1)
    with pytest.raises(gymnasium.error.NoAsyncCallError):
        envs.recv()
    with pytest.raises(ValueError, match="shape"):
        envs.send(np.zeros((3, 2), dtype=np.float32))  # checked before anything starts
    envs.send(actions)
    for call in (lambda: envs.send(actions), lambda: envs.step(actions), lambda: envs.reset(seed=1)):
        with pytest.raises(gymnasium.error.AlreadyPendingCallError, match="recv"):
            call()
    with pytest.raises(RuntimeError, match="recv"):
        envs._core.step(actions, np.zeros(2, dtype=np.uint64))  # the core refuses too
    observations, rewards, terminated, truncated, info = envs.recv()
    assert observations.shape == (2, 90) and info["sim_time"].tolist() == pytest.approx([0.1, 0.1], abs=1e-5)  # six float steps of 1/60 s
    envs.send(actions)
    envs.close()  # finishes the started step before the threads go


def test_next_step_autoreset_returns_the_reset_observation():
    envs = TerritoryCleaningVectorEnv(2, scenario=ring(1.0), num_threads=2)
    envs.reset(seed=0)
    action = np.full((2, 2), 0.5, dtype=np.float32)
    for _ in range(10):
        observation, reward, terminated, truncated, info = envs.step(action)
    assert truncated.all() and not terminated.any() and envs.autoreset_pending.all()
    assert (info["sim_time"] > 0.99).all()
    observation, reward, terminated, truncated, info = envs.step(action)
    assert np.array_equal(reward, [0.0, 0.0]) and not terminated.any() and not truncated.any()
    assert np.array_equal(info["sim_time"], [0.0, 0.0]) and info["_sim_time"].all()
    # The reset observation of each env's second episode.
    for i in range(2):
        single = TerritoryCleaningEnv(ring(1.0))
        single.reset(seed=i)
        assert np.array_equal(observation[i], single.reset()[0])
    assert not envs.autoreset_pending.any()
    _, reward, _, _, info = envs.step(action)
    assert (reward != 0).all() and (info["sim_time"] > 0).all()


def test_seeds_as_a_list_and_reset_masks():
    envs = TerritoryCleaningVectorEnv(3, scenario=SHORT_RINGS)
    reference = sync_reference(3, scenario=SHORT_RINGS)
    observation, _ = envs.reset(seed=[7, None, 9])
    expected, _ = reference.reset(seed=[7, None, 9])
    assert np.array_equal(observation[[0, 2]], expected[[0, 2]])
    observation, _ = envs.reset(seed=[4, 5, 6])
    expected, _ = reference.reset(seed=[4, 5, 6])
    assert np.array_equal(observation, expected)
    actions = np.zeros((3, 2), dtype=np.float32)
    envs.step(actions)
    reference.step(actions)
    mask = np.array([False, True, False])
    observation, info = envs.reset(options={"reset_mask": mask})
    expected, expected_info = reference.reset(options={"reset_mask": mask})
    assert np.array_equal(observation, expected)
    assert_same_info(info, expected_info)
    result, expected = envs.step(actions), reference.step(actions)
    assert np.array_equal(result[0], expected[0]) and np.array_equal(result[1], expected[1])
    with pytest.raises(ValueError, match="list of 3 seeds"):
        envs.reset(seed=[1, 2])
    with pytest.raises(ValueError, match="reset_mask"):
        envs.reset(options={"reset_mask": np.zeros(3, dtype=bool)})
    with pytest.raises(ValueError, match="reset_mask"):
        envs.reset(options={"reset_mask": [True, False, True]})


def test_bad_actions_raise_value_errors_naming_the_expected_form():
    envs = TerritoryCleaningVectorEnv(3, scenario=SHORT_RINGS)
    envs.reset(seed=0)
    with pytest.raises(ValueError, match=r"shape \(3, 2\).*got shape \(3, 3\)"):
        envs.step(np.zeros((3, 3), dtype=np.float32))
    with pytest.raises(ValueError, match=r"shape \(3, 2\).*got shape \(2, 2\)"):
        envs.step(np.zeros((2, 2), dtype=np.float32))
    with pytest.raises(ValueError, match=r"shape \(3, 2\).*got shape \(2,\)"):
        envs.step(np.zeros(2, dtype=np.float32))
    with pytest.raises(ValueError, match="float array.*got dtype int64"):
        envs.step(np.zeros((3, 2), dtype=np.int64))
    with pytest.raises(ValueError, match="finite"):
        envs.step(np.array([[0, 0], [np.nan, 0], [0, 0]], dtype=np.float32))
    with pytest.raises(ValueError, match="action_mode='macro'"):
        envs.action_masks()
    # A failed step changes nothing.
    reference = sync_reference(3, scenario=SHORT_RINGS)
    reference.reset(seed=0)
    actions = np.full((3, 2), 0.3, dtype=np.float32)
    assert np.array_equal(envs.step(actions)[0], reference.step(actions)[0])


def test_bad_arguments_are_named():
    with pytest.raises(ValueError, match="num_envs"):
        TerritoryCleaningVectorEnv(0)
    with pytest.raises(ValueError, match="num_threads"):
        TerritoryCleaningVectorEnv(2, num_threads=0)
    with pytest.raises(ValueError, match="render_mode"):
        TerritoryCleaningVectorEnv(2, render_mode="human")
    with pytest.raises(TypeError):
        TerritoryCleaningVectorEnv(2, no_such_setting=1.0)
    envs = TerritoryCleaningVectorEnv(2)
    with pytest.raises(gymnasium.error.ResetNeeded):
        envs.step(np.zeros((2, 2), dtype=np.float32))
    envs.close()
    with pytest.raises(gymnasium.error.ClosedEnvironmentError):
        envs.reset(seed=0)


def test_generated_episodes_match_too():
    generator = {"objects": 4, "territory": "square:0.8"}
    run_both(2, 60, seed=1, generator=generator, control_period=0.2, object_slots=6)


def test_image_observations_match_the_single_env():
    run_both(2, 40, seed=2, scenario=SHORT_RINGS, observation="image", image_size=(48, 40))
    envs = TerritoryCleaningVectorEnv(2, scenario=SHORT_RINGS, observation="image", image_size=(48, 40))
    observation, _ = envs.reset(seed=0)
    assert observation.shape == (2, 40, 48, 3) and observation.dtype == np.uint8
    assert envs.observation_space.contains(observation)


def test_rgb_array_frames():
    envs = TerritoryCleaningVectorEnv(2, scenario=SHORT_RINGS, render_mode="rgb_array")
    envs.reset(seed=4)
    frames = envs.render()
    single = TerritoryCleaningEnv(SHORT_RINGS, render_mode="rgb_array")
    single.reset(seed=5)
    assert len(frames) == 2 and frames[0].dtype == np.uint8 and frames[0].shape[2] == 3
    assert np.array_equal(frames[1], single.render())


def test_gymnasiums_vector_wrappers_work_on_it():
    envs = gymnasium.wrappers.vector.RecordEpisodeStatistics(TerritoryCleaningVectorEnv(2, scenario=ring(1.0)))
    envs.reset(seed=0)
    for _ in range(10):
        *_, info = envs.step(np.zeros((2, 2), dtype=np.float32))
    assert info["_episode"].all() and np.array_equal(info["episode"]["l"], [10, 10])


# Macro mode.


def test_macro_mode_matches_gymnasiums_sync_vector_env():
    _, autoresets = run_both(3, 12, seed=3, scenario=SHORT_RINGS, action_mode="macro")
    assert autoresets > 0


def test_macro_v1_matches_gymnasiums_sync_vector_env():
    # Relocations and contact pushes too: the paper's closed ring beside the short rings.
    layouts = [*SHORT_RINGS, terraclean.Scenario.load("fig10")]
    _, autoresets = run_both(3, 12, seed=4, scenario=layouts, action_mode="macro", macro_actions="extended")
    assert autoresets > 0
    envs = gymnasium.make_vec("terraclean/TerritoryCleaningMacro-v1", num_envs=2, vectorization_mode="vector_entry_point")
    assert envs.single_action_space == gymnasium.spaces.Discrete(16 * 6 * 8)
    envs.reset(seed=0)
    _, _, _, _, info = envs.step(np.flatnonzero(envs.action_masks()[0])[:1].repeat(2))
    assert info["contact_pushes"].tolist() == [0, 0]
    envs.close()


def test_macro_spaces_masks_and_bad_actions():
    envs = TerritoryCleaningVectorEnv(2, scenario=SHORT_RINGS, action_mode="macro", object_slots=4, direction_bins=6)
    assert envs.single_action_space == gymnasium.spaces.Discrete(24)
    assert envs.action_space == gymnasium.spaces.MultiDiscrete([24, 24])
    envs.reset(seed=0)
    masks = envs.action_masks()
    assert masks.shape == (2, 24) and masks.dtype == np.bool_
    with pytest.raises(ValueError, match=r"integer array of shape \(2,\).*got dtype float"):
        envs.step(np.zeros(2, dtype=np.float64))
    with pytest.raises(ValueError, match=r"\[0, 24\).*got 24"):
        envs.step(np.array([0, 24]))
    with pytest.raises(ValueError, match=r"\[0, 24\).*got -1"):
        envs.step(np.array([-1, 0]))
    with pytest.raises(ValueError, match=r"shape \(2,\).*got shape \(2, 1\)"):
        envs.step(np.zeros((2, 1), dtype=np.int64))
    _, _, _, _, info = envs.step(np.array([0, 23], dtype=np.uint8))
    assert info["macro_failure"].dtype == object and info["_macro_failure"].all()
    assert sorted(envs.step_timing) == ["physics_seconds", "planning_seconds"]
    assert envs.step_timing["physics_seconds"].shape == (2,)


# Stable-Baselines3.


def test_sb3_adapter_matches_dummy_vec_env():
    from stable_baselines3.common.vec_env import DummyVecEnv

    ours = TerritoryCleaningVectorEnv(3, scenario=SHORT_RINGS, num_threads=2).to_sb3()
    reference = DummyVecEnv([lambda: TerritoryCleaningEnv(SHORT_RINGS) for _ in range(3)])
    ours.seed(8)
    reference.seed(8)
    assert np.array_equal(ours.reset(), reference.reset())
    actions = np.random.default_rng(1).uniform(-1, 1, size=(100, 3, 2)).astype(np.float32)
    ended = 0
    for action in actions:
        observation, reward, done, infos = ours.step(action)
        expected, expected_reward, expected_done, expected_infos = reference.step(action)
        assert np.array_equal(observation, expected)
        assert reward.dtype == expected_reward.dtype and np.array_equal(reward, expected_reward)
        assert np.array_equal(done, expected_done)
        for info, expected_info in zip(infos, expected_infos):
            assert sorted(info) == sorted(expected_info)
            assert info["TimeLimit.truncated"] == expected_info["TimeLimit.truncated"]
            assert info["removed"] == expected_info["removed"] and info["sim_time"] == expected_info["sim_time"]
            if "terminal_observation" in expected_info:
                assert np.array_equal(info["terminal_observation"], expected_info["terminal_observation"])
        ended += int(done.sum())
    assert ended >= 9


def test_ppo_trains_on_the_vector_env():
    """A smoke test of the tool chain, not a quality bar."""
    from stable_baselines3 import PPO
    from stable_baselines3.common.vec_env import VecMonitor

    envs = VecMonitor(TerritoryCleaningVectorEnv(4, scenario=SHORT_RINGS, num_threads=2).to_sb3())
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        model = PPO("MlpPolicy", envs, n_steps=128, batch_size=128, n_epochs=2, seed=0, device="cpu", verbose=0)
        model.learn(total_timesteps=2048)
    assert model.num_timesteps >= 2048
    assert len(model.ep_info_buffer) > 0  # episodes ended and were counted
    action, _ = model.predict(envs.reset(), deterministic=True)
    assert action.shape == (4, 2)
    envs.close()
