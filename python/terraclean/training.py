"""Training a policy with Stable-Baselines3 and saving it: ``train(TrainConfig(...))``,
the library behind ``python -m terraclean train``.

    python -m terraclean train --algo maskable-ppo --env macro --timesteps 450000 --out model.zip

or from Python, with the same options as a ``TrainConfig``:

    from terraclean.training import TrainConfig, train
    record = train(TrainConfig(timesteps=450000, out="model.zip"))

``--algo maskable-ppo`` (sb3-contrib's MaskablePPO, macro env only: it takes
``action_masks()``) or ``ppo`` (SB3's PPO, either env). The envs are
terraclean's native vector env (``TerritoryCleaningVectorEnv.to_sb3()``),
stepped by ``--threads`` C++ threads. The episodes come from ``--scenario``
(an example name or a path), ``--generator`` (a JSON dict of
``terraclean.generate``'s arguments) or, by default, the ``gap-mix``
distribution (``terraclean.distributions``): 3 to 8 objects on the 0.5 m circle,
their smallest gap from 0.25 to 2 times 2 R_MR. On the macro env the
network is by default the slot network (``terraclean.policies.learned``),
else SB3's MlpPolicy. See docs/learning.md.

PPO on the velocity env normalises observations and rewards (VecNormalize)
and saves the statistics with the model; MaskablePPO on the macro env does
not, because its observation is already scaled to about [-1, 1] by the env
and its rewards are a few units per episode. Without VecNormalize the saved
policy also acts on the env's own observations, with nothing to keep in step.

The output is the algorithm's own .zip (``model.save``) with a
``terraclean.json`` entry added: the algorithm, the env settings, the
training distribution and settings, and the VecNormalize statistics where
used (``terraclean.policies.model_file``); ``terraclean.policies.load``
reads it back. The file is written whole or not at all, so an interrupted
run never leaves a half-written model. The same arguments (and seed) give the
same weights, bit for bit: one torch thread, deterministic algorithms, and
the env's own seeding.
"""

from __future__ import annotations

import dataclasses
import importlib.util
import json
import os
import sys
import time
from pathlib import Path
from typing import Any, Sequence

from terraclean.distributions import DEFAULT_DISTRIBUTION, MIXTURE_DISTRIBUTION, distribution_kwargs
from terraclean.policies import model_file

__all__ = ["TrainConfig", "train"]

ALGOS = ("maskable-ppo", "ppo")
ENVS = ("macro", "macro-v1", "velocity")
DISTRIBUTIONS = ("gap-mix", "mixture")
POLICIES = ("slots", "relations", "mlp")
TEACHERS = ("ordered", "extended")

# Hyperparameters (SB3's PPO defaults but for these; the rollout is n_steps per env).
HYPERPARAMETERS = {
    "maskable-ppo": {"learning_rate": 3e-4, "n_steps": 256, "batch_size": 256, "n_epochs": 10,
                     "gamma": 0.99, "gae_lambda": 0.95, "ent_coef": 0.01, "clip_range": 0.2},
    "ppo": {"learning_rate": 3e-4, "n_steps": 256, "batch_size": 256, "n_epochs": 10,
            "gamma": 0.99, "gae_lambda": 0.95, "ent_coef": 0.0, "clip_range": 0.2},
}
# After --clone: the reinforcement learning tunes the teacher's choices instead of learning anew.
CLONED_HYPERPARAMETERS = {"learning_rate": 1e-4, "ent_coef": 0.0, "clip_range": 0.1}
# The teacher's episodes use reset seeds from here (plus --seed), apart from the training envs' own.
CLONE_SEED_OFFSET = 10_000_000


