"""The extended planner beyond the paper as a policy: the C++ executive
choosing out, group and relocation pushes by estimated time, in velocity
mode (docs/planning.md, "Beyond the paper").

>>> import gymnasium, terraclean
>>> env = gymnasium.make("terraclean/TerritoryCleaning-v0", scenario="fig10")
>>> policy = terraclean.policies.ExtendedPolicy(env)
>>> observation, info = env.reset(seed=0)
>>> action = policy.act(observation, info)  # wheel speeds, as fractions of max_speed
"""

from __future__ import annotations

from typing import Any

import gymnasium

from terraclean.policies.primitive import PrimitivePolicy
from terraclean.policies.registry import register

__all__ = ["ExtendedPolicy"]


class ExtendedPolicy(PrimitivePolicy):
    """Velocity mode: the wheel speeds of the C++ executive running the
    extended planner (``terraclean simulate --policy extended``).

    Every push it plans meets the paper's Conditions 1-3; it carries objects
    out together (group pushes), relocates objects when no push exists, and
    where no push meets the conditions at all (a locked cluster or ring)
    makes up to 12 contact pushes in an episode, as ``naive`` would.
    """

    def __init__(self, env: gymnasium.Env):
        super().__init__(env)
        if self.action_mode != "velocity":
            raise ValueError("ExtendedPolicy drives in velocity mode; make the env with action_mode='velocity'")

    def _controller_arguments(self) -> dict[str, Any]:
        return {"policy": "extended"}


register(
    "extended",
    "velocity",
    lambda env, arg: ExtendedPolicy(env),
    "beyond the paper: out, group and relocation pushes chosen by time, through the C++ executive",
)
