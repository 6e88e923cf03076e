"""Learned policies: `python -m terraclean train`, terraclean.policies.load and the shipped model."""

from __future__ import annotations

import os
import subprocess
import sys
import zipfile
from pathlib import Path

import gymnasium
import numpy as np
import pytest

import terraclean
from terraclean import distributions

pytest.importorskip("sb3_contrib")
torch = pytest.importorskip("torch")

from terraclean import training  # noqa: E402
from terraclean.commands import train  # noqa: E402
from terraclean.policies import learned  # noqa: E402

MACRO = "terraclean/TerritoryCleaningMacro-v0"
MACRO_V1 = "terraclean/TerritoryCleaningMacro-v1"
VELOCITY = "terraclean/TerritoryCleaning-v0"
# Tiny runs: two envs, one rollout of 2 x 16 steps.
TINY = ["--num-envs", "2", "--n-steps", "16", "--timesteps", "32", "--no-progress"]


def _train(tmp_path: Path, name: str, *extra: str) -> Path:
    out = tmp_path / name
    assert train.main([*TINY, "--out", str(out), *extra]) == 0
    assert out.is_file()
    return out


def _weights(path: Path) -> dict:
    return learned.load(path).model.policy.state_dict()


def _same(a: dict, b: dict) -> bool:
    return a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


@pytest.fixture(scope="module")
def macro_models(tmp_path_factory) -> dict[str, Path]:
    directory = tmp_path_factory.mktemp("macro")
    return {
        "a": _train(directory, "a.zip", "--seed", "3"),
        "b": _train(directory, "b.zip", "--seed", "3", "--threads", "1"),
        "other": _train(directory, "other.zip", "--seed", "4"),
        "ppo": _train(directory, "ppo.zip", "--algo", "ppo", "--scenario", "kegelring"),
    }


def test_maskable_ppo_round_trip(macro_models, capsys):
    policy = learned.load(macro_models["a"])
    assert (policy.algo, policy.action_mode, policy.masked) == ("maskable-ppo", "macro", True)
    assert policy.env_kwargs == {"action_mode": "macro", "observation": "vector", "object_slots": 16,
                                 "direction_bins": 8, "control_period": 0.1}
    assert policy.metadata["vec_normalize"] is None
    assert policy.metadata["training"]["distribution"]["kind"] == "gap-mix"
    env = gymnasium.make(MACRO, **policy.env_kwargs, scenario="kegelring")
    with pytest.raises(RuntimeError, match="bind"):
        policy.act(env.reset(seed=0)[0], {})
    policy.bind(env)
    observation, info = env.reset(seed=0)
    for _ in range(5):
        action = policy.act(observation, info)
        assert isinstance(action, np.int64) and env.unwrapped.action_masks()[action]
        observation, _, terminated, truncated, info = env.step(action)
        assert info["macro_failure"] == ""
        if terminated or truncated:
            break
    # No temporary file is left beside the model.
    assert sorted(p.name for p in macro_models["a"].parent.iterdir()) == ["a.zip", "b.zip", "other.zip", "ppo.zip"]


def test_same_seed_same_weights(macro_models):
    a, b, other = (_weights(macro_models[k]) for k in ("a", "b", "other"))
    assert _same(a, b)  # same seed, another thread count
    assert not _same(a, other)


def test_cloning_then_tuning_on_v1_is_repeatable(tmp_path):
    clone = ["--env", "macro-v1", "--distribution", "mixture", "--clone", "ordered", "--clone-episodes", "3",
             "--clone-epochs", "2", "--dagger", "1", "--policy", "relations", "--seed", "5"]
    first = _train(tmp_path, "first.zip", *clone)
    again = _train(tmp_path, "again.zip", *clone, "--threads", "1")
    assert _same(_weights(first), _weights(again))
    policy = learned.load(first)
    assert policy.env_kwargs["macro_actions"] == "extended"
    cloning = policy.metadata["training"]["cloning"]
    assert cloning["teacher"] == "ordered" and cloning["episodes"] == 3 + 1 and cloning["steps"] > 3
    assert len(cloning["dagger"]) == 1 and cloning["dagger"][0]["episodes"] == 1
    assert type(policy.model.policy).__name__ == "MaskableRelationSlotPolicy"
    assert 0.0 <= cloning["agreement"] <= 1.0
    assert policy.metadata["action_space"] == 16 * 6 * 8
    env = gymnasium.make(MACRO_V1, **policy.training_env_kwargs())
    policy.bind(env)
    observation, info = env.reset(seed=2)
    action = policy.act(observation, info)
    assert env.unwrapped.action_masks()[action]
    # The cloned policy alone, without reinforcement learning.
    only = tmp_path / "only.zip"
    assert train.main(["--timesteps", "0", "--no-progress", "--out", str(only), *clone]) == 0
    assert learned.load(only).metadata["training"]["timesteps"] == 0