@dataclasses.dataclass(frozen=True)
class TrainConfig:
    """What ``train`` trains and where it saves it: the options of ``python -m terraclean train``,
    by the same names (``--num-envs`` is ``num_envs``), with the same defaults.

    Attributes:
        timesteps: env steps of reinforcement learning, rounded up to whole
            rollouts (``n_steps * num_envs``); 0 only with ``clone``: the
            cloned policy as it is.
        out: the model file to write (.zip); its directory must exist.
        algo: ``"maskable-ppo"`` (sb3-contrib's MaskablePPO, macro envs only)
            or ``"ppo"``; None: MaskablePPO on the macro envs, PPO on the
            velocity env.
        env: ``"macro"`` (TerritoryCleaningMacro-v0), ``"macro-v1"``
            (TerritoryCleaningMacro-v1: group, relocation and contact pushes
            too) or ``"velocity"``.
        seed: random seed in [0, 2**32): the same configuration and seed give
            the same weights, bit for bit.
        num_envs: parallel envs.
        threads: C++ threads stepping the envs; None: min(num_envs, CPUs). No
            effect on the result.
        n_steps: rollout length per env [env steps]; None: 256.
        policy: the network: ``"slots"`` (one MLP shared by the object slots),
            ``"relations"`` (the same with each slot's neighbours; both macro
            envs only) or ``"mlp"`` (SB3's MlpPolicy); None: slots on the
            macro envs, mlp on the velocity env.
        net_arch: hidden layer sizes [units]: of the per-slot embedding
            (slots, relations) or of the policy and value MLPs (mlp).
        tensorboard: a directory for TensorBoard logs (needs the tensorboard
            package), or None for none.
        progress: show a progress bar on stderr (the command's
            ``--no-progress`` sets it False).
        clone: first clone this scripted policy's actions (``"ordered"`` or
            ``"extended"``, behaviour cloning), then run the reinforcement
            learning from there (macro-v1 with maskable-ppo only); None: no
            cloning.
        clone_episodes: the teacher's episodes to clone.
        clone_epochs: passes over the demonstrations.
        dagger: DAgger rounds after cloning: the policy drives
            ``clone_episodes // 2`` episodes, the teacher labels them, the
            policy is cloned again on every row.
        learning_rate: the reinforcement learning's learning rate, in (0, 1);
            None: 3e-4, or 1e-4 after cloning.
        distribution: the training layouts: ``"gap-mix"`` or ``"mixture"``
            (``terraclean.distributions``); None with no ``scenario`` or
            ``generator``: gap-mix.
        scenario: train on one scenario: a built-in example name or a
            scenario file.
        generator: train on generated episodes: ``terraclean.generate``'s
            keyword arguments (without ``seed``: each episode's reset seed
            picks the scenario).

    At most one of ``distribution``, ``scenario`` and ``generator`` is given.
    """

    timesteps: int
    out: str | os.PathLike
    algo: str | None = None
    env: str = "macro"
    seed: int = 0
    num_envs: int = 8
    threads: int | None = None
    n_steps: int | None = None
    policy: str | None = None
    net_arch: Sequence[int] = (64, 64)
    tensorboard: str | os.PathLike | None = None
    progress: bool = True
    clone: str | None = None
    clone_episodes: int = 3000
    clone_epochs: int = 20
    dagger: int = 0
    learning_rate: float | None = None
    distribution: str | None = None
    scenario: str | os.PathLike | None = None
    generator: dict[str, Any] | None = None

    def resolved(self) -> "TrainConfig":
        """This configuration, checked, with the defaults that depend on the env filled in
        (``algo``, ``policy``). Raises ValueError for settings that cannot be trained and
        ImportError for a missing package; the messages name the command's options.
        Imports nothing heavy."""
        _check_values(self)
        macro = self.env != "velocity"
        config = dataclasses.replace(
            self,
            algo=self.algo or ("maskable-ppo" if macro else "ppo"),
            policy=self.policy or ("slots" if macro else "mlp"),
            net_arch=tuple(self.net_arch),
            scenario=None if self.scenario is None else os.fspath(self.scenario),
        )
        _check_combination(config)
        return config


