"""Named scenario sets, so that a study is one line: ``evaluate(..., scenarios="gap")``.

A sweep is a list of scenario descriptions, each a dict: either
``terraclean.generate``'s keyword arguments (without ``seed``, which every
episode draws), or ``{"scenario": NAME_OR_PATH}`` for a fixed scenario file
or built-in example, whose start the episode seed varies.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

__all__ = ["Sweep", "MANEUVER_RADIUS", "GAP_FRACTIONS", "GAP_COUNTS", "GAP_TERRITORIES", "sweeps", "sweep", "SWEEPS"]

#: terraclean.generate's default manoeuvre radius R_MR [m].
MANEUVER_RADIUS = 0.11

#: The "gap" sweep's minimum gaps between objects, as fractions of 2 R_MR.
GAP_FRACTIONS = (0.25, 0.5, 0.75, 1.0, 1.5, 2.0)

#: The "gap" sweep's object counts, each on its own territory: a circle whose
#: area grows with the count (about 6 objects per square metre), large enough
#: for the generator to pack the count at the widest gap (2 x 2 R_MR) and
#: small enough for the paper's model to clear it well inside the scenario's
#: 120 s time limit (measured: 4 in about 30 s, 8 in 70 s, 10 in 90 s).
GAP_COUNTS = (4, 8, 10)
GAP_TERRITORIES = {4: "circle:0.8", 8: "circle:1.2", 10: "circle:1.3"}

#: The "count" sweep: the Kegelring ring and cans, ever more of them.
COUNT_OBJECTS = (2, 4, 6, 8, 10, 12, 14, 16)


@dataclass(frozen=True)
class Sweep:
    name: str
    description: str
    scenarios: tuple[dict[str, Any], ...]


def _gap() -> tuple[dict[str, Any], ...]:
    r_mr = MANEUVER_RADIUS
    return tuple(
        {
            "objects": count,
            "territory": GAP_TERRITORIES[count],
            "min_gap": round(fraction * 2.0 * r_mr, 9),
            # Every object 2 R_MR from the line (the planner's property test,
            # tests/cpp/test_planning_property.cpp), whatever the gap between
            # objects: the line never blocks the way round an object.
            "boundary_gap": round(2.0 * r_mr, 9),
            # The env moves the robot's start by up to 2 cm
            # (start_position_jitter): F_MR stays free of objects after it.
            "robot_gap": 0.02,
        }
        for count in GAP_COUNTS
        for fraction in GAP_FRACTIONS
    )


def _count() -> tuple[dict[str, Any], ...]:
    return tuple(
        {"objects": count, "territory": "circle:0.5", "radius": 0.035, "robot_gap": 0.02} for count in COUNT_OBJECTS
    )


SWEEPS: dict[str, Sweep] = {
    sweep.name: sweep
    for sweep in (
        Sweep(
            "gap",
            "object count (4, 8, 10) x minimum gap between objects as a fraction of 2 R_MR "
            "(0.25, 0.5, 0.75, 1, 1.5, 2), objects 2 R_MR from the line; from fraction 1 on, "
            "the paper's sufficient condition holds and its model must clear every scenario",
            _gap(),
        ),
        Sweep(
            "count",
            "the Kegelring ring (1 m across) with 2 to 16 cans 70 mm across at random, no spacing imposed",
            _count(),
        ),
        Sweep(
            "kegelring",
            "the built-in Kegelring example: eight cans in a 1 m ring; the episode seed varies the robot's start",
            ({"scenario": "kegelring"},),
        ),
    )
}


def sweeps() -> dict[str, str]:
    """The named sweeps, name -> one-line description."""
    return {name: sweep.description for name, sweep in SWEEPS.items()}


def sweep(name: str) -> list[dict[str, Any]]:
    """The scenario descriptions of sweep ``name`` (fresh copies: edit freely)."""
    if name not in SWEEPS:
        raise ValueError(f"unknown sweep {name!r}; known: {', '.join(SWEEPS)}")
    return copy.deepcopy(list(SWEEPS[name].scenarios))
