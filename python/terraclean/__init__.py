"""terraclean: a robot that clears a territory by pushing every object out.

The C++ core (``terraclean._core``) holds the scenario model, geometry and
pictures; this package is its Python face.

>>> import terraclean
>>> ring = terraclean.Scenario.load("kegelring")      # a built-in example
>>> len(ring.objects)
8
>>> ring.render("kegelring.png")                       # doctest: +SKIP
"""

from __future__ import annotations

from terraclean import _core
from terraclean._core import GeneratorError, Object, Robot, Scenario, Territory
from terraclean._errors import Problem, ScenarioError
from terraclean._generate import generate

__version__: str = _core.__version__

__all__ = [
    "GeneratorError",
    "Object",
    "Problem",
    "Robot",
    "Scenario",
    "ScenarioError",
    "Territory",
    "__version__",
    "examples",
    "generate",
]


def examples() -> dict[str, str]:
    """The built-in example scenarios, name -> one-line description.

    Any of these names works wherever a scenario path is expected, for
    example ``Scenario.load("fig10")`` or ``terraclean render fig10 -o f.png``.
    """
    return dict(_core.examples())