def _check_values(config: TrainConfig) -> None:
    """Each setting on its own: what the command's argument types check."""
    for option, value, choices in (("--algo", config.algo, ALGOS), ("--env", config.env, ENVS),
                                   ("--policy", config.policy, POLICIES), ("--clone", config.clone, TEACHERS),
                                   ("--distribution", config.distribution, DISTRIBUTIONS)):
        if value is not None and value not in choices:
            raise ValueError(f"{option} must be one of {', '.join(choices)}, got {value!r}")
    for option, value, least, optional in (
            ("--timesteps", config.timesteps, 0, False), ("--seed", config.seed, 0, False),
            ("--num-envs", config.num_envs, 1, False), ("--threads", config.threads, 1, True),
            ("--n-steps", config.n_steps, 1, True), ("--clone-episodes", config.clone_episodes, 1, False),
            ("--clone-epochs", config.clone_epochs, 1, False), ("--dagger", config.dagger, 0, False)):
        if value is None and optional:
            continue
        if not isinstance(value, int) or isinstance(value, bool) or value < least:
            raise ValueError(f"{option} must be a whole number >= {least}, got {value!r}")
    if config.seed >= 2**32:
        raise ValueError(f"--seed must be in [0, 2**32), got {config.seed}")
    if not config.net_arch or any(not isinstance(size, int) or size < 1 for size in config.net_arch):
        raise ValueError(f"--net-arch: layer sizes must be >= 1, got {list(config.net_arch)!r}")
    given = [option for option, value in (("--distribution", config.distribution), ("--scenario", config.scenario),
                                          ("--generator", config.generator)) if value is not None]
    if len(given) > 1:
        raise ValueError(f"{' and '.join(given)} exclude each other: give one source of episodes")
    if config.generator is not None and not isinstance(config.generator, dict):
        raise ValueError(f"--generator must be a dict of terraclean.generate's arguments, got {config.generator!r}")


def _check_combination(config: TrainConfig) -> None:
    """What the settings allow together, and the packages they need; algo and policy resolved."""
    macro = config.env != "velocity"
    if config.algo == "maskable-ppo" and not macro:
        raise ValueError("--algo maskable-ppo needs --env macro or macro-v1 (action masks exist for macro actions only)")
    if config.policy in ("slots", "relations") and not macro:
        raise ValueError(f"--policy {config.policy} needs --env macro or macro-v1 (it gives each object slot its logits)")
    if config.dagger and config.clone is None:
        raise ValueError("--dagger needs --clone (it is a round of cloning)")
    if config.clone is not None and (config.env != "macro-v1" or config.algo != "maskable-ppo"):
        raise ValueError("--clone needs --env macro-v1 and --algo maskable-ppo (the teachers' actions are v1's)")
    if config.timesteps == 0 and config.clone is None:
        raise ValueError("--timesteps must be >= 1 (0 only with --clone: the cloned policy as it is)")
    if config.learning_rate is not None and not (0.0 < config.learning_rate < 1.0):
        raise ValueError(f"--learning-rate must be in (0, 1), got {config.learning_rate}")
    out = Path(config.out)
    if out.is_dir():
        raise ValueError(f"--out {os.fspath(config.out)!r} is a directory; give a file name such as model.zip")
    if not out.resolve().parent.is_dir():
        raise ValueError(f"--out {os.fspath(config.out)!r}: the directory {str(out.parent)!r} does not exist")
    if config.scenario is not None:
        import terraclean

        try:
            terraclean.Scenario.load(config.scenario)
        except Exception as error:  # noqa: BLE001  (any load error is the user's argument)
            raise ValueError(f"--scenario {config.scenario!r}: {error}") from None
    if config.generator is not None:
        import terraclean

        try:
            terraclean.generate(seed=0, **config.generator)
        except (TypeError, ValueError) as error:
            raise ValueError(f"--generator: {error}") from None
    if config.tensorboard is not None and importlib.util.find_spec("tensorboard") is None:
        raise ImportError("--tensorboard needs the tensorboard package: pip install tensorboard")
    needed = ("torch", "stable_baselines3") + (("sb3_contrib",) if config.algo == "maskable-ppo" else ())
    missing = [name for name in needed if importlib.util.find_spec(name) is None]
    if missing:
        raise ImportError(f"training needs {', '.join(missing)}: pip install torch stable-baselines3 sb3-contrib")


# -- training -------------------------------------------------------------------


def _distribution(config: TrainConfig) -> dict[str, Any]:
    if config.scenario is not None:
        return {"kind": "scenario", "scenario": config.scenario}
    if config.generator is not None:
        return {"kind": "generator", "generator": config.generator}
    if config.distribution == "mixture":
        return json.loads(json.dumps(MIXTURE_DISTRIBUTION))
    return dict(DEFAULT_DISTRIBUTION)


