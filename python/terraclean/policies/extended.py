"""Beyond the paper as policies: the extended planner (out, group and
relocation pushes chosen by estimated time; docs/planning.md, "Beyond the
paper") and the ordered search baseline (the same with a look-ahead of three
pushes on the kinematic model), in either mode.

>>> import gymnasium, terraclean
>>> env = gymnasium.make("terraclean/TerritoryCleaning-v0", scenario="fig10")
>>> policy = terraclean.policies.ExtendedPolicy(env)
>>> observation, info = env.reset(seed=0)
>>> action = policy.act(observation, info)  # wheel speeds, as fractions of max_speed
"""

from __future__ import annotations

from typing import Any

import gymnasium
import numpy as np

from terraclean.policies.primitive import PrimitivePolicy
from terraclean.policies.registry import register

__all__ = ["ExtendedPolicy", "OrderedPolicy"]

#: What TerritoryCleaningMacro-v1 is: the macro env with group, relocation and contact pushes.
MACRO_V1 = {"macro_actions": "extended"}


class ExtendedPolicy(PrimitivePolicy):
    """The C++ executive's ``extended`` policy (``terraclean simulate --policy extended``).

    Every push it plans meets the paper's Conditions 1-3; it carries objects
    out together (group pushes), relocates objects when no push exists, and
    where no push meets the conditions at all (a locked cluster or ring)
    makes up to 12 contact pushes in an episode, as ``naive`` would.

    - Velocity mode: the executive's wheel speeds, ticked once per env step.
    - Macro mode, on ``terraclean/TerritoryCleaningMacro-v1``: the action
      of the push the planner chooses now (its object, the bin whose sector
      holds its heading, its kind: out or group, a relocation's nearest
      distance, or the executive's contact push); where it chooses nothing
      an action can make, the first action the mask allows. The action's
      push is its sector's quickest out push (or first relocation) that
      meets the conditions, so it may differ from the planner's by a few
      degrees.
    """

    _policy = "extended"

    def __init__(self, env: gymnasium.Env):
        super().__init__(env)
        if self.action_mode == "macro" and self._env._core.macro_actions != "extended":
            raise ValueError(
                f"{type(self).__name__} in macro mode needs terraclean/TerritoryCleaningMacro-v1 "
                "(macro_actions='extended'): v0's actions have no relocations"
            )

    def _controller_arguments(self) -> dict[str, Any]:
        return {"policy": self._policy}

    def act(self, observation: Any, info: dict[str, Any] | None = None):
        if self.action_mode != "macro":
            return super().act(observation, info)
        core = self._env._core
        action = core.policy_action(self._policy)
        if action is None:
            action = int(np.flatnonzero(core.action_mask())[0])
        return np.int64(action)


class OrderedPolicy(ExtendedPolicy):
    """The ``ordered`` search baseline for speed: the extended policy with
    each push chosen by a look-ahead of three pushes on the kinematic model
    (estimated drive, turn and push times at the robot's limits), in either
    mode."""

    _policy = "ordered"


register(
    "extended",
    "velocity",
    lambda env, arg: ExtendedPolicy(env),
    "beyond the paper: out, group and relocation pushes chosen by time, through the C++ executive",
)
register(
    "ordered",
    "velocity",
    lambda env, arg: OrderedPolicy(env),
    "the extended policy with a look-ahead of three pushes: a search baseline for speed",
)
register(
    "extended-macro",
    "macro",
    lambda env, arg: ExtendedPolicy(env),
    "the extended planner's choice as a TerritoryCleaningMacro-v1 action",
    env_kwargs=lambda arg: MACRO_V1,
)
register(
    "ordered-macro",
    "macro",
    lambda env, arg: OrderedPolicy(env),
    "the ordered policy's choice as a TerritoryCleaningMacro-v1 action",
    env_kwargs=lambda arg: MACRO_V1,
)
