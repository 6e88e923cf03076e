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

from terraclean import _core

__all__ = [
    "Sweep", "MANEUVER_RADIUS", "GAP_FRACTIONS", "GAP_COUNTS", "GAP_TERRITORIES", "HARD_RADIUS", "sweeps", "sweep",
    "SWEEPS",
]

#: terraclean.generate's default manoeuvre radius R_MR [m]: the C++ robot's.
MANEUVER_RADIUS = _core.DEFAULT_MANEUVER_RADIUS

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


#: The "clutter" sweep: Kegelring-like clutter, 6 to 9 of its cans at random in its 1 m ring.
CLUTTER_OBJECTS = (6, 7, 8, 9)

#: The "hard" sweep's cans: the Kegelring's, 70 mm across.
HARD_RADIUS = 0.035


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


def _clutter() -> tuple[dict[str, Any], ...]:
    return tuple(
        {"objects": count, "territory": "circle:0.5", "radius": 0.035, "robot_gap": 0.02} for count in CLUTTER_OBJECTS
    )


def _count() -> tuple[dict[str, Any], ...]:
    return tuple(
        {"objects": count, "territory": "circle:0.5", "radius": 0.035, "robot_gap": 0.02} for count in COUNT_OBJECTS
    )


#: The hard layouts' time limit [s]: long enough for a careless pusher to
#: get there in the end, so that studies tell slow from stuck.
HARD_TIME_LIMIT = 300.0


def _ring(objects: int, fraction: float, territory: str, inside: int = 0) -> dict[str, Any]:
    """A closed ring of ``objects`` cans, neighbours ``fraction`` x 2 R_MR apart, the robot outside."""
    ring = {
        "layout": "ring",
        "objects": objects,
        "territory": territory,
        "radius": HARD_RADIUS,
        # The env moves the robot's start by up to 2 cm: it stays outside the ring.
        "robot_gap": 0.02,
        "ring_gap": round(fraction * 2.0 * MANEUVER_RADIUS, 9),
        "time_limit": HARD_TIME_LIMIT,
    }
    return {**ring, "inside": inside} if inside else ring


def _cluster(clusters: int, size: int, fraction: float, territory: str, against_line: bool) -> dict[str, Any]:
    """``clusters`` clusters of ``size`` cans, neighbours ``fraction`` x 2 R_MR apart."""
    cluster = {
        "layout": "cluster",
        "territory": territory,
        "radius": HARD_RADIUS,
        "robot_gap": 0.02,
        "clusters": clusters,
        "cluster_size": size,
        "gap_fraction": fraction,
        "time_limit": HARD_TIME_LIMIT,
    }
    return {**cluster, "against_line": True} if against_line else cluster


def _hard() -> tuple[dict[str, Any], ...]:
    # Each territory leaves room for the robot's manoeuvre disc (R_MR + 2 cm)
    # between the ring and the line: a ring of N cans with edge gap g has
    # radius (2 r + g) / (2 sin(pi / N)), and needs a circle of about that
    # plus 0.17 m.
    return (
        # The paper's Example 2 made smaller: 9 cans, gaps a quarter of 2 R_MR.
        _ring(9, 0.25, "circle:0.5"),
        # A ring of 14 as tight, as large as the Kegelring allows with the robot outside.
        _ring(14, 0.25, "circle:0.55"),
        # Gaps of R_MR: the robot's body (0.2 m across) still cannot pass.
        _ring(10, 0.5, "circle:0.6"),
        # The same gaps in a ring of 14 filling a 1.5 m circle.
        _ring(14, 0.5, "circle:0.75"),
        # Gaps of 1.5 R_MR: the corridors inwards still meet the far side of the ring.
        _ring(9, 0.75, "circle:0.6"),
        # The same gaps in a ring of 12, wide enough that a corridor outwards is clear, but not the way in.
        _ring(12, 0.75, "circle:0.75"),
        # Gaps of 0.187 m, just narrower than the robot's body: the edge of the family
        # (at 2 R_MR, 0.22 m, Algorithm 3 clears every ring).
        _ring(9, 0.85, "circle:0.65"),
        # Cans inside a closed ring: the robot cannot reach them either.
        _ring(10, 0.25, "circle:0.5", inside=1),
        _ring(12, 0.5, "circle:0.6", inside=3),
        _ring(11, 0.75, "circle:0.75", inside=2),
        # A compact cluster in the open, neighbours R_MR / 2 apart: no free start place behind a can with two
        # neighbours (from about 0.45 x 2 R_MR on, Algorithm 3 peels clusters from the outside in).
        _cluster(1, 7, 0.25, "circle:0.5", against_line=False),
        # The paper's first failure case: the same cluster pressed against the line.
        _cluster(1, 7, 0.25, "circle:0.5", against_line=True),
        # A larger, looser cluster against the line.
        _cluster(1, 9, 0.35, "circle:0.6", against_line=True),
        # Twelve cans against the line: many cans with no start place.
        _cluster(1, 12, 0.3, "circle:0.6", against_line=True),
        # Two clusters against the line, 2 R_MR apart: the robot can go between them, not into them.
        _cluster(2, 6, 0.3, "circle:0.75", against_line=True),
        # Two clusters in the open at 0.4 x 2 R_MR, just below where Algorithm 3 starts to clear them.
        _cluster(2, 6, 0.4, "circle:0.75", against_line=False),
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
            "hard",
            "the paper's failure cases in circles 1 to 1.5 m across, cans 70 mm across: closed rings of 9 to 14 "
            "cans with gaps of 0.25 to 0.85 x 2 R_MR and the robot outside (some with cans inside), and compact "
            "clusters of 6 to 12 cans with gaps of 0.25 to 0.4 x 2 R_MR, some against the line",
            _hard(),
        ),
        Sweep(
            "clutter",
            "Kegelring-like clutter: 6 to 9 cans 70 mm across at random in the Kegelring's 1 m ring, "
            "no spacing imposed (the layouts are new every episode)",
            _clutter(),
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
