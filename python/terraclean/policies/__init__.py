"""Policies for terraclean's Gymnasium environments.

Every policy has ``act(observation, info) -> action`` and ``reset(seed)``,
and says in ``action_mode`` which action mode (``"velocity"`` or
``"macro"``) it uses. ``terraclean.policies.make(name, env)`` makes one by
name (``names()`` lists them).

- ``PrimitivePolicy``: the paper's primitive behaviour model (Algorithm 3),
  in both modes, and its variants (Algorithm 2 alone, cost order).
- ``NaiveNearest``: the nearest object straight at the line, no checks.
- ``ExtendedPolicy``: beyond the paper: out, group and relocation pushes
  chosen by estimated time, through the C++ executive (velocity) or as
  TerritoryCleaningMacro-v1 actions (macro).
- ``OrderedPolicy``: the same with a look-ahead of three pushes, the search
  baseline for speed.
"""

from __future__ import annotations

from terraclean.policies import extended, learned, scripted  # noqa: F401  (they register their policies)
from terraclean.policies.extended import ExtendedPolicy, OrderedPolicy
from terraclean.policies.primitive import NaiveNearest, PrimitivePolicy, demo_heuristic
from terraclean.policies.registry import make, names, register, spec
from terraclean.policies.scripted import RandomMacro, Star, Sweep
from terraclean.policies.learned import LearnedPolicy, load, shipped_model_path

__all__ = ["ExtendedPolicy", "OrderedPolicy", "NaiveNearest", "PrimitivePolicy", "demo_heuristic", "make", "names", "register", "spec"]
__all__ += ["RandomMacro", "Star", "Sweep"]
__all__ += ["LearnedPolicy", "load", "shipped_model_path"]
