"""terraclean: a robot that clears a territory by pushing every object out.

The C++ core (``terraclean._core``) holds the scenario model, geometry, the
planner and pictures; this package is its Python face.

>>> import terraclean
>>> ring = terraclean.Scenario.load("kegelring")      # a built-in example
>>> len(ring.objects)
8
>>> ring.render("kegelring.png")                       # doctest: +SKIP
>>> plan = terraclean.plan(ring)                       # the paper's Algorithm 3
>>> plan.outcome, len(plan.pushes)
('cleared', 8)
>>> plan.render("kegelring-plan.png")                  # doctest: +SKIP
"""

from __future__ import annotations

import gymnasium

from terraclean import _core
from terraclean._core import (
    GeneratorError,
    Object,
    Plan,
    Push,
    Remaining,
    Robot,
    RobotLink,
    Run,
    Scenario,
    Territory,
    plan,
    simulate,
)
from terraclean._errors import PreconditionError, Problem, ScenarioError
from terraclean._generate import generate
from terraclean._report import RunReport, report

__version__: str = _core.__version__

# Gymnasium environments: gymnasium.make("terraclean/TerritoryCleaning-v0").
# gymnasium.make_vec(..., vectorization_mode="vector_entry_point") gives the native vector env.
gymnasium.register(
    id="terraclean/TerritoryCleaning-v0",
    entry_point="terraclean.envs:TerritoryCleaningEnv",
    vector_entry_point="terraclean.vector:TerritoryCleaningVectorEnv",
)
gymnasium.register(
    id="terraclean/TerritoryCleaningMacro-v0",
    entry_point="terraclean.envs:TerritoryCleaningEnv",
    vector_entry_point="terraclean.vector:TerritoryCleaningVectorEnv",
    kwargs={"action_mode": "macro"},
)
# v1: the action space grows by group, relocation and contact pushes; v0's stays, so saved models load.
gymnasium.register(
    id="terraclean/TerritoryCleaningMacro-v1",
    entry_point="terraclean.envs:TerritoryCleaningEnv",
    vector_entry_point="terraclean.vector:TerritoryCleaningVectorEnv",
    kwargs={"action_mode": "macro", "macro_actions": "extended"},
)

from terraclean import envs, policies, vector, vision  # noqa: E402  (they need the registrations above)

__all__ = [
    "GeneratorError",
    "Object",
    "Plan",
    "PreconditionError",
    "Problem",
    "Push",
    "Remaining",
    "Robot",
    "RobotLink",
    "Run",
    "RunReport",
    "Scenario",
    "ScenarioError",
    "Territory",
    "__version__",
    "envs",
    "examples",
    "generate",
    "plan",
    "policies",
    "report",
    "simulate",
    "vector",
    "vision",
]


def examples() -> dict[str, str]:
    """The built-in example scenarios, name -> one-line description.

    Any of these names works wherever a scenario path is expected, for
    example ``Scenario.load("fig10")`` or ``terraclean render fig10 -o f.png``.
    """
    return dict(_core.examples())
