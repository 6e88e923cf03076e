"""Gymnasium environments over terraclean's C++ core."""

from __future__ import annotations

import os
from typing import Any, Iterable, Union

import gymnasium
import numpy as np
from gymnasium import spaces

from terraclean import _core

ScenarioLike = Union[str, "os.PathLike[str]", _core.Scenario]

__all__ = ["TerritoryCleaningEnv"]


def _scenarios(scenario: Union[ScenarioLike, Iterable[ScenarioLike]]) -> list:
    if isinstance(scenario, (str, os.PathLike, _core.Scenario)):
        scenario = [scenario]
    loaded = [s if isinstance(s, _core.Scenario) else _core.Scenario.load(s) for s in scenario]
    if not loaded:
        raise ValueError("scenario must name at least one scenario (a path, an example name or a Scenario)")
    return loaded


def make_core_env(
    scenario: Union[ScenarioLike, Iterable[ScenarioLike], None],
    *,
    generator: dict[str, Any] | None,
    image_size: tuple[int, int],
    core: Any = None,
    **settings: Any,
):
    """The C++ env for TerritoryCleaningEnv's arguments: ``core`` (default
    ``_core.Env``; terraclean.vector passes ``_core.VectorEnv`` and its own
    settings) built from the scenarios or generator and the settings."""
    if generator is not None and scenario is not None:
        raise ValueError("give either scenario or generator, not both")
    if generator is not None and not isinstance(generator, dict):
        raise TypeError(f"generator must be a dict of terraclean.generate's arguments, got {generator!r}")
    scenarios = [] if generator is not None else _scenarios("kegelring" if scenario is None else scenario)
    try:
        width, height = (int(v) for v in image_size)
    except (TypeError, ValueError):
        raise ValueError(f"image_size must be (width, height) in pixels, got {image_size!r}") from None
    return (core or _core.Env)(scenarios, generator, image_width=width, image_height=height, **settings)


def observation_space(core: _core.Env, observation: str) -> spaces.Box:
    """The observation space, from the layout and image size C++ reports."""
    if observation == "image":
        return spaces.Box(low=0, high=255, shape=tuple(core.image_shape), dtype=np.uint8)
    return spaces.Box(low=core.observation_low, high=core.observation_high, dtype=np.float32)


def action_space(core: _core.Env) -> spaces.Space:
    """Box(2) wheel speeds in velocity mode, Discrete(K * D) in macro mode."""
    if core.action_mode == "macro":
        return spaces.Discrete(core.action_count)
    return spaces.Box(low=-1.0, high=1.0, shape=(2,), dtype=np.float32)


def _has_display() -> bool:
    """True where a window can open: a desktop session, macOS or Windows."""
    return bool(os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")) or os.name == "nt" or (
        os.uname().sysname == "Darwin"
    )


