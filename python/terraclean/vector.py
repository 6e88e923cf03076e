"""A native vectorised TerritoryCleaningEnv: N C++ envs stepped by C++ threads.

>>> import numpy as np
>>> from terraclean.vector import TerritoryCleaningVectorEnv
>>> envs = TerritoryCleaningVectorEnv(4, num_threads=2)
>>> observations, infos = envs.reset(seed=0)
>>> observations.shape
(4, 90)
>>> observations, rewards, terminated, truncated, infos = envs.step(envs.action_space.sample())
>>> sorted(infos)
['_removed', '_sim_time', 'removed', 'sim_time']

Sub-env i behaves exactly as a ``TerritoryCleaningEnv`` made with the same
arguments, reset with seed ``seed + i`` and reset again (with no seed) when
its episode ends: the same observations, rewards and flags, bit for bit, for
any ``num_threads``. Episodes end as in Gymnasium's NEXT_STEP autoreset mode:
the step after a terminated or truncated one resets that env instead of
stepping it, and returns its reset observation with reward 0 and neither
flag set.

Stable-Baselines3 wants its own VecEnv type (which resets in the same step):
``envs.to_sb3()`` gives one that trains on these threads directly.
"""

from __future__ import annotations

import inspect
import os
from typing import Any, Iterable, Sequence, Union

import gymnasium
import numpy as np
from gymnasium.utils import seeding
from gymnasium.vector import AutoresetMode
from gymnasium.vector.utils import batch_space

from terraclean import _core
from terraclean.envs import ScenarioLike, TerritoryCleaningEnv, make_core_env

__all__ = ["TerritoryCleaningVectorEnv"]

# Keyword arguments of TerritoryCleaningEnv that are Python-side choices, not C++ settings.
_PYTHON_ONLY = ("observation", "render_mode")
# The info keys of a reset (and of an autoreset row), as the single env gives them.
_RESET_INFO = ("removed", "sim_time", "path_length")
# Wall-clock times of a macro step: kept out of info (which is the same for the same seeds and actions).
_TIMING = ("planning_seconds", "physics_seconds")
# The info keys' mask names, made once.
_MASK_NAMES = {key: f"_{key}" for key in _RESET_INFO + ("pushes_attempted", "pushes_succeeded", "contact_pushes",
                                                         "macro_failure", "truncation")}
# The largest episode seed + 1, as TerritoryCleaningEnv draws them.
_SEED_BOUND = 2**63 - 1


def _core_arguments(scenario: Any, kwargs: dict[str, Any]) -> tuple[str, dict[str, Any]]:
    """The observation mode and the C++ env's arguments for TerritoryCleaningEnv(scenario, **kwargs).

    The arguments are bound to TerritoryCleaningEnv's own signature, so that
    its defaults apply, and go to envs.make_core_env as that env's do.
    """
    bound = inspect.signature(TerritoryCleaningEnv.__init__).bind(None, scenario, **kwargs)
    bound.apply_defaults()
    arguments = dict(bound.arguments)
    del arguments["self"]
    var_keyword = [p.name for p in inspect.signature(TerritoryCleaningEnv.__init__).parameters.values()
                   if p.kind is inspect.Parameter.VAR_KEYWORD]
    for name in var_keyword:
        arguments.update(arguments.pop(name))
    observation = arguments.get("observation", "vector")
    for name in _PYTHON_ONLY:
        arguments.pop(name, None)
    return observation, arguments


def _make_core(num_envs: int, num_threads: int, arguments: dict[str, Any]) -> _core.VectorEnv:
    """The C++ vector env, built by envs.make_core_env as each single env is."""
    arguments = dict(arguments)
    return make_core_env(
        arguments.pop("scenario"), core=_core.VectorEnv, num_envs=num_envs, num_threads=num_threads, **arguments
    )