def _env_kwargs(env: str) -> dict[str, Any]:
    """The env settings a model depends on, spelled out (TerritoryCleaningEnv's defaults), so that
    ``gymnasium.make(id, **env_kwargs)`` makes the matching env even if the defaults change."""
    import inspect

    from terraclean.envs import TerritoryCleaningEnv

    parameters = inspect.signature(TerritoryCleaningEnv.__init__).parameters
    kwargs: dict[str, Any] = {"action_mode": "velocity" if env == "velocity" else "macro", "observation": "vector"}
    for name in ("object_slots", "direction_bins", "control_period"):
        kwargs[name] = parameters[name].default
    if env == "macro-v1":
        kwargs["macro_actions"] = "extended"
    return kwargs


def _progress_callback(total: int):
    """A tqdm progress bar as an SB3 callback (SB3's own needs rich as well as tqdm)."""
    from stable_baselines3.common.callbacks import BaseCallback

    try:
        from tqdm import tqdm
    except ImportError:
        tqdm = None

    class Progress(BaseCallback):
        """A bar to ``total`` steps (PPO rounds up to whole rollouts; the bar stops at ``total``)."""

        def _on_training_start(self) -> None:
            self.last = 0.0
            self.bar = None
            if tqdm is not None:
                self.bar = tqdm(total=total, unit="step", unit_scale=True, file=sys.stderr, dynamic_ncols=True,
                                mininterval=1.0)

        def _on_step(self) -> bool:
            if self.bar is not None:
                self.bar.update(min(self.training_env.num_envs, max(0, total - self.bar.n)))
            elif time.perf_counter() - self.last > 10:  # no tqdm: a line every 10 s
                self.last = time.perf_counter()
                print(f"{self.num_timesteps}/{total} steps", file=sys.stderr, flush=True)
            return True

        def _on_training_end(self) -> None:
            if self.bar is not None:
                self.bar.close()

    return Progress()


def _vec_normalize_record(vec_normalize) -> dict[str, Any]:
    return {
        "obs_mean": vec_normalize.obs_rms.mean.tolist(),
        "obs_var": vec_normalize.obs_rms.var.tolist(),
        "obs_count": float(vec_normalize.obs_rms.count),
        "ret_var": float(vec_normalize.ret_rms.var),
        "ret_count": float(vec_normalize.ret_rms.count),
        "clip_obs": float(vec_normalize.clip_obs),
        "clip_reward": float(vec_normalize.clip_reward),
        "epsilon": float(vec_normalize.epsilon),
        "gamma": float(vec_normalize.gamma),
        "norm_obs": bool(vec_normalize.norm_obs),
        "norm_reward": bool(vec_normalize.norm_reward),
    }