def test_ppo_on_macro_acts_without_masks(macro_models):
    policy = learned.load(macro_models["ppo"])
    assert (policy.algo, policy.masked) == ("ppo", False)
    env = gymnasium.make(MACRO, **policy.training_env_kwargs())
    observation, info = env.reset(seed=1)
    action = policy.act(observation, info)
    assert env.action_space.contains(action)


def test_ppo_velocity_saves_vec_normalize(tmp_path):
    out = _train(tmp_path, "v.zip", "--env", "velocity", "--scenario", "kegelring")  # --algo ppo by default
    policy = learned.load(out)
    assert (policy.algo, policy.action_mode, policy.metadata["training"]["policy"]) == ("ppo", "velocity", "mlp")
    stats = policy.metadata["vec_normalize"]
    assert len(stats["obs_mean"]) == len(stats["obs_var"]) == 90 and stats["obs_count"] > 1
    env = gymnasium.make(VELOCITY, **policy.env_kwargs, scenario="kegelring")
    made = terraclean.policies.make(f"ppo-velocity:{out}", env)
    observation, info = env.reset(seed=0)
    action = made.act(observation, info)
    assert action.shape == (2,) and action.dtype == np.float32 and np.all(np.abs(action) <= 1)
    assert np.all(np.abs(made.normalize(observation)) <= stats["clip_obs"])
    with pytest.raises(ValueError, match="velocity policy"):
        terraclean.policies.make(f"ppo:{out}", gymnasium.make(MACRO))
    with pytest.raises(ValueError, match="needs a model"):
        terraclean.policies.make("ppo-velocity", env)


def test_shipped_model_takes_only_unmasked_actions():
    path = learned.shipped_model_path()
    assert path.is_file() and path.stat().st_size < 2 * 1024 * 1024
    env = gymnasium.make(MACRO, **learned.load(path).env_kwargs,
                         scenario=distributions.gap_mix_scenarios(3, first_seed=distributions.HELD_OUT_FIRST_SEED))
    policy = terraclean.policies.make("ppo", env)
    assert isinstance(policy, learned.LearnedPolicy) and policy.masked
    for seed in range(3):
        observation, info = env.reset(seed=seed)
        for _ in range(40):
            action = policy.act(observation, info)
            assert env.unwrapped.action_masks()[action]
            observation, _, terminated, truncated, info = env.step(action)
            if terminated or truncated:
                break


def test_the_shipped_model_is_v1s_and_v0s_still_loads_by_path():
    shipped = learned.load(learned.shipped_model_path())
    assert shipped.env_kwargs["macro_actions"] == "extended"
    assert shipped.metadata["training"]["cloning"]["teacher"] == "ordered"
    v0_path = learned.shipped_model_path().parent / "macro_maskable_ppo.zip"
    env = gymnasium.make(MACRO, scenario="kegelring")
    policy = terraclean.policies.make(f"ppo:{v0_path}", env)
    assert policy.env_kwargs.get("macro_actions", "out") == "out"
    observation, info = env.reset(seed=0)
    assert env.unwrapped.action_masks()[policy.act(observation, info)]


def test_load_rejects_other_files(tmp_path):
    plain = tmp_path / "plain.zip"
    with zipfile.ZipFile(plain, "w") as archive:
        archive.writestr("data", "{}")
    with pytest.raises(ValueError, match="terraclean train"):
        learned.load(plain)
    with pytest.raises(FileNotFoundError):
        learned.load(tmp_path / "missing.zip")


@pytest.mark.parametrize(
    ("arguments", "message"),
    [
        (["--out", "m.zip"], "--timesteps"),
        (["--timesteps", "0", "--out", "m.zip"], "must be >= 1"),
        (["--timesteps", "10", "--out", "m.zip", "--algo", "sac"], "invalid choice"),
        (["--timesteps", "10", "--out", "m.zip", "--algo", "maskable-ppo", "--env", "velocity"], "needs --env macro"),
        (["--timesteps", "10", "--out", "m.zip", "--env", "velocity", "--policy", "slots"], "--policy slots"),
        (["--timesteps", "10", "--out", "m.zip", "--net-arch", "64,x"], "layer sizes"),
        (["--timesteps", "10", "--out", "no/such/dir/m.zip"], "does not exist"),
        (["--timesteps", "10", "--out", "m.zip", "--generator", "{"], "JSON object"),
        (["--timesteps", "10", "--out", "m.zip", "--generator", '{"objects": -1}'], "--generator"),
        (["--timesteps", "10", "--out", "m.zip", "--scenario", "no-such-example"], "--scenario"),
        (["--timesteps", "10", "--out", "m.zip", "--scenario", "kegelring", "--generator", "{}"], "not allowed"),
        (["--timesteps", "10", "--out", "m.zip", "--clone", "ordered"], "--clone needs --env macro-v1"),
        (["--timesteps", "10", "--out", "m.zip", "--env", "macro-v1", "--dagger", "1"], "--dagger needs --clone"),
        (["--timesteps", "10", "--out", "m.zip", "--env", "velocity", "--policy", "relations"], "--policy relations"),
        (["--timesteps", "10", "--out", "m.zip", "--env", "macro-v1", "--clone", "naive"], "invalid choice"),
        (["--timesteps", "10", "--out", "m.zip", "--learning-rate", "2"], "--learning-rate must be in (0, 1)"),
    ],
)
def test_bad_arguments(arguments, message, tmp_path, monkeypatch, capsys):
    monkeypatch.chdir(tmp_path)
    assert train.main(arguments) == 2
    assert message in capsys.readouterr().err
    assert list(tmp_path.iterdir()) == []