class TerritoryCleaningEnv(gymnasium.Env):
    """A differential-drive robot clears a territory by pushing objects out.

    ## Description
    The robot of a terraclean scenario drives on a Box2D floor among cans and
    boxes, and must push every object out over the boundary line (the
    paper's task; see docs/model.md, "The task"). Physics, motors, planning
    and rewards run in C++.

    ## Action Space
    ``action_mode="velocity"`` (``terraclean/TerritoryCleaning-v0``):
    ``Box(-1, 1, (2,), float32)``, the left and right wheel speeds as
    fractions of the robot's ``max_speed``, held for one control period
    (``control_period``, default 0.1 s: six physics steps at 60 Hz). Values
    outside [-1, 1] are clipped.

    ``action_mode="macro"`` (``terraclean/TerritoryCleaningMacro-v0``):
    ``Discrete(K * D)``. Action ``a`` pushes the object in slot ``a // D``
    along direction bin ``a % D`` (``direction_bins`` D, default 8): bin j is
    the sector of corridors turned from the object's minimal corridor T_min
    by about ``j * 360 / D`` degrees counter-clockwise (at the executive's
    5 degree step, 9 corridors a bin), and the action takes the first of
    them, in the rotating search's order (0, +5, -5, ...), where the paper's
    Conditions 1-3 hold. The C++ executive then runs the whole skill in one
    step: the A* path to the start place, turning to the push heading, the
    push, backing off. Where no corridor of the sector works, the robot
    waits one control period. After every step, where no path can start
    from the robot's place, it backs away first, as the executive does.
    ``action_masks()`` is True exactly for the actions that push (sb3-contrib's
    MaskablePPO uses it); the step uses the same examination. When no action
    can push, the episode ends (truncated); the mask then allows every
    present object's actions, so that a masked policy always has one.

    ``macro_actions="extended"`` (``terraclean/TerritoryCleaningMacro-v1``):
    ``Discrete(K * (R + 2) * D)``, 768 by default, with action
    ``a = (slot * (R + 2) + kind) * D + bin``, beyond the paper's model:
    - kind 0: an out or group push under the extended planner's conditions
      (group pushes carry objects out ahead of the pushed one); of the
      sector's corridors that qualify, the one of least estimated time;
    - kinds 1 .. R: a relocation of the object by each of v1's R = 4
      distances (0.25, 0.5, 1 and 3 R_MR), along the first of v1's 24
      relocation headings (every 15 degrees) in the bin's sector that qualifies,
      leaving the object on the territory; open only for an object that no
      out push can take;
    - kind R + 1: a contact push along the bin's centre with no condition
      checked, open only where no out or group push exists, and at most
      ``contact_pushes`` (default 12) times an episode, as the executive's
      ``extended`` policy makes them.
    A relocation earns no reward of its own: it is credited only through the
    removals it enables. ``info["contact_pushes"]`` counts the contact pushes
    so far. v0 keeps its action space, so that models saved for it load.

    ## Observation Space
    ``observation="vector"``: ``Box(float32)`` of size 6 + 5 K + 4
    (K = ``object_slots``, default 16, so 90), coordinates relative to the
    territory's bounding-box centre and divided by half its larger side S:
    - the robot: x, y, cos and sin of its heading, forward speed / max_speed,
      turn rate / max_angular_speed;
    - K object slots in scenario order: x, y, radius / S, present (1 while on
      the territory), signed distance to the boundary / S (negative inside);
      unused slots are zero;
    - the territory: 1 for a circle (0 for a polygon), half width / S, half
      height / S, line width / S.
    ``env.unwrapped.observation_names`` names every entry. The bounds come
    from the C++ layout.

    ``observation="image"``: ``Box(0, 255, (H, W, 3), uint8)``, a top-down
    picture drawn by the same renderer as ``Scenario.render``, in **RGB**
    channel order (channels last), letterboxed to ``image_size`` = (W, H),
    default (96, 96).

    ## Rewards
    Per step: ``removal_reward`` (+1) for each object whose circle has left
    the territory, ``-return_penalty`` (-1) for each that came back in,
    ``clear_bonus`` (+10) when the territory is clear, ``-time_cost`` (-0.1)
    per simulated second, and ``-outside_cost`` (-1) per second the robot
    spends fully outside.

    ## Starting State
    The scenario as its file gives it, or as the generator draws it from the
    reset seed; with several scenarios, the seed picks one. The seed also
    turns the robot to a random heading (``start_heading_jitter``, default
    pi rad either way) and moves it by up to ``start_position_jitter``
    (0.02 m) where that place is clear.

    ## Episode Termination
    ``terminated`` when every object is out; ``truncated`` when the
    scenario's ``time_limit`` (120 s for Kegelring) has passed, or, in macro
    mode, when no action can push (``info["truncation"]`` says which:
    ``"time_limit"`` or ``"nothing_pushable"``), as the executive would stop
    as impossible. ``info`` has
    ``removed``, ``sim_time`` [s] and ``path_length`` (the robot's travel
    this episode [m]); in macro mode also ``pushes_attempted`` and
    ``pushes_succeeded`` (this episode), and ``macro_failure``
    (why a macro did not push: ``""``, ``object_absent``,
    ``no_clear_corridor``, ``start_outside``, ``start_blocked``, ``no_path``,
    in v1 ``object_pushable``, ``push_exists`` or ``contacts_spent`` (an
    action of a kind not open now), ``objects_moved``, ``approach_timeout``,
    ``push_failed`` or ``time_limit``). After each macro step, ``env.unwrapped.step_timing``
    holds its wall-clock ``planning_seconds`` and ``physics_seconds`` (kept
    out of ``info``, which is the same for the same seed and actions).

    ## Arguments
    ``gymnasium.make("terraclean/TerritoryCleaning-v0", scenario="kegelring",
    generator=None, action_mode="velocity", observation="vector",
    control_period=0.1, object_slots=16, direction_bins=8,
    image_size=(96, 96), render_mode=None, **settings)``.
    ``scenario`` is a path, a built-in example name, a ``Scenario``, or a list
    of them. ``generator`` is a dict of ``terraclean.generate``'s keyword
    arguments (its ``seed`` comes from each reset) and replaces
    ``scenario``. ``settings`` are the reward weights and start jitters named
    above. ``render_mode`` ``"rgb_array"`` returns (H, W, 3) uint8 frames in
    RGB order; ``"human"`` shows them inline in Jupyter, or in a matplotlib
    window where a display exists (and drops them otherwise).
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 10}

    def __init__(
        self,
        scenario: Union[ScenarioLike, Iterable[ScenarioLike], None] = None,
        *,
        generator: dict[str, Any] | None = None,
        action_mode: str = "velocity",
        observation: str = "vector",
        control_period: float = 0.1,
        object_slots: int = 16,
        direction_bins: int = 8,
        image_size: tuple[int, int] = (96, 96),
        render_mode: str | None = None,
        **settings: float,
    ):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        if observation not in ("vector", "image"):
            raise ValueError(f"observation must be 'vector' or 'image', got {observation!r}")
        self._core = make_core_env(
            scenario,
            generator=generator,
            action_mode=action_mode,
            control_period=control_period,
            object_slots=object_slots,
            direction_bins=direction_bins,
            image_size=image_size,
            **settings,
        )
        self.action_mode = action_mode
        self.observation = observation
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": max(1, round(1.0 / control_period))}
        self.observation_names: list[str] = list(self._core.observation_names)
        self.observation_space = observation_space(self._core, observation)
        self.action_space = action_space(self._core)
        self._figure = None
        self.episodes = 0  # resets so far: lets policies notice a new episode
        self.step_timing: dict[str, float] = {}
        # The common case, a velocity step with no window, returns the C++
        # step's tuple as it comes: a new float32 observation (or uint8
        # image), a Python float, two bools and a new info dict.
        self._core_step_as_is = action_mode == "velocity" and render_mode != "human"
        self._image_observation = observation == "image"

    @property
    def scenario(self) -> _core.Scenario:
        """The current episode's scenario (after reset)."""
        return self._core.scenario

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        self.episodes += 1
        episode_seed = int(self.np_random.integers(0, 2**63 - 1))
        vector = self._core.reset(episode_seed)
        if self.render_mode == "human":
            self.render()
        return self._observe(vector), {"removed": 0, "sim_time": 0.0, "path_length": 0.0}

    def step(self, action):
        # The C++ side checks the shape, dtype and range.
        if self._core_step_as_is:
            return self._core.step(action, self._image_observation)
        if self.action_mode == "macro":
            vector, reward, terminated, truncated, info = self._core.step_macro(action)
            # Wall-clock times vary from run to run, so they stay out of info.
            self.step_timing = {key: info.pop(key) for key in ("planning_seconds", "physics_seconds")}
        else:
            vector, reward, terminated, truncated, info = self._core.step(action)
        if self.render_mode == "human":
            self.render()
        return self._observe(vector), float(reward), bool(terminated), bool(truncated), info

    def action_masks(self) -> np.ndarray:
        """Macro mode: one bool per action, True where it pushes (for MaskablePPO)."""
        if self.action_mode != "macro":
            raise ValueError("action_masks() needs action_mode='macro'")
        return self._core.action_mask()

    def _observe(self, vector: np.ndarray) -> np.ndarray:
        return self._core.image() if self.observation == "image" else vector

    def render(self):
        if self.render_mode is None:
            gymnasium.logger.warn("render() needs a render_mode: make the env with render_mode='rgb_array' or 'human'")
            return None
        frame = self._core.render(480)
        if self.render_mode == "rgb_array":
            return frame
        self._show(frame)
        return None

    def _show(self, frame: np.ndarray) -> None:
        try:
            from IPython import get_ipython
            from IPython.display import Image, clear_output, display

            if get_ipython() is not None and "IPKernelApp" in get_ipython().config:
                clear_output(wait=True)
                display(Image(data=_core.encode_png(frame)))
                return
        except ImportError:
            pass
        if not _has_display():
            return  # nowhere to show a window: human frames are dropped, as documented
        try:
            import matplotlib.pyplot as plt
        except ImportError:
            gymnasium.logger.warn("render_mode='human' needs matplotlib (pip install matplotlib) outside Jupyter")
            return
        if self._figure is None:
            self._figure = plt.figure("terraclean")
            self._image = plt.imshow(frame)
            plt.axis("off")
        else:
            self._image.set_data(frame)
        plt.pause(1.0 / self.metadata["render_fps"])

    def close(self):
        if self._figure is not None:
            import matplotlib.pyplot as plt

            plt.close(self._figure)
            self._figure = None
