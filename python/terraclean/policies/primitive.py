"""The paper's primitive behaviour model as a policy, its variants, the
NaiveNearest baseline that drives the same controllers without the model's
checks, and the demo.

>>> import gymnasium, terraclean
>>> env = gymnasium.make("terraclean/TerritoryCleaningMacro-v0")
>>> policy = terraclean.policies.PrimitivePolicy(env)
>>> observation, info = env.reset(seed=0)
>>> observation, reward, terminated, truncated, info = env.step(policy.act(observation, info))
>>> info["macro_failure"]
''
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np

from terraclean import _core
from terraclean.envs import TerritoryCleaningEnv

from terraclean.policies.registry import register

__all__ = ["NaiveNearest", "PrimitivePolicy", "demo_heuristic"]


class PrimitivePolicy:
    """The paper's primitive behaviour model (Algorithm 3), in either mode.

    - Macro mode: the action the model would choose now: the nearest object
      with a clear corridor, a free start place and a path, its corridor
      turned from T_min at the executive's angle step (0, +5, -5, ... deg),
      as the bin whose sector holds it; that action makes exactly the
      model's push, so the episode is the executive's run. Where the model
      pushes nothing an action can reach, the first action the mask allows
      (where nothing at all can be pushed, the env ends the episode); the
      ``algorithm=2`` variant then tries T_min of the first object, and
      waits where it fails.
    - Velocity mode: the wheel speeds of the C++ executive following the
      model (planner, path follower, positioning, push controller), ticked
      once per env step on the env's ground truth.

    Variants (both modes): ``algorithm=2`` is Algorithm 2's search alone,
    T_min only, with no rotation (and no precondition check, so it runs on
    any layout and fails where T_min is blocked); ``order="cost"`` chooses
    the object with the least path length plus push length instead of the
    nearest.

    The policy reads the state of ``env``'s C++ core, so ``act`` must be
    called with the observations of that env, in order. In velocity mode,
    ``pushes_attempted`` and ``pushes_succeeded`` count the executive's
    pushes this episode.
    """

    _strategy = "primitive"

    def __init__(self, env: gymnasium.Env, *, algorithm: int = 3, order: str = "nearest"):
        unwrapped = env.unwrapped
        if not isinstance(unwrapped, TerritoryCleaningEnv):
            raise TypeError(f"{type(self).__name__} needs a terraclean TerritoryCleaningEnv, got {type(unwrapped).__name__}")
        if algorithm not in (2, 3):
            raise ValueError(f"algorithm must be 2 or 3 (Algorithm 1 is for one object), got {algorithm!r}")
        if order not in ("nearest", "cost"):
            raise ValueError(f"order must be 'nearest' or 'cost', got {order!r}")
        self._env = unwrapped
        self.action_mode: str = unwrapped.action_mode
        self.algorithm = algorithm
        self.order = order
        self._controller = (
            _core.PrimitiveController(**self._controller_arguments()) if self.action_mode == "velocity" else None
        )
        self._episode = -1

    def _controller_arguments(self) -> dict[str, Any]:
        """How the C++ executive is made, in velocity mode."""
        return {"algorithm": self.algorithm, "order": self.order, "strategy": self._strategy}

    def reset(self, seed: int | None = None) -> None:
        """Forget the current episode; the next act() starts afresh."""
        self._episode = -1

    def act(self, observation: Any, info: dict[str, Any] | None = None):
        core = self._env._core
        if self.action_mode == "macro":
            action = core.primitive_action(self.algorithm, self.order)
            if action is None and self.algorithm == 2:
                # Algorithm 2 alone knows T_min only: it tries that of the first
                # object on the territory, and waits where it fails.
                present = np.flatnonzero(core.present())
                action = int(present[0]) * core.direction_bins if present.size else 0
            elif action is None:
                # The model pushes nothing an action can reach (its object is
                # beyond the slots, or nothing is left to push and the env
                # ends the episode): the first action the mask allows.
                action = int(np.flatnonzero(core.action_mask())[0])
            return np.int64(action)
        if self._episode != self._env.episodes:
            self._controller.reset(core)
            self._episode = self._env.episodes
        return self._controller.act(core)

    @property
    def pushes_attempted(self) -> int | None:
        """Velocity mode: the executive's pushes begun this episode (None in macro mode: see info)."""
        return self._controller.pushes_attempted if self._controller is not None and self._episode >= 0 else None

    @property
    def pushes_succeeded(self) -> int | None:
        """Velocity mode: the executive's pushes that put their object out this episode."""
        return self._controller.pushes_succeeded if self._controller is not None and self._episode >= 0 else None


class NaiveNearest(PrimitivePolicy):
    """A baseline, velocity mode: the nearest object, pushed straight at its
    nearest boundary point, with no clearance checks.

    It drives the same C++ controllers as the model (path follower,
    positioning, push controller), but chooses each push with
    ``planning::naive_push``: T_min of the nearest object, its start place
    reached by the straight line, whatever lies in the way. It bumps into
    other objects, and re-plans when they move.
    """

    _strategy = "naive"

    def __init__(self, env: gymnasium.Env):
        super().__init__(env)
        if self.action_mode != "velocity":
            raise ValueError("NaiveNearest drives in velocity mode; make the env with action_mode='velocity'")


def demo_heuristic(
    env: gymnasium.Env | None = None, seed: int | None = None, render: bool = False
) -> float:
    """Runs one episode with PrimitivePolicy, as LunarLander's demo does.

    Prints the total reward and the objects removed, and returns the total
    reward. Without ``env``, uses the macro env on the Kegelring example.
    """
    if env is None:
        env = gymnasium.make("terraclean/TerritoryCleaningMacro-v0", render_mode="human" if render else None)
    policy = PrimitivePolicy(env)
    observation, info = env.reset(seed=seed)
    total = 0.0
    steps = 0
    while True:
        observation, reward, terminated, truncated, info = env.step(policy.act(observation, info))
        total += reward
        steps += 1
        if render and env.render_mode == "rgb_array":
            env.render()
        if terminated or truncated:
            break
    print(
        f"{'cleared' if terminated else 'time limit'} after {steps} steps, {info['sim_time']:.1f} s: "
        f"{info['removed']} removed, total reward {total:+.2f}"
    )
    return total


register("primitive", "macro", lambda env, arg: PrimitivePolicy(env), "the paper's model (Algorithm 3), one push per step")
register("primitive-velocity", "velocity", lambda env, arg: PrimitivePolicy(env), "the paper's model through the C++ executive")
register("minimal", "macro", lambda env, arg: PrimitivePolicy(env, algorithm=2), "Algorithm 2 alone: T_min only, no rotation")
register("cost", "macro", lambda env, arg: PrimitivePolicy(env, order="cost"), "Algorithm 3, cheapest push first")
register("naive", "velocity", lambda env, arg: NaiveNearest(env), "nearest object straight at the line, no checks")