def test_tensorboard_needs_its_package(tmp_path, capsys):
    import importlib.util

    if importlib.util.find_spec("tensorboard") is not None:
        pytest.skip("tensorboard is installed")
    status = train.main([*TINY, "--out", str(tmp_path / "m.zip"), "--tensorboard", str(tmp_path / "logs")])
    assert status == 2 and "pip install tensorboard" in capsys.readouterr().err
    assert not (tmp_path / "m.zip").exists()


def test_command_line_and_lazy_imports():
    completed = subprocess.run([sys.executable, "-m", "terraclean", "train", "--timesteps", "-3", "--out", "m.zip"],
                               capture_output=True, text=True, timeout=60)
    assert completed.returncode == 2 and "usage: python -m terraclean train" in completed.stderr
    code = "import sys, terraclean; assert 'torch' not in sys.modules and 'stable_baselines3' not in sys.modules"
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)


def test_failed_write_leaves_the_old_file(tmp_path, monkeypatch):
    out = tmp_path / "m.zip"
    out.write_bytes(b"old")

    def fail(source, destination):
        raise OSError("disk full")

    monkeypatch.setattr(os, "replace", fail)
    with pytest.raises(OSError, match="disk full"):
        train.main([*TINY, "--out", str(out), "--scenario", "kegelring"])
    assert out.read_bytes() == b"old"
    assert [p.name for p in tmp_path.iterdir()] == ["m.zip"]


def test_train_from_python_gives_the_commands_model(macro_models, tmp_path):
    out = tmp_path / "library.zip"
    record = training.train(training.TrainConfig(timesteps=32, out=out, seed=3, num_envs=2, n_steps=16, progress=False))
    assert record == learned.read_metadata(out)
    assert _same(_weights(out), _weights(macro_models["a"]))  # the same as `--seed 3` on the command line
    from_command = learned.read_metadata(macro_models["a"])
    for made in (record, from_command):
        del made["training"]["wall_seconds"]
    assert record == from_command


def test_the_commands_defaults_are_the_configs():
    parser = train.build_parser()
    parsed = train._config(parser, parser.parse_args(["--timesteps", "5", "--out", "m.zip"]))
    assert parsed == training.TrainConfig(timesteps=5, out="m.zip").resolved()
    assert (parsed.algo, parsed.policy, parsed.net_arch, parsed.progress) == ("maskable-ppo", "slots", (64, 64), True)
    velocity = training.TrainConfig(timesteps=5, out="m.zip", env="velocity").resolved()
    assert (velocity.algo, velocity.policy) == ("ppo", "mlp")


@pytest.mark.parametrize(
    ("settings", "message"),
    [
        ({"timesteps": -1}, "--timesteps must be a whole number >= 0"),
        ({"timesteps": 0}, "0 only with --clone"),
        ({"num_envs": 0}, "--num-envs must be a whole number >= 1"),
        ({"seed": 2**32}, r"--seed must be in \[0, 2\*\*32\)"),
        ({"env": "wheels"}, "--env must be one of macro, macro-v1, velocity"),
        ({"net_arch": []}, "layer sizes"),
        ({"scenario": "kegelring", "distribution": "mixture"}, "--distribution and --scenario exclude each other"),
        ({"algo": "maskable-ppo", "env": "velocity"}, "needs --env macro"),
        ({"generator": {"seed": 1}}, "--generator"),
    ],
)
def test_train_refuses_a_bad_config_before_writing(settings, message, tmp_path):
    config = training.TrainConfig(**{"timesteps": 10, "out": tmp_path / "m.zip", **settings})
    with pytest.raises(ValueError, match=message):
        training.train(config)
    assert list(tmp_path.iterdir()) == []
