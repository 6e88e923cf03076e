"""Random valid scenarios, as ``terraclean generate`` writes them."""

from __future__ import annotations

from terraclean import _core

__all__ = ["generate"]


def generate(
    *,
    seed: int = 0,
    layout: str = "uniform",
    objects: int = 8,
    territory: str = "circle:0.5",
    min_gap: float = 0.0,
    radius: float | tuple[float, float] = 0.035,
    boundary_gap: float = 0.0,
    robot_gap: float = 0.0,
    maneuver_radius: float = _core.DEFAULT_MANEUVER_RADIUS,
    ring_gap: float | None = None,
    ring_radius: float | None = None,
    inside: int = 0,
    robot_side: str = "outside",
    jitter: float = 0.002,
    clusters: int = 1,
    cluster_size: int = 5,
    gap_fraction: float = 0.5,
    against_line: bool = False,
    max_attempts: int = 20000,
    name: str | None = None,
    time_limit: float = 120.0,
) -> _core.Scenario:
    """Draw a random valid scenario.

    The same arguments give the same scenario, byte for byte, on every machine
    (``generate(...).to_json()``), and the same file as ``terraclean generate``.

    Args:
        seed: random seed (non-negative).
        layout: how the objects are laid out:

            - ``"uniform"``: the robot's pose (its manoeuvre disc inside the
              territory), then each object anywhere, by rejection sampling;
            - ``"ring"``: the paper's closed ring: ``objects`` cans with
              their centres on a circle, neighbours ``ring_gap`` apart edge
              to edge, the robot outside (or inside) it, and ``inside`` cans
              at random inside it;
            - ``"cluster"``: the paper's dense clusters: ``clusters``
              compact patches of ``cluster_size`` cans on a triangular
              lattice, neighbours ``gap_fraction * 2 * maneuver_radius``
              apart edge to edge, optionally slid against the line; then the
              robot's pose clear of every can.
        objects: number of objects; for a ring, the cans on the ring (>= 3).
            Not used by the cluster layout.
        territory: ``"circle:RADIUS"`` or ``"square:SIDE"``, in metres.
        min_gap: smallest edge-to-edge gap between objects [m]. The paper's
            clearing guarantee holds for gaps >= 2 * maneuver_radius. For a
            ring, between the cans inside it and every other can; for
            clusters, between clusters, where it is larger than
            2 * maneuver_radius (their smallest gap).
        radius: object radius [m], or a ``(min, max)`` range. Rings and
            clusters are spaced for the largest radius.
        boundary_gap: smallest gap between an object and the boundary [m]
            (at most 0.001 with ``against_line``).
        robot_gap: extra gap between objects and the robot's manoeuvre disc
            [m]; for rings and clusters, the grown disc also stays inside
            the territory.
        maneuver_radius: the robot's manoeuvre radius R_MR [m].
        ring_gap: ring: edge-to-edge gap between neighbouring cans [m]; the
            ring's radius follows (centre distance 2 r + ring_gap
            = 2 R sin(pi / objects)). ``None``: 0.05, unless ``ring_radius``
            is given.
        ring_radius: ring: radius of the circle of can centres [m], instead
            of ``ring_gap`` (the gap then follows). Give one or the other.
        inside: ring: cans placed at random wholly inside the ring.
        robot_side: ring: ``"outside"`` (its manoeuvre disc outside the
            ring, no path in for a narrow ring) or ``"inside"``.
        jitter: ring: largest random shift of each ring can's centre [m];
            a shift never puts a can onto its neighbour.
        clusters: cluster: number of clusters (>= 1).
        cluster_size: cluster: cans per cluster (>= 1).
        gap_fraction: cluster: edge-to-edge gap between neighbouring cans of
            a cluster as a fraction of 2 * maneuver_radius (> 0).
        against_line: cluster: slide each cluster along a random direction
            until its outermost can is 1 to 3 mm from the boundary.
        max_attempts: random placements tried per object (or per ring, or
            cluster) before giving up.
        name: scenario name; by default one is made from the arguments.
        time_limit: the scenario's time limit [s] (the env truncates an
            episode there, and ``simulate`` stops).

    Raises:
        GeneratorError: (a ValueError) for an invalid argument (the message
            names it), an option of another layout, a ring that cannot fit,
            or when the objects cannot be placed within ``max_attempts``
            tries ("cannot place ...").
    """
    return _core.generate(
        seed=seed,
        layout=layout,
        objects=objects,
        territory=territory,
        min_gap=min_gap,
        radius=tuple(radius) if isinstance(radius, (tuple, list)) else radius,
        boundary_gap=boundary_gap,
        robot_gap=robot_gap,
        maneuver_radius=maneuver_radius,
        ring_gap=ring_gap,
        ring_radius=ring_radius,
        inside=inside,
        robot_side=robot_side,
        jitter=jitter,
        clusters=clusters,
        cluster_size=cluster_size,
        gap_fraction=gap_fraction,
        against_line=against_line,
        max_attempts=max_attempts,
        name=name,
        time_limit=time_limit,
    )
