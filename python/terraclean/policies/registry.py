"""Policies by name, for ``terraclean.experiments`` and ``python -m terraclean compare``.

A name gives a factory that makes the policy for an env, and the action mode
the env must have. ``"name:argument"`` passes ``argument`` on (for example
``"ppo:model.zip"``, a saved model).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

import gymnasium

__all__ = ["PolicySpec", "register", "make", "spec", "names"]


@dataclass(frozen=True)
class PolicySpec:
    name: str
    action_mode: str                                  # "velocity" or "macro"
    factory: Callable[[gymnasium.Env, str | None], Any]  # (env, argument) -> policy
    description: str = ""
    # argument -> the env settings the policy needs beyond its action mode
    # (``{"macro_actions": "extended"}`` for TerritoryCleaningMacro-v1); None: none
    env_kwargs: Callable[[str | None], dict[str, Any]] | None = None

    def env_settings(self, argument: str | None = None) -> dict[str, Any]:
        """The env settings the policy needs for ``argument``."""
        return {} if self.env_kwargs is None else dict(self.env_kwargs(argument))


_REGISTRY: dict[str, PolicySpec] = {}


def register(
    name: str,
    action_mode: str,
    factory: Callable[[gymnasium.Env, str | None], Any],
    description: str = "",
    env_kwargs: Callable[[str | None], dict[str, Any]] | None = None,
) -> None:
    """Makes ``name`` known; a name registered again is replaced. ``env_kwargs(argument)``
    gives the env settings the policy needs beyond its action mode."""
    if action_mode not in ("velocity", "macro"):
        raise ValueError(f"action_mode must be 'velocity' or 'macro', got {action_mode!r}")
    _REGISTRY[name] = PolicySpec(name, action_mode, factory, description, env_kwargs)


def spec(name: str) -> PolicySpec:
    """The policy named ``name`` (``"name"`` or ``"name:argument"``)."""
    base = name.split(":", 1)[0]
    if base not in _REGISTRY:
        raise ValueError(f"unknown policy {name!r}; known: {', '.join(names())}")
    return _REGISTRY[base]


def make(name: str, env: gymnasium.Env):
    """The policy ``name`` for ``env``, whose action mode must be the policy's."""
    policy_spec = spec(name)
    mode = env.unwrapped.action_mode
    if mode != policy_spec.action_mode:
        raise ValueError(f"policy {name!r} needs a {policy_spec.action_mode} env, got a {mode} env")
    argument = name.split(":", 1)[1] if ":" in name else None
    return policy_spec.factory(env, argument)


def names() -> list[str]:
    return sorted(_REGISTRY)
