"""Random valid scenarios, as ``terraclean generate`` writes them."""

from __future__ import annotations

from terraclean import _core

__all__ = ["generate"]


def generate(
    *,
    seed: int = 0,
    objects: int = 8,
    territory: str = "circle:0.5",
    min_gap: float = 0.0,
    radius: float | tuple[float, float] = 0.035,
    boundary_gap: float = 0.0,
    robot_gap: float = 0.0,
    maneuver_radius: float = 0.11,
    max_attempts: int = 20000,
    name: str | None = None,
) -> _core.Scenario:
    """Draw a random valid scenario.

    The same arguments give the same scenario, byte for byte, on every machine
    (``generate(...).to_json()``), and the same file as ``terraclean generate``.

    Args:
        seed: random seed (non-negative).
        objects: number of objects.
        territory: ``"circle:RADIUS"`` or ``"square:SIDE"``, in metres.
        min_gap: smallest edge-to-edge gap between objects [m]. The paper's
            clearing guarantee holds for gaps >= 2 * maneuver_radius.
        radius: object radius [m], or a ``(min, max)`` range.
        boundary_gap: smallest gap between an object and the boundary [m].
        robot_gap: extra gap between objects and the robot's manoeuvre disc [m].
        maneuver_radius: the robot's manoeuvre radius R_MR [m].
        max_attempts: random placements tried per object before giving up.
        name: scenario name; by default one is made from the arguments.

    Raises:
        GeneratorError: (a ValueError) for an invalid argument, or when the
            objects cannot be packed within ``max_attempts`` tries each.
    """
    return _core.generate(
        seed=seed,
        objects=objects,
        territory=territory,
        min_gap=min_gap,
        radius=tuple(radius) if isinstance(radius, (tuple, list)) else radius,
        boundary_gap=boundary_gap,
        robot_gap=robot_gap,
        maneuver_radius=maneuver_radius,
        max_attempts=max_attempts,
        name=name,
    )
