"""The paper's primitive behaviour model as a policy, and its demo.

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

__all__ = ["PrimitivePolicy", "demo_heuristic"]


class PrimitivePolicy:
    """The paper's primitive behaviour model (Algorithm 3), in either mode.

    - Macro mode: the action the model would choose now: the nearest object
      with a clear corridor, a free start place and a path, its corridor
      turned from T_min in steps of one direction bin (0, +1, -1, +2, ...).
      When no object can be pushed, the first action the mask allows.
    - Velocity mode: the wheel speeds of the C++ executive following the
      model (planner, path follower, positioning, push controller), ticked
      once per env step on the env's ground truth.

    The policy reads the state of ``env``'s C++ core, so ``act`` must be
    called with the observations of that env, in order.
    """

    def __init__(self, env: gymnasium.Env):
        unwrapped = env.unwrapped
        if not isinstance(unwrapped, TerritoryCleaningEnv):
            raise TypeError(f"PrimitivePolicy needs a terraclean TerritoryCleaningEnv, got {type(unwrapped).__name__}")
        self._env = unwrapped
        self.action_mode: str = unwrapped.action_mode
        self._controller = _core.PrimitiveController() if self.action_mode == "velocity" else None
        self._episode = -1

    def reset(self, seed: int | None = None) -> None:
        """Forget the current episode; the next act() starts afresh."""
        self._episode = -1

    def act(self, observation: Any, info: dict[str, Any] | None = None):
        core = self._env._core
        if self.action_mode == "macro":
            action = core.primitive_action()
            if action is None:
                action = int(np.flatnonzero(core.action_mask())[0])
            return np.int64(action)
        if self._episode != self._env.episodes:
            self._controller.reset(core)
            self._episode = self._env.episodes
        return self._controller.act(core)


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
