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
    paper's task; see PAPER.md). Physics, motors and rewards run in C++.

    ## Action Space
    ``Box(-1, 1, (2,), float32)``: the left and right wheel speeds, as
    fractions of the robot's ``max_speed``. Each action is held for one
    control period (``control_period``, default 0.1 s: six physics steps at
    60 Hz). Values outside [-1, 1] are clipped.

    ## Observation Space
    ``Box(float32)`` of size 6 + 5 K + 4 (K = ``object_slots``, default 16,
    so 90), coordinates relative to the territory's bounding-box centre and
    divided by half its larger side S:
    - the robot: x, y, cos and sin of its heading, forward speed / max_speed,
      turn rate / max_angular_speed;
    - K object slots in scenario order: x, y, radius / S, present (1 while on
      the territory), signed distance to the boundary / S (negative inside);
      unused slots are zero;
    - the territory: 1 for a circle (0 for a polygon), half width / S, half
      height / S, line width / S.
    ``env.unwrapped.observation_names`` names every entry. The bounds come
    from the C++ layout.

    ## Rewards
    Per step: +1 for each object whose circle has left the territory, -1 for
    each that came back in, +10 when the territory is clear, -0.1 per
    simulated second, and -1 per second the robot spends fully outside.

    ## Starting State
    The scenario as its file gives it. With several scenarios, ``reset(seed)``
    picks one from the seed.

    ## Episode Termination
    ``terminated`` when every object is out; ``truncated`` when the
    scenario's ``time_limit`` (120 s for Kegelring) has passed.

    ## Arguments
    ``gymnasium.make("terraclean/TerritoryCleaning-v0", scenario="kegelring",
    control_period=0.1, object_slots=16, render_mode=None)``.
    ``scenario`` is a path, a built-in example name, a ``Scenario``, or a list
    of them. ``render_mode`` ``"rgb_array"`` returns (H, W, 3) uint8 frames in
    RGB order; ``"human"`` shows them inline in Jupyter, or in a
    matplotlib window where a display exists (and drops them otherwise).
    """

    metadata = {"render_modes": ["rgb_array", "human"], "render_fps": 10}

    def __init__(
        self,
        scenario: Union[ScenarioLike, Iterable[ScenarioLike]] = "kegelring",
        *,
        control_period: float = 0.1,
        object_slots: int = 16,
        render_mode: str | None = None,
    ):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode must be one of {self.metadata['render_modes']} or None, got {render_mode!r}")
        self._core = _core.Env(_scenarios(scenario), control_period, object_slots)
        self.render_mode = render_mode
        self.metadata = {**self.metadata, "render_fps": max(1, round(1.0 / control_period))}
        self.observation_names: list[str] = list(self._core.observation_names)
        self.observation_space = spaces.Box(
            low=self._core.observation_low, high=self._core.observation_high, dtype=np.float32
        )
        self.action_space = spaces.Box(low=-1.0, high=1.0, shape=(2,), dtype=np.float32)
        self._figure = None

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        episode_seed = int(self.np_random.integers(0, 2**63 - 1))
        observation = self._core.reset(episode_seed)
        if self.render_mode == "human":
            self.render()
        return observation, {"removed": 0, "sim_time": 0.0}

    def step(self, action):
        # The C++ side checks the shape and that the values are finite.
        observation, reward, terminated, truncated, removed, sim_time = self._core.step(action)
        if self.render_mode == "human":
            self.render()
        return observation, float(reward), bool(terminated), bool(truncated), {"removed": removed, "sim_time": sim_time}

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