def train(config: TrainConfig) -> dict[str, Any]:
    """Trains as ``config`` says and writes the model to ``config.out``; returns its terraclean.json record.

    Raises what ``TrainConfig.resolved`` raises before anything heavy is imported. The file is
    written whole or not at all: on any error, or KeyboardInterrupt, it is as it was."""
    config = config.resolved()
    import torch
    from stable_baselines3 import PPO
    from stable_baselines3.common.utils import set_random_seed
    from stable_baselines3.common.vec_env import VecNormalize

    import terraclean
    from terraclean.vector import TerritoryCleaningVectorEnv

    distribution = _distribution(config)
    env_kwargs = _env_kwargs(config.env)
    hyperparameters = dict(HYPERPARAMETERS[config.algo])
    if config.n_steps is not None:
        hyperparameters["n_steps"] = config.n_steps
    if config.clone is not None:
        # Tune the cloned policy rather than relearn it: smaller steps, no entropy bonus.
        hyperparameters.update(CLONED_HYPERPARAMETERS)
    if config.learning_rate is not None:
        hyperparameters["learning_rate"] = config.learning_rate
    rollout = hyperparameters["n_steps"] * config.num_envs
    if rollout % hyperparameters["batch_size"] != 0:
        hyperparameters["batch_size"] = rollout if rollout < hyperparameters["batch_size"] else \
            max(d for d in range(1, hyperparameters["batch_size"] + 1) if rollout % d == 0)
    threads = config.threads or min(config.num_envs, os.cpu_count() or 1)

    # Reproducibility: one torch thread and deterministic kernels; restored afterwards.
    torch_threads = torch.get_num_threads()
    deterministic = torch.are_deterministic_algorithms_enabled()
    torch.set_num_threads(1)
    torch.use_deterministic_algorithms(True)
    began = time.perf_counter()
    venv = None
    try:
        set_random_seed(config.seed)
        episodes = distribution_kwargs(distribution)
        vector_env = TerritoryCleaningVectorEnv(config.num_envs, num_threads=threads, **episodes, **env_kwargs)
        venv = vector_env.to_sb3()
        vec_normalize = None
        if config.algo == "ppo" and config.env == "velocity":
            venv = vec_normalize = VecNormalize(venv, norm_obs=True, norm_reward=True, gamma=hyperparameters["gamma"])
        if config.algo == "maskable-ppo":
            from sb3_contrib import MaskablePPO as Algorithm
        else:
            Algorithm = PPO
        if config.policy in ("slots", "relations"):
            from terraclean.policies import learned

            masked = config.algo == "maskable-ppo"
            if config.policy == "slots":
                network = learned.MaskableSlotPolicy if masked else learned.SlotPolicy
            else:
                network = learned.MaskableRelationSlotPolicy if masked else learned.RelationSlotPolicy
        else:
            network = "MlpPolicy"
        model = Algorithm(
            network, venv, seed=config.seed, device="cpu", verbose=0,
            tensorboard_log=config.tensorboard,
            policy_kwargs={"net_arch": list(config.net_arch)},
            **hyperparameters,
        )
        cloned = None
        if config.clone is not None:
            from terraclean import cloning

            data = cloning.demonstrations(
                config.clone, config.clone_episodes, env_kwargs={**episodes, **env_kwargs},
                seed=CLONE_SEED_OFFSET + config.seed, gamma=hyperparameters["gamma"], progress=config.progress)
            losses = cloning.clone(model.policy, data, epochs=config.clone_epochs, seed=config.seed,
                                   progress=config.progress)
            teacher_cleared = data.cleared
            rounds = []
            for round_ in range(1, config.dagger + 1):
                driven = cloning.demonstrations(
                    config.clone, max(1, config.clone_episodes // 2), env_kwargs={**episodes, **env_kwargs},
                    seed=CLONE_SEED_OFFSET + config.seed + round_ * config.clone_episodes,
                    gamma=hyperparameters["gamma"], progress=config.progress,
                    driver=cloning.student(model.policy))
                data = data + driven
                losses = cloning.clone(model.policy, data, epochs=config.clone_epochs, seed=config.seed + round_,
                                       progress=config.progress)
                rounds.append({"episodes": driven.episodes, "student_cleared": driven.cleared,
                               "agreement": round(float(losses["agreement"]), 6)})
            cloned = {"teacher": config.clone, "episodes": data.episodes, "teacher_cleared": teacher_cleared,
                      "steps": len(data), "epochs": config.clone_epochs, "dagger": rounds,
                      **{key: round(float(value), 6) for key, value in losses.items()}}
        if config.timesteps > 0:
            callbacks = [] if not config.progress else [_progress_callback(config.timesteps)]
            model.learn(total_timesteps=config.timesteps, callback=callbacks,
                        tb_log_name=f"{config.algo}-{config.env}", progress_bar=False)
        wall_seconds = time.perf_counter() - began
        record = {
            "format": model_file.METADATA_FORMAT,
            "version": model_file.METADATA_VERSION,
            "algo": config.algo,
            "action_mode": env_kwargs["action_mode"],
            "env_kwargs": env_kwargs,
            "observation_shape": list(vector_env.single_observation_space.shape),
            "action_space": (int(vector_env.single_action_space.n) if config.env != "velocity"
                             else list(vector_env.single_action_space.shape)),
            "vec_normalize": _vec_normalize_record(vec_normalize) if vec_normalize is not None else None,
            "training": {
                "distribution": distribution,
                "timesteps": int(config.timesteps),
                "timesteps_done": int(model.num_timesteps),
                "seed": int(config.seed),
                "num_envs": int(config.num_envs),
                "policy": config.policy,
                "net_arch": list(config.net_arch),
                "hyperparameters": hyperparameters,
                "cloning": cloned,
                "wall_seconds": round(wall_seconds, 1),
                "terraclean_version": terraclean.__version__,
            },
        }
        model_file.save(model, record, config.out)
        return record
    finally:
        if venv is not None:
            venv.close()
        torch.set_num_threads(torch_threads)
        torch.use_deterministic_algorithms(deterministic)