class TerritoryCleaningVectorEnv(gymnasium.vector.VectorEnv):
    """``num_envs`` TerritoryCleaningEnvs in one, stepped by C++ threads.

    ## Arguments
    ``TerritoryCleaningVectorEnv(num_envs, scenario=None, *, num_threads=None,
    **kwargs)``: ``scenario`` and ``kwargs`` are TerritoryCleaningEnv's
    (``generator``, ``action_mode``, ``observation``, ``control_period``,
    ``object_slots``, ``direction_bins``, ``image_size``, ``render_mode``,
    reward weights...), and every sub-env is made as that env makes its
    own. ``num_threads`` (default ``min(num_envs, os.cpu_count())``) C++
    threads step the envs with the GIL released; the calling thread is one
    of them, the others spin briefly and then sleep between steps.
    ``render_mode`` is None or ``"rgb_array"`` (``render()`` gives one frame
    per env, as the single env draws it).

    ## Stable-Baselines3
    ``to_sb3()`` wraps this env as an SB3 ``VecEnv`` (same-step autoreset,
    ``terminal_observation`` in the infos), for PPO and MaskablePPO.

    ## Spaces
    ``single_observation_space`` and ``single_action_space`` are those of a
    TerritoryCleaningEnv with the same arguments; ``observation_space`` and
    ``action_space`` batch them: ``Box(-1, 1, (N, 2))`` in velocity mode,
    ``MultiDiscrete([K D] * N)`` in macro mode.

    ## Seeding
    ``reset(seed=s)`` seeds sub-env i with ``s + i`` (or with ``seed[i]`` from
    a list; None keeps its generator), and each sub-env then draws its
    episode seeds from its own generator, as TerritoryCleaningEnv does, for
    its first episode and for every autoreset.

    ## Asynchronous steps
    ``send(actions)`` starts a step and returns at once; ``recv()`` returns
    its result, the same as ``step(actions)``'s. A policy's forward pass for
    the next step can run in between, while the C++ threads step the envs
    (EnvPool's pattern)::

        envs.send(actions)
        ...                                   # the caller's own work
        observations, rewards, terminated, truncated, info = envs.recv()

    ## Autoreset
    NEXT_STEP (``metadata["autoreset_mode"]``). ``reset(options={"reset_mask":
    mask})`` resets only the envs where the bool array ``mask`` is True.

    ## Info
    A dict of arrays with a boolean mask per key, as Gymnasium's vector envs
    give it: ``removed``, ``sim_time`` and ``path_length`` for every env; in
    macro mode also ``macro_failure``, ``pushes_attempted`` and
    ``pushes_succeeded`` for the envs that stepped (not those that were reset).
    After each macro step, ``step_timing`` holds the wall-clock
    ``planning_seconds`` and ``physics_seconds`` of every env (0 where it
    was reset), kept out of ``info`` as the single env keeps them.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10, "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(
        self,
        num_envs: int,
        scenario: Union[ScenarioLike, Iterable[ScenarioLike], None] = None,
        *,
        num_threads: int | None = None,
        **kwargs: Any,
    ):
        render_mode = kwargs.get("render_mode")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        if not isinstance(num_envs, (int, np.integer)) or isinstance(num_envs, bool) or num_envs < 1:
            raise ValueError(f"num_envs must be an integer >= 1, got {num_envs!r}")
        if num_threads is None:
            num_threads = min(int(num_envs), os.cpu_count() or 1)
        if not isinstance(num_threads, (int, np.integer)) or isinstance(num_threads, bool) or num_threads < 1:
            raise ValueError(f"num_threads must be an integer >= 1, got {num_threads!r}")
        if scenario is not None and not isinstance(scenario, (str, os.PathLike, _core.Scenario)):
            scenario = list(scenario)  # read an iterable once, for the template and the core alike
        # A single env with the same arguments checks them and gives the spaces.
        template = TerritoryCleaningEnv(scenario, **kwargs)
        self._observation, arguments = _core_arguments(scenario, kwargs)
        self._core = _make_core(int(num_envs), int(num_threads), arguments)

        self.num_envs = int(num_envs)
        self.num_threads = int(self._core.num_threads)
        self.action_mode: str = template.action_mode
        self.observation_names: list[str] = template.observation_names
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": template.metadata["render_fps"]}
        self.single_observation_space = template.observation_space
        self.single_action_space = template.action_space
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        template.close()

        self._macro = self.action_mode == "macro"
        self._generators: list[np.random.Generator | None] = [None] * self.num_envs
        self._autoreset_seeds = np.zeros(self.num_envs, dtype=np.uint64)
        self._autoreset_envs: list[int] = []  # the envs that the next step resets
        # Every env's mask, shared by the info keys of every step that reset
        # no env: read-only, so that no caller can change another's.
        self._everyone = np.ones(self.num_envs, dtype=np.bool_)
        self._everyone.flags.writeable = False
        self._observations: np.ndarray | None = None
        self._sent: list[int] | None = None  # between send() and recv(): the envs that step resets
        self.step_timing: dict[str, np.ndarray] = {}

    # -- Gymnasium's VectorEnv API ------------------------------------------------

    def reset(
        self,
        *,
        seed: int | Sequence[int | None] | None = None,
        options: dict[str, Any] | None = None,
    ) -> tuple[np.ndarray, dict[str, Any]]:
        core = self._live_core()
        self._check_not_sent("reset")
        if seed is None:
            seeds: list[int | None] = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)) and not isinstance(seed, bool):
            super().reset(seed=int(seed))
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"seed must be an int, None or a list of {self.num_envs} seeds, got {len(seeds)}")
        mask = None
        if options is not None and "reset_mask" in options:
            mask = options["reset_mask"]
            if not isinstance(mask, np.ndarray) or mask.dtype != np.bool_ or mask.shape != (self.num_envs,):
                raise ValueError(f"options['reset_mask'] must be a bool array of shape ({self.num_envs},), got {mask!r}")
            if not mask.any():
                raise ValueError("options['reset_mask'] must be True for at least one env")
            if self._observations is None and not mask.all():
                raise ValueError("the first reset must reset every env: reset_mask must be all True")
        episode_seeds = np.zeros(self.num_envs, dtype=np.uint64)
        for i in range(self.num_envs) if mask is None else np.flatnonzero(mask):
            if seeds[i] is not None or self._generators[i] is None:
                self._generators[i], _ = seeding.np_random(seeds[i])
            episode_seeds[i] = self._generators[i].integers(0, _SEED_BOUND)
        observations, info = core.reset(episode_seeds, mask, observation=self._observation)
        self._autoreset_envs = core.autoreset_envs
        if mask is None:
            self._observations = observations
            return observations, self._vector_info(info, self._everyone, self._everyone)
        merged = self._observations.copy()
        merged[mask] = observations[mask]
        self._observations = merged
        return merged.copy(), self._vector_info(info, mask, mask)

    def step(self, actions) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        core = self._live_core()
        resetting = self._prepare_step("step")
        if self._macro:
            result = core.step_macro(actions, self._autoreset_seeds, self._observation)
        else:
            result = core.step(actions, self._autoreset_seeds, self._observation)
        return self._collect(result, resetting)

    def send(self, actions) -> None:
        """Starts ``step(actions)`` in the C++ threads and returns at once.

        EnvPool's asynchronous pair: the caller is free while the envs step
        (for the policy's next forward pass, or its learning), and ``recv()``
        returns what ``step(actions)`` would have, bit for bit. The actions
        are checked and copied here, so the caller may reuse its array.
        Between ``send`` and ``recv`` no other call is allowed (Gymnasium's
        ``AlreadyPendingCallError``). With ``num_threads=1`` the envs step
        in ``recv()``.
        """
        core = self._live_core()
        resetting = self._prepare_step("send")
        core.send(actions, self._autoreset_seeds, self._observation)
        self._sent = resetting

    def recv(self) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, dict[str, Any]]:
        """The result of the step ``send()`` started, as ``step()`` returns it.

        The calling thread steps the envs that no worker has started yet,
        then waits for the others (with the GIL released).
        """
        core = self._live_core()
        if self._sent is None:
            raise gymnasium.error.NoAsyncCallError("recv() needs a step started by send()", "send")
        resetting, self._sent = self._sent, None
        return self._collect(core.recv(), resetting)

    def _prepare_step(self, caller: str) -> list[int]:
        """Checks that a step may start now and draws the autoreset seeds; returns the envs it resets."""
        self._check_not_sent(caller)
        if self._observations is None:
            raise gymnasium.error.ResetNeeded(f"call reset() before {caller}()")
        resetting = self._autoreset_envs
        for i in resetting:
            self._autoreset_seeds[i] = self._generators[i].integers(0, _SEED_BOUND)
        return resetting

    def _check_not_sent(self, caller: str) -> None:
        if self._sent is not None:
            raise gymnasium.error.AlreadyPendingCallError(
                f"{caller}() while a step started by send() runs: call recv() first", "send"
            )

    def _collect(self, result: tuple, resetting: list[int]):
        """Gymnasium's step tuple from the core's, for a step that reset the envs `resetting`."""
        observations, rewards, terminated, truncated, info = result
        if self._macro:
            self.step_timing = {key: info.pop(key) for key in _TIMING}
        if resetting:
            stepped = np.ones(self.num_envs, dtype=np.bool_)
            stepped[resetting] = False
            info = self._vector_info(info, self._everyone, stepped)
        else:  # the common case, made fast: every env has every key
            everyone = self._everyone
            for key in tuple(info):
                info[_MASK_NAMES.get(key) or f"_{key}"] = everyone
        self._autoreset_envs = self._core.autoreset_envs
        self._observations = observations
        return observations, rewards, terminated, truncated, info

    def render(self) -> tuple[np.ndarray, ...] | None:
        if self.render_mode is None:
            gymnasium.logger.warn("render() needs a render_mode: make the env with render_mode='rgb_array'")
            return None
        core = self._live_core()
        self._check_not_sent("render")
        return tuple(core.env(i).render(480) for i in range(self.num_envs))

    def close_extras(self, **kwargs: Any) -> None:
        self._core = None  # joins the C++ threads

    # -- terraclean's additions ---------------------------------------------------

    def action_masks(self) -> np.ndarray:
        """Macro mode: bool (num_envs, K D), True where the action pushes (for MaskablePPO)."""
        if not self._macro:
            raise ValueError("action_masks() needs action_mode='macro'")
        self._check_not_sent("action_masks")
        return self._live_core().action_masks()

    @property
    def autoreset_pending(self) -> np.ndarray:
        """One bool per env: True where the next step resets it instead of stepping."""
        pending = np.zeros(self.num_envs, dtype=np.bool_)
        pending[self._autoreset_envs] = True
        return pending

    def to_sb3(self):
        """This env as a Stable-Baselines3 VecEnv (needs stable-baselines3)."""
        return _sb3_vec_env_class()(self)

    def _live_core(self) -> _core.VectorEnv:
        if self._core is None:
            raise gymnasium.error.ClosedEnvironmentError("the vector env is closed")
        return self._core

    def _vector_info(self, info: dict[str, np.ndarray], reset_rows: np.ndarray, step_rows: np.ndarray) -> dict:
        """Gymnasium's vector info: each key with its `_key` mask.

        The reset keys are there for `reset_rows` (the envs that stepped or
        were reset), the other keys for `step_rows` (the envs that stepped);
        a key is zero (None for strings) where its mask is False, and absent
        when no env has it, as gymnasium.vector.VectorEnv._add_info gives it.
        """
        vector_info: dict[str, Any] = {}
        for key, values in info.items():
            mask = (reset_rows if key in _RESET_INFO else step_rows).copy()
            if not mask.any():
                continue
            if not mask.all():
                values = values.copy()
                values[~mask] = None if values.dtype == object else 0
            vector_info[key] = values
            vector_info[f"_{key}"] = mask
        return vector_info


_SB3_CLASS = None


def _sb3_vec_env_class():
    """SB3VecEnv, defined on first use so that stable-baselines3 stays optional."""
    global _SB3_CLASS
    if _SB3_CLASS is not None:
        return _SB3_CLASS
    from stable_baselines3.common.vec_env.base_vec_env import VecEnv

    class SB3VecEnv(VecEnv):
        """A TerritoryCleaningVectorEnv as a Stable-Baselines3 VecEnv.

        SB3 resets an env in the step that ends its episode: the step returns
        the new episode's first observation, with the last one in
        ``infos[i]["terminal_observation"]`` and ``infos[i]["TimeLimit.truncated"]``
        set for a time-limit end. On top of the NEXT_STEP vector env this is a
        reset of just the envs that ended (``reset_mask``), drawing their
        episode seeds from their generators as an autoreset would. Rewards are
        float32, as SB3's DummyVecEnv gives them. ``env_method("action_masks")``
        serves sb3-contrib's MaskablePPO in macro mode.
        """

        def __init__(self, vector_env: TerritoryCleaningVectorEnv):
            self.vector_env = vector_env
            super().__init__(vector_env.num_envs, vector_env.single_observation_space, vector_env.single_action_space)
            self.metadata = {**self.metadata, "autoreset_mode": AutoresetMode.SAME_STEP}
            self._actions = None

        def reset(self):
            seeds = None if all(s is None for s in self._seeds) else list(self._seeds)
            observations, info = self.vector_env.reset(seed=seeds)
            self.reset_infos = self._per_env(info, range(self.num_envs))
            self._reset_seeds()
            self._reset_options()
            return observations

        def step_async(self, actions: np.ndarray) -> None:
            self._actions = actions

        def step_wait(self):
            observations, rewards, terminated, truncated, info = self.vector_env.step(self._actions)
            dones = terminated | truncated
            infos = self._per_env(info, range(self.num_envs))
            for i in range(self.num_envs):
                infos[i]["TimeLimit.truncated"] = bool(truncated[i] and not terminated[i])
            if dones.any():
                ended = np.flatnonzero(dones)
                for i in ended:
                    infos[i]["terminal_observation"] = observations[i].copy()
                observations, reset_info = self.vector_env.reset(options={"reset_mask": dones.copy()})
                for i, reset_info_i in zip(ended, self._per_env(reset_info, ended)):
                    self.reset_infos[i] = reset_info_i
            return observations, rewards.astype(np.float32), dones, infos

        def close(self) -> None:
            self.vector_env.close()

        def get_images(self) -> Sequence[np.ndarray | None]:
            if self.render_mode != "rgb_array":
                return [None] * self.num_envs
            return list(self.vector_env.render())

        def get_attr(self, attr_name: str, indices=None) -> list[Any]:
            value = getattr(self.vector_env, attr_name)
            return [value for _ in self._get_indices(indices)]

        def set_attr(self, attr_name: str, value: Any, indices=None) -> None:
            setattr(self.vector_env, attr_name, value)

        def env_method(self, method_name: str, *method_args, indices=None, **method_kwargs) -> list[Any]:
            if method_name == "action_masks":
                masks = self.vector_env.action_masks()
                return [masks[i] for i in self._get_indices(indices)]
            raise AttributeError(
                f"SB3VecEnv has no per-env method {method_name!r}: its envs live in C++ (only action_masks is served)"
            )

        def env_is_wrapped(self, wrapper_class, indices=None) -> list[bool]:
            return [False for _ in self._get_indices(indices)]

        @staticmethod
        def _per_env(info: dict[str, Any], indices: Iterable[int]) -> list[dict[str, Any]]:
            """Gymnasium's vector info as one dict per env (the entries its masks select)."""
            keys = [k for k in info if not k.startswith("_")]
            rows = []
            for i in indices:
                rows.append({k: info[k][i].item() if hasattr(info[k][i], "item") else info[k][i]
                             for k in keys if info[f"_{k}"][i]})
            return rows

    _SB3_CLASS = SB3VecEnv
    return SB3VecEnv
