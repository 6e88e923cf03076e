"""Policies for terraclean's Gymnasium environments.

Every policy has ``act(observation, info) -> action`` and ``reset(seed)``,
and says in ``action_mode`` which action mode (``"velocity"`` or
``"macro"``) it uses.

- ``PrimitivePolicy``: the paper's primitive behaviour model (Algorithm 3),
  in both modes.
"""

from __future__ import annotations

from terraclean.policies.primitive import PrimitivePolicy, demo_heuristic

__all__ = ["PrimitivePolicy", "demo_heuristic"]
