"""An independent checker of "terraclean-plan" files (docs/formats.md, "Plan").

It replays a plan's pushes against its scenario and checks the paper's
Conditions 1-3 and the plan's other fields in exact geometry. It shares no code
with the project (it does not import terraclean): its small geometry is a
second implementation, so that a bug in the project's geometry cannot hide
itself in the tests. tests/cpp/support/plan_checker.cpp is the same checker in
C++, with the same messages.

All lengths are in metres and all angles in radians, as in the files.

Plans of format version 1 and 2 are read. Notation: c, r are the pushed
object's centre and radius before the push, u the unit vector of `direction`,
R_MR the robot's maneuver radius, rho = hypot(L, W) / 2 its circumscribed
radius, w = max(2 r, 2 R_MR).

The pushes are replayed in order: the robot starts at its pose's position and
ends each push at `robot_final`. In version 1 every push is an out push, and
`kind`, `carried` and `distance` are unknown keys. In version 2 each push has
a `kind`: "out", "group" or "relocate"; `carried` belongs to group pushes only
and `distance` to relocations only.

An out push (either version) removes its object. Checked (tolerances in
brackets):
- the pushed object exists and is still on the territory;
- Condition 1: the corridor has width w [1e-9 m] and runs from c along u to
  the boundary [1e-6 m], and its rectangle meets no other remaining object
  [1e-9 m];
- `rotation` is the signed angle from the minimal corridor: the heading
  `direction - rotation` reaches the boundary after the minimal distance
  [1e-6 m] and, where the nearest boundary point is unique, equals the heading
  to it [1e-6 rad];
- Condition 2: `start` is c - u (r + R_MR) [1e-3 m], and F_MR (radius R_MR)
  there lies inside the territory and meets no other remaining object
  [1e-9 m];
- Condition 3: `path` runs from the robot's position to `start` [1e-9 m], and
  the robot's circumscribed circle (radius rho), swept along it, stays inside
  the territory and meets no remaining object, the pushed one included
  [1e-9 m];
- `object_final` lies ahead on the corridor axis [1e-6 m] with the object's
  circle fully outside the territory [1e-9 m];
- `robot_final` lies on the axis [1e-6 m] with the robot's circumscribed
  circle inside the territory [1e-9 m].

A group push is an out push that also carries the objects `carried` (a
non-empty list of distinct ids of other remaining objects) out; it removes
them all. Checked as an out push, except that the corridor may hold the
carried objects (Conditions 2 and 3 count them as obstacles), and:
- each carried object j lies ahead, s_j = (c_j - c) . u > 0, and its disc
  within the robot's front band: at most R_MR - r_j from the axis [1e-9 m];
- the bulldozer model: the robot's front face ends D - r ahead of c along u,
  D = |object_final - c|, and pushes each carried object whose rear s_j - r_j
  is behind it until its rear is at the face; each carried disc, so moved,
  lies fully outside the territory [1e-9 m].

A relocation moves its object `distance` d > 0 along u and leaves it on the
territory at `object_final`, where later pushes see it. Checked:
- the corridor has length d [1e-6 m] and width w [1e-9 m], and the rectangle
  from c to c + d u meets no other remaining object [1e-9 m];
- `rotation`, Condition 2 and Condition 3 as for an out push;
- `object_final` is c + d u [1e-6 m], and its disc lies inside the territory
  and meets no other remaining object [1e-9 m];
- `robot_final` lies on the axis [1e-6 m], behind `object_final` along u, with
  F_MR there inside the territory [1e-9 m].

Then, for every plan:
- `outcome` is "cleared" exactly when no object remains, and `remaining` lists
  each remaining object once, with a known reason;
- format, version, algorithm ("extended" in version 2 only) and outcome names,
  and finite numbers (in `stats` too, whose keys are otherwise free).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, Optional

__all__ = ["check_plan"]

# Tolerances of the plan contract.
CONTACT_TOLERANCE = 1e-9  # overlap allowed between bodies, and with the boundary [m]
WIDTH_TOLERANCE = 1e-9  # corridor width [m]
LENGTH_TOLERANCE = 1e-6  # corridor length, minimal-corridor distance [m]
ANGLE_TOLERANCE = 1e-6  # rotation [rad]
AXIS_TOLERANCE = 1e-6  # distance of a final position from the corridor axis [m]
START_TOLERANCE = 1e-3  # start place against c - u (r + R_MR) [m]
ENDPOINT_TOLERANCE = 1e-9  # path ends against robot position and start [m]
# Two boundary distances closer than this count as a tie: the nearest boundary
# point, and so the minimal heading, is then not unique [m].
TIE_TOLERANCE = 1e-6

REASONS = ("no_clear_corridor", "start_outside", "start_blocked", "no_path")
ALGORITHMS = ("primitive", "minimal", "single_object")  # and "extended", in version 2
VERSIONS = (1, 2)
OUTCOMES = ("cleared", "impossible", "cancelled")

Point = tuple[float, float]  # a point or vector of the plane [m]


# ---------------------------------------------------------------- geometry


def _sub(a: Point, b: Point) -> Point:
    return (a[0] - b[0], a[1] - b[1])


def _add(a: Point, b: Point) -> Point:
    return (a[0] + b[0], a[1] + b[1])


def _scale(s: float, a: Point) -> Point:
    return (s * a[0], s * a[1])


def _dot(a: Point, b: Point) -> float:
    return a[0] * b[0] + a[1] * b[1]


def _norm(a: Point) -> float:
    return math.hypot(a[0], a[1])


def _distance(a: Point, b: Point) -> float:
    return _norm(_sub(a, b))


def _heading_vector(angle: float) -> Point:
    """The unit vector of heading `angle` [rad]."""
    return (math.cos(angle), math.sin(angle))


def _left_normal(u: Point) -> Point:
    """`u` turned a quarter turn counter-clockwise."""
    return (-u[1], u[0])


def _wrap_angle(angle: float) -> float:
    """`angle` wrapped to [-pi, pi] [rad]."""
    return math.remainder(angle, 2.0 * math.pi)


def _distance_to_segment(p: Point, a: Point, b: Point) -> float:
    """Distance from `p` to the segment from `a` to `b` [m]."""
    ab = _sub(b, a)
    length_squared = _dot(ab, ab)
    if length_squared == 0.0:
        return _distance(p, a)
    t = min(1.0, max(0.0, _dot(_sub(p, a), ab) / length_squared))
    return _distance(p, _add(a, _scale(t, ab)))


def _distance_to_corridor(p: Point, origin: Point, u: Point, length: float, half_width: float) -> float:
    """Distance from `p` to the rectangle that runs `length` from `origin` along
    the unit vector `u`, `half_width` to each side of its axis; 0 inside [m]."""
    d = _sub(p, origin)
    along = _dot(d, u)
    across = abs(_dot(d, _left_normal(u)))
    beyond_ends = max(0.0, -along, along - length)
    beyond_sides = max(0.0, across - half_width)
    return math.hypot(beyond_ends, beyond_sides)


def _signed_area(vertices: list[Point]) -> float:
    """Signed area of the polygon: positive for counter-clockwise vertices [m^2]."""
    twice_area = 0.0
    for i, a in enumerate(vertices):
        b = vertices[(i + 1) % len(vertices)]
        twice_area += a[0] * b[1] - b[0] * a[1]
    return 0.5 * twice_area


@dataclass(frozen=True)
class _Edge:
    """One edge of a counter-clockwise convex polygon, with its outward unit normal."""

    start: Point
    end: Point
    outward: Point


class _Territory:
    """The territory A: a disc or a convex polygon."""

    def __init__(self, center: Point = (0.0, 0.0), radius: float = 0.0, edges: Optional[list[_Edge]] = None):
        self._is_circle = edges is None
        self._center = center
        self._radius = radius
        self._edges = edges or []

    @classmethod
    def circle(cls, center: Point, radius: float) -> _Territory:
        return cls(center=center, radius=radius)

    @classmethod
    def polygon(cls, vertices: list[Point]) -> _Territory:
        """`vertices` in either orientation; they are put counter-clockwise.
        Zero-length edges are dropped. Requires a non-degenerate convex polygon."""
        if _signed_area(vertices) < 0.0:
            vertices = list(reversed(vertices))
        edges = []
        for i, start in enumerate(vertices):
            end = vertices[(i + 1) % len(vertices)]
            length = _distance(start, end)
            if length > 0.0:
                along = _scale(1.0 / length, _sub(end, start))
                edges.append(_Edge(start, end, (along[1], -along[0])))
        return cls(edges=edges)

    def signed_distance(self, p: Point) -> float:
        """Negative inside (minus the distance to the boundary), positive
        outside (the distance to the territory) [m]."""
        if self._is_circle:
            return _distance(p, self._center) - self._radius
        deepest = max(_dot(edge.outward, _sub(p, edge.start)) for edge in self._edges)
        if deepest <= 0.0:
            return deepest
        return min(_distance_to_segment(p, edge.start, edge.end) for edge in self._edges)

    def exit_distance(self, origin: Point, u: Point) -> float:
        """Distance from `origin`, inside, along the unit vector `u` to where
        the ray leaves the territory [m]."""
        if self._is_circle:
            d = _sub(origin, self._center)
            half_b = _dot(u, d)
            c = _dot(d, d) - self._radius * self._radius
            return -half_b + math.sqrt(max(0.0, half_b * half_b - c))
        exit_at = math.inf
        for edge in self._edges:
            approach = _dot(edge.outward, u)
            if approach > 0.0:
                exit_at = min(exit_at, max(0.0, _dot(edge.outward, _sub(edge.start, origin))) / approach)
        return exit_at

    def nearest_boundary_heading(self, p: Point) -> Optional[float]:
        """The heading from `p`, inside, to its nearest boundary point [rad],
        or None when that point is not unique (within TIE_TOLERANCE)."""
        if self._is_circle:
            d = _sub(p, self._center)
            if _norm(d) <= TIE_TOLERANCE:
                return None
            return math.atan2(d[1], d[0])
        deepest = self.signed_distance(p)
        nearest = [e for e in self._edges if _dot(e.outward, _sub(p, e.start)) >= deepest - TIE_TOLERANCE]
        if len(nearest) != 1:
            return None
        return math.atan2(nearest[0].outward[1], nearest[0].outward[0])


# ---------------------------------------------------------------- messages


def _number_text(value: float) -> str:
    """`value` as a short decimal, e.g. "-0.0031"."""
    return f"{value:.6g}"


def _point_text(p: Point) -> str:
    """`p` as "(x, y)"."""
    return f"({_number_text(p[0])}, {_number_text(p[1])})"


# ---------------------------------------------------------------- reading JSON

_MISSING = object()


def _member(obj: Any, key: str) -> Any:
    """The member `key` of `obj`, or _MISSING when `obj` is no dict or lacks it."""
    if not isinstance(obj, dict):
        return _MISSING
    return obj.get(key, _MISSING)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _read_number(value: Any, what: str, out: list[str]) -> Optional[float]:
    """A finite number, or a message naming `what` (e.g. "push 0 (can1): direction")."""
    if value is _MISSING:
        out.append(f"{what} is missing")
        return None
    if not _is_number(value):
        out.append(f"{what} is not a number")
        return None
    number = float(value)
    if not math.isfinite(number):
        out.append(f"{what} is not finite")
        return None
    return number


def _read_string(value: Any, what: str, out: list[str]) -> Optional[str]:
    """A string, or a message naming `what`."""
    if value is _MISSING:
        out.append(f"{what} is missing")
        return None
    if not isinstance(value, str):
        out.append(f"{what} is not a string")
        return None
    return value


def _read_numbers(value: Any, count: int, what: str, out: list[str]) -> Optional[list[float]]:
    """The first `count` finite numbers of a list (it may hold more, as a pose
    does), or a message naming `what`."""
    if value is _MISSING:
        out.append(f"{what} is missing")
        return None
    if not isinstance(value, (list, tuple)) or len(value) < count:
        out.append(f"{what} is not an array of {count} numbers")
        return None
    numbers = []
    for i in range(count):
        number = _read_number(value[i], f"{what}[{i}]", out)
        if number is None:
            return None
        numbers.append(number)
    return numbers


def _read_point(value: Any, what: str, out: list[str]) -> Optional[Point]:
    """A point [x, y], or a message naming `what`."""
    numbers = _read_numbers(value, 2, what, out)
    return None if numbers is None else (numbers[0], numbers[1])


def _check_all_finite(value: Any, where: str, out: list[str]) -> None:
    """Reports every non-finite number under `value`, which is at `where`."""
    if isinstance(value, float) and not math.isfinite(value):
        out.append(f"{where} is not finite")
    elif isinstance(value, dict):
        for key, item in value.items():
            _check_all_finite(item, f"{where}/{key}", out)
    elif isinstance(value, (list, tuple)):
        for i, item in enumerate(value):
            _check_all_finite(item, f"{where}/{i}", out)


# ---------------------------------------------------------------- the scenario


@dataclass(frozen=True)
class _Object:
    """An object as the model sees it: its circumscribed circle."""

    id: str
    position: Point  # centre [m]
    radius: float  # circumscribed radius r [m]


@dataclass(frozen=True)
class _Scenario:
    """The scenario, reduced to what the plan contract needs."""

    territory: _Territory
    robot_position: Point  # from robot.pose [m]
    maneuver_radius: float  # R_MR [m]
    robot_circumradius: float  # rho = hypot(L, W) / 2 of the footprint [m]
    objects: list[_Object]  # in file order


def _read_territory(scenario: Any, out: list[str]) -> Optional[_Territory]:
    territory = _member(scenario, "territory")
    circle = _member(territory, "circle")
    if circle is not _MISSING:
        center = _read_point(_member(circle, "center"), "scenario: territory.circle.center", out)
        radius = _read_number(_member(circle, "radius"), "scenario: territory.circle.radius", out)
        if center is None or radius is None:
            return None
        return _Territory.circle(center, radius)
    polygon = _member(territory, "polygon")
    if not isinstance(polygon, (list, tuple)):
        out.append("scenario: territory is neither a circle nor a polygon")
        return None
    vertices = []
    for i, item in enumerate(polygon):
        vertex = _read_point(item, f"scenario: territory.polygon[{i}]", out)
        if vertex is None:
            return None
        vertices.append(vertex)
    if len(vertices) < 3 or _signed_area(vertices) == 0.0:
        out.append("scenario: territory polygon is degenerate")
        return None
    return _Territory.polygon(vertices)


def _read_scenario(scenario: Any, out: list[str]) -> Optional[_Scenario]:
    errors_before = len(out)
    fmt = _read_string(_member(scenario, "format"), "scenario: format", out)
    if fmt is not None and fmt != "terraclean-scenario":
        out.append(f"scenario: format is '{fmt}', expected 'terraclean-scenario'")
    territory = _read_territory(scenario, out)
    robot = _member(scenario, "robot")
    pose = _read_numbers(_member(robot, "pose"), 3, "scenario: robot.pose", out)
    maneuver_radius = _read_number(_member(robot, "maneuver_radius"), "scenario: robot.maneuver_radius", out)
    footprint = _member(robot, "footprint")
    length = _read_number(_member(footprint, "length"), "scenario: robot.footprint.length", out)
    width = _read_number(_member(footprint, "width"), "scenario: robot.footprint.width", out)

    objects: list[_Object] = []
    items = _member(scenario, "objects")
    if not isinstance(items, (list, tuple)):
        out.append("scenario: objects is not an array")
    else:
        ids: set[str] = set()
        for i, item in enumerate(items):
            where = f"scenario: objects[{i}]"
            object_id = _read_string(_member(item, "id"), f"{where}.id", out)
            position = _read_point(_member(item, "position"), f"{where}.position", out)
            radius = _read_number(_member(item, "radius"), f"{where}.radius", out)
            if object_id is not None:
                if object_id in ids:
                    out.append(f"{where}: duplicate id '{object_id}'")
                ids.add(object_id)
            if object_id is not None and position is not None and radius is not None:
                objects.append(_Object(object_id, position, radius))
    if len(out) != errors_before:
        return None
    assert territory is not None and pose is not None and maneuver_radius is not None
    assert length is not None and width is not None
    return _Scenario(territory, (pose[0], pose[1]), maneuver_radius, 0.5 * math.hypot(length, width), objects)


# ---------------------------------------------------------------- the plan

# The kinds of push of plan format version 2. Every push of version 1 is an out push.
OUT = "out"  # pushes the object out of the territory
GROUP = "group"  # an out push whose robot front carries other objects out too
RELOCATE = "relocate"  # moves the object a chosen distance and leaves it inside
KINDS = (OUT, GROUP, RELOCATE)
VERSION_2_KEYS = ("kind", "carried", "distance")


@dataclass(frozen=True)
class _PushRecord:
    """One entry of `pushes`, read and checked for shape."""

    direction: float  # heading of u [rad]
    rotation: float  # signed angle from the minimal corridor [rad]
    start: Point  # start place S [m]
    corridor_length: float  # [m]
    corridor_width: float  # [m]
    path: list[Point]  # robot path to S [m]
    object_final: Point  # [m]
    robot_final: Point  # [m]
    kind: str = OUT
    carried: tuple[str, ...] = ()  # group pushes: the objects that leave with the pushed one
    distance: float = 0.0  # relocations: the object's travel d along u [m]


def _read_path(value: Any, what: str, out: list[str]) -> Optional[list[Point]]:
    if value is _MISSING:
        out.append(f"{what} is missing")
        return None
    if not isinstance(value, (list, tuple)):
        out.append(f"{what} is not an array")
        return None
    path = []
    for i, item in enumerate(value):
        point = _read_point(item, f"{what}[{i}]", out)
        if point is None:
            return None
        path.append(point)
    return path


def _read_common_fields(push: Any, prefix: str, out: list[str]) -> Optional[tuple]:
    """The fields every push has, in either version; None if any is missing
    or malformed."""
    corridor = _member(push, "corridor")
    fields = (
        _read_number(_member(push, "direction"), f"{prefix}: direction", out),
        _read_number(_member(push, "rotation"), f"{prefix}: rotation", out),
        _read_point(_member(push, "start"), f"{prefix}: start", out),
        _read_number(_member(corridor, "length"), f"{prefix}: corridor.length", out),
        _read_number(_member(corridor, "width"), f"{prefix}: corridor.width", out),
        _read_path(_member(push, "path"), f"{prefix}: path", out),
        _read_point(_member(push, "object_final"), f"{prefix}: object_final", out),
        _read_point(_member(push, "robot_final"), f"{prefix}: robot_final", out),
    )
    return None if any(value is None for value in fields) else fields


def _read_kind(push: Any, version: int, prefix: str, out: list[str]) -> Optional[str]:
    """The push's kind: every version 1 push is an out push, and the keys that
    version 2 added are unknown keys there. None when a version 2 push names
    no known kind."""
    if version == 1:
        for key in VERSION_2_KEYS:
            if _member(push, key) is not _MISSING:
                out.append(f"{prefix}: unknown key '{key}' in version 1")
        return OUT
    kind = _read_string(_member(push, "kind"), f"{prefix}: kind", out)
    if kind is None:
        return None
    if kind not in KINDS:
        out.append(f"{prefix}: unknown kind '{kind}'")
        return None
    return kind


def _read_carried(value: Any, prefix: str, out: list[str]) -> Optional[tuple[str, ...]]:
    """A group push's `carried`: a non-empty array of distinct ids."""
    what = f"{prefix}: carried"
    if value is _MISSING:
        out.append(f"{what} is missing")
        return None
    if not isinstance(value, (list, tuple)):
        out.append(f"{what} is not an array")
        return None
    if not value:
        out.append(f"{what} is empty")
        return None
    ids: list[str] = []
    for k, item in enumerate(value):
        object_id = _read_string(item, f"{what}[{k}]", out)
        if object_id is None:
            return None
        if object_id in ids:
            out.append(f"{what} lists {object_id} twice")
            return None
        ids.append(object_id)
    return tuple(ids)


def _read_distance(value: Any, prefix: str, out: list[str]) -> Optional[float]:
    """A relocation's `distance` d: finite and positive [m]."""
    d = _read_number(value, f"{prefix}: distance", out)
    if d is not None and d <= 0.0:
        out.append(f"{prefix}: distance {_number_text(d)} m is not positive")
        return None
    return d


def _read_kind_fields(push: Any, kind: str, prefix: str, out: list[str]) -> Optional[dict]:
    """The fields of `kind`, `carried` and `distance`, reporting either on a
    push of another kind. None when one that the kind needs is missing or
    malformed."""
    carried, travel = _member(push, "carried"), _member(push, "distance")
    fields: dict = {}
    readable = True
    if kind == GROUP:
        fields["carried"] = _read_carried(carried, prefix, out)
        readable = readable and fields["carried"] is not None
    elif carried is not _MISSING:
        out.append(f"{prefix}: carried is only for group pushes, not '{kind}'")
    if kind == RELOCATE:
        fields["distance"] = _read_distance(travel, prefix, out)
        readable = readable and fields["distance"] is not None
    elif travel is not _MISSING:
        out.append(f"{prefix}: distance is only for relocate pushes, not '{kind}'")
    return fields if readable else None


def _read_push(push: Any, version: int, kind: Optional[str], prefix: str, out: list[str]) -> Optional[_PushRecord]:
    """Reads every field of `push`, of kind `kind` (None when unknown) in a
    plan of format `version`; None if any is missing or malformed."""
    common = _read_common_fields(push, prefix, out)
    if kind is None:
        return None
    # Version 1 has reported the keys of version 2 as unknown already.
    extra = {} if version == 1 else _read_kind_fields(push, kind, prefix, out)
    if common is None or extra is None:
        return None
    return _PushRecord(*common, kind=kind, **extra)


# ---------------------------------------------------------------- the checks of one push


@dataclass
class _PushContext:
    """What one push is checked against: the scenario, the pushed object, and
    the other objects still on the territory."""

    scenario: _Scenario
    obj: _Object
    others: list[_Object]  # remaining objects but the pushed one
    prefix: str  # "push i (id)"
    carried: list[_Object] = field(default_factory=list)  # group pushes: those of `others` that leave with it


def _corridor_width(ctx: _PushContext) -> float:
    """The corridor's width w = max(2 r, 2 R_MR) [m]."""
    return max(2.0 * ctx.obj.radius, 2.0 * ctx.scenario.maneuver_radius)


def _check_corridor_width(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """The corridor's stated width, the same for every kind."""
    width = _corridor_width(ctx)
    if abs(push.corridor_width - width) > WIDTH_TOLERANCE:
        out.append(
            f"{ctx.prefix}: corridor width {_number_text(push.corridor_width)} m, "
            f"expected max(2r, 2R_MR) = {_number_text(width)} m"
        )


def _check_corridor_clear(
    ctx: _PushContext, push: _PushRecord, length: float, obstacles: list[_Object], out: list[str]
) -> None:
    """Condition 1 proper: the corridor rectangle, `length` from the centre
    along the push, meets none of `obstacles`."""
    u = _heading_vector(push.direction)
    half_width = 0.5 * _corridor_width(ctx)
    for other in obstacles:
        gap = _distance_to_corridor(other.position, ctx.obj.position, u, length, half_width) - other.radius
        if gap < -CONTACT_TOLERANCE:
            out.append(f"{ctx.prefix}: corridor meets {other.id}: gap {_number_text(gap)} m")


def _check_corridor_out(ctx: _PushContext, push: _PushRecord, obstacles: list[_Object], out: list[str]) -> None:
    """Condition 1 of a push out, and the corridor's stated size: it runs to
    the boundary and meets none of `obstacles`."""
    length = ctx.scenario.territory.exit_distance(ctx.obj.position, _heading_vector(push.direction))
    _check_corridor_width(ctx, push, out)
    if abs(push.corridor_length - length) > LENGTH_TOLERANCE:
        out.append(
            f"{ctx.prefix}: corridor length {_number_text(push.corridor_length)} m, "
            f"expected {_number_text(length)} m to the boundary"
        )
    _check_corridor_clear(ctx, push, length, obstacles, out)


def _check_rotation(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """`rotation` against the minimal corridor."""
    territory = ctx.scenario.territory
    c = ctx.obj.position
    if abs(push.rotation) > math.pi + ANGLE_TOLERANCE:
        out.append(f"{ctx.prefix}: rotation {_number_text(push.rotation)} rad is outside [-pi, pi]")
    minimal = -territory.signed_distance(c)
    unrotated = territory.exit_distance(c, _heading_vector(push.direction - push.rotation))
    if abs(unrotated - minimal) > LENGTH_TOLERANCE:
        out.append(
            f"{ctx.prefix}: direction - rotation leads {_number_text(unrotated)} m to the boundary, "
            f"the minimal corridor {_number_text(minimal)} m"
        )
        return
    nearest = territory.nearest_boundary_heading(c)
    if nearest is not None:
        expected = _wrap_angle(push.direction - nearest)
        if abs(_wrap_angle(push.rotation - expected)) > ANGLE_TOLERANCE:
            out.append(
                f"{ctx.prefix}: rotation {_number_text(push.rotation)} rad, "
                f"expected {_number_text(expected)} rad from the minimal corridor"
            )


def _check_start_place(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """Condition 2, and the start place's position."""
    obj = ctx.obj
    r_mr = ctx.scenario.maneuver_radius
    expected = _sub(obj.position, _scale(obj.radius + r_mr, _heading_vector(push.direction)))
    offset = _distance(push.start, expected)
    if offset > START_TOLERANCE:
        out.append(
            f"{ctx.prefix}: start {_point_text(push.start)} is {_number_text(offset)} m "
            f"from c - u(r + R_MR) = {_point_text(expected)}"
        )
    margin = -ctx.scenario.territory.signed_distance(push.start) - r_mr
    if margin < -CONTACT_TOLERANCE:
        out.append(f"{ctx.prefix}: F_MR at start leaves the territory: margin {_number_text(margin)} m")
    for other in ctx.others:
        gap = _distance(push.start, other.position) - (other.radius + r_mr)
        if gap < -CONTACT_TOLERANCE:
            out.append(f"{ctx.prefix}: F_MR at start meets {other.id}: gap {_number_text(gap)} m")


def _check_path(ctx: _PushContext, push: _PushRecord, robot: Optional[Point], out: list[str]) -> None:
    """Condition 3. `robot` is the robot's position before the push, if known."""
    path = push.path
    if len(path) < 2:
        out.append(f"{ctx.prefix}: path has {len(path)} points, expected at least 2")
    if not path:
        return
    if robot is not None and _distance(path[0], robot) > ENDPOINT_TOLERANCE:
        out.append(
            f"{ctx.prefix}: path starts at {_point_text(path[0])}, not at the robot position {_point_text(robot)}"
        )
    if _distance(path[-1], push.start) > ENDPOINT_TOLERANCE:
        out.append(f"{ctx.prefix}: path ends at {_point_text(path[-1])}, not at start {_point_text(push.start)}")
    rho = ctx.scenario.robot_circumradius
    # The territory is convex, so a swept disc stays inside when its end discs do.
    for k, point in enumerate(path):
        margin = -ctx.scenario.territory.signed_distance(point) - rho
        if margin < -CONTACT_TOLERANCE:
            out.append(
                f"{ctx.prefix}: path point {k} {_point_text(point)} leaves the territory: "
                f"margin {_number_text(margin)} m"
            )
    obstacles = [*ctx.others, ctx.obj]
    for k in range(len(path) - 1):
        for obstacle in obstacles:
            gap = _distance_to_segment(obstacle.position, path[k], path[k + 1]) - (obstacle.radius + rho)
            if gap < -CONTACT_TOLERANCE:
                out.append(f"{ctx.prefix}: path segment {k} meets {obstacle.id}: gap {_number_text(gap)} m")


def _along_axis(p: Point, c: Point, u: Point) -> float:
    """Coordinate of `p` along the axis through `c` with unit direction `u`:
    positive ahead of `c` [m]."""
    return _dot(_sub(p, c), u)


def _axis_offset(p: Point, c: Point, u: Point) -> float:
    """Distance of `p` from the corridor axis through `c` along `u` [m]."""
    return abs(_dot(_sub(p, c), _left_normal(u)))


def _check_on_axis(ctx: _PushContext, push: _PushRecord, what: str, point: Point, out: list[str]) -> None:
    """`point`, a final position named `what`, lies on the corridor axis."""
    offset = _axis_offset(point, ctx.obj.position, _heading_vector(push.direction))
    if offset > AXIS_TOLERANCE:
        out.append(f"{ctx.prefix}: {what} {_point_text(point)} is off the axis by {_number_text(offset)} m")


def _check_object_final(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """The pushed object's final position, out of the territory."""
    obj = ctx.obj
    final = push.object_final
    _check_on_axis(ctx, push, "object_final", final, out)
    if _along_axis(final, obj.position, _heading_vector(push.direction)) <= 0.0:
        out.append(f"{ctx.prefix}: object_final {_point_text(final)} is not ahead of the object along the push")
    gap = ctx.scenario.territory.signed_distance(final) - obj.radius
    if gap < -CONTACT_TOLERANCE:
        out.append(
            f"{ctx.prefix}: object_final {_point_text(final)} is not fully outside the territory: "
            f"gap {_number_text(gap)} m"
        )


def _check_robot_final(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """The robot's final position after a push out."""
    final = push.robot_final
    _check_on_axis(ctx, push, "robot_final", final, out)
    depth = ctx.scenario.territory.signed_distance(final)
    margin = -depth - ctx.scenario.robot_circumradius
    if depth > CONTACT_TOLERANCE:
        out.append(
            f"{ctx.prefix}: robot_final centre {_point_text(final)} is outside the territory by {_number_text(depth)} m"
        )
    elif margin < -CONTACT_TOLERANCE:
        out.append(
            f"{ctx.prefix}: robot_final {_point_text(final)}: robot circle leaves the territory: "
            f"margin {_number_text(margin)} m"
        )


def _check_push_out(
    ctx: _PushContext, push: _PushRecord, robot: Optional[Point], corridor_obstacles: list[_Object], out: list[str]
) -> None:
    """What an out push and a group push share: Conditions 1-3, with the
    corridor clear of `corridor_obstacles`, and the final positions."""
    _check_corridor_out(ctx, push, corridor_obstacles, out)
    _check_rotation(ctx, push, out)
    _check_start_place(ctx, push, out)
    _check_path(ctx, push, robot, out)
    _check_object_final(ctx, push, out)
    _check_robot_final(ctx, push, out)


# ---------------------------------------------------------------- group pushes


def _check_carried_in_band(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """Each carried object lies ahead of the pushed one, its whole disc within
    the robot's front band: at most R_MR - r_j from the axis."""
    c = ctx.obj.position
    u = _heading_vector(push.direction)
    for carried in ctx.carried:
        ahead = _along_axis(carried.position, c, u)
        if ahead <= 0.0:
            out.append(
                f"{ctx.prefix}: carried {carried.id} is not ahead of the pushed object: along {_number_text(ahead)} m"
            )
        lateral = _axis_offset(carried.position, c, u)
        band = ctx.scenario.maneuver_radius - carried.radius
        if lateral > band + CONTACT_TOLERANCE:
            out.append(
                f"{ctx.prefix}: carried {carried.id} is outside the front band: "
                f"lateral {_number_text(lateral)} m > R_MR - r = {_number_text(band)} m"
            )


def _check_carried_final(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """Each carried object's final centre under the bulldozer model: the
    robot's flat front face ends D - r ahead of c (D the pushed object's
    travel), and moves every carried object whose rear is behind it until its
    rear is at the face. That disc must lie fully outside the territory."""
    c = ctx.obj.position
    u = _heading_vector(push.direction)
    face = _distance(push.object_final, c) - ctx.obj.radius
    for carried in ctx.carried:
        rear = _along_axis(carried.position, c, u) - carried.radius
        final = _add(carried.position, _scale(max(0.0, face - rear), u))
        gap = ctx.scenario.territory.signed_distance(final) - carried.radius
        if gap < -CONTACT_TOLERANCE:
            out.append(
                f"{ctx.prefix}: carried {carried.id} ends at {_point_text(final)}, "
                f"not fully outside the territory: gap {_number_text(gap)} m"
            )


def _check_group_push(ctx: _PushContext, push: _PushRecord, robot: Optional[Point], out: list[str]) -> None:
    """A group push: an out push whose corridor may hold the carried objects,
    which must sit in the front band and end outside too."""
    carried_ids = {o.id for o in ctx.carried}
    uncarried = [o for o in ctx.others if o.id not in carried_ids]
    _check_carried_in_band(ctx, push, out)
    _check_push_out(ctx, push, robot, uncarried, out)
    _check_carried_final(ctx, push, out)


# ---------------------------------------------------------------- relocations


def _check_relocation_corridor(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """A relocation's corridor: `length` is the distance d, and the rectangle
    from c to c + d u meets no other remaining object."""
    _check_corridor_width(ctx, push, out)
    if abs(push.corridor_length - push.distance) > LENGTH_TOLERANCE:
        out.append(
            f"{ctx.prefix}: corridor length {_number_text(push.corridor_length)} m, "
            f"expected the distance {_number_text(push.distance)} m"
        )
    _check_corridor_clear(ctx, push, push.distance, ctx.others, out)


def _check_relocation_final(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """The relocated object's final place: c + d u, its disc inside the
    territory and clear of the other objects."""
    obj = ctx.obj
    final = push.object_final
    expected = _add(obj.position, _scale(push.distance, _heading_vector(push.direction)))
    offset = _distance(final, expected)
    if offset > LENGTH_TOLERANCE:
        out.append(
            f"{ctx.prefix}: object_final {_point_text(final)} is {_number_text(offset)} m "
            f"from c + d u = {_point_text(expected)}"
        )
    margin = -ctx.scenario.territory.signed_distance(final) - obj.radius
    if margin < -CONTACT_TOLERANCE:
        out.append(f"{ctx.prefix}: relocation final disc leaves the territory: margin {_number_text(margin)} m")
    for other in ctx.others:
        gap = _distance(final, other.position) - (other.radius + obj.radius)
        if gap < -CONTACT_TOLERANCE:
            out.append(f"{ctx.prefix}: relocation final disc meets {other.id}: gap {_number_text(gap)} m")


def _check_relocation_robot_final(ctx: _PushContext, push: _PushRecord, out: list[str]) -> None:
    """The robot after a relocation: on the axis, behind the object, and free
    to manoeuvre there (F_MR inside)."""
    final = push.robot_final
    _check_on_axis(ctx, push, "robot_final", final, out)
    if _along_axis(final, push.object_final, _heading_vector(push.direction)) >= 0.0:
        out.append(f"{ctx.prefix}: robot_final {_point_text(final)} is not behind object_final along the push")
    margin = -ctx.scenario.territory.signed_distance(final) - ctx.scenario.maneuver_radius
    if margin < -CONTACT_TOLERANCE:
        out.append(f"{ctx.prefix}: F_MR at robot_final leaves the territory: margin {_number_text(margin)} m")


def _check_relocation(ctx: _PushContext, push: _PushRecord, robot: Optional[Point], out: list[str]) -> None:
    """A relocation: the object moves d along u and stays inside."""
    _check_relocation_corridor(ctx, push, out)
    _check_rotation(ctx, push, out)
    _check_start_place(ctx, push, out)
    _check_path(ctx, push, robot, out)
    _check_relocation_final(ctx, push, out)
    _check_relocation_robot_final(ctx, push, out)


# ---------------------------------------------------------------- the replay


@dataclass
class _Replay:
    """The state the pushes change."""

    remaining: list[_Object]  # objects still on the territory, in file order, where they are now
    robot: Optional[Point]  # robot position; unknown after a malformed push
    removed: set[str] = field(default_factory=set)  # ids pushed out so far


def _find_object(objects: list[_Object], object_id: str) -> Optional[_Object]:
    return next((o for o in objects if o.id == object_id), None)


def _find_carried(
    push: _PushRecord, pushed_id: Optional[str], replay: _Replay, prefix: str, out: list[str]
) -> list[_Object]:
    """The objects that a group push carries, among those still on the territory."""
    carried = []
    for object_id in push.carried:
        obj = _find_object(replay.remaining, object_id)
        if object_id == pushed_id:
            out.append(f"{prefix}: carried lists the pushed object itself")
        elif obj is None:
            known = "object was already pushed out" if object_id in replay.removed else "unknown object"
            out.append(f"{prefix}: carried {object_id}: {known}")
        else:
            carried.append(obj)
    return carried


def _check_push(
    scenario: _Scenario,
    obj: _Object,
    carried: list[_Object],
    push: _PushRecord,
    replay: _Replay,
    prefix: str,
    out: list[str],
) -> None:
    """Checks `push`, readable, of the object `obj`, still on the territory."""
    # The territory is closed: a centre on the line itself may be pushed.
    if scenario.territory.signed_distance(obj.position) > 1e-9:
        out.append(f"{prefix}: object centre {_point_text(obj.position)} is not inside the territory")
        return
    ctx = _PushContext(scenario, obj, [o for o in replay.remaining if o is not obj], prefix, carried)
    if push.kind == GROUP:
        _check_group_push(ctx, push, replay.robot, out)
    elif push.kind == RELOCATE:
        _check_relocation(ctx, push, replay.robot, out)
    else:
        _check_push_out(ctx, push, replay.robot, ctx.others, out)


def _replay_push(
    scenario: _Scenario, version: int, push_json: Any, index: int, replay: _Replay, out: list[str]
) -> None:
    """Checks pushes[index] of a plan of format `version` and applies it to
    `replay`: a relocation moves its object, any other push takes its object
    (and a group push the carried ones) off the territory."""
    prefix = f"push {index}"
    object_id = _read_string(_member(push_json, "object"), f"{prefix}: object", out)
    if object_id is not None:
        prefix += f" ({object_id})"
    kind = _read_kind(push_json, version, prefix, out)
    push = _read_push(push_json, version, kind, prefix, out)
    obj = _find_object(replay.remaining, object_id) if object_id is not None else None
    if object_id is not None and obj is None:
        known = "object was already pushed out" if object_id in replay.removed else "unknown object"
        out.append(f"{prefix}: {known}")
    leaving: set[str] = set()
    if push is not None:
        carried = _find_carried(push, object_id, replay, prefix, out)
        if obj is not None:
            _check_push(scenario, obj, carried, push, replay, prefix, out)
        leaving.update(o.id for o in carried)
    if obj is not None:
        if kind != RELOCATE:
            leaving.add(obj.id)
        elif push is not None:
            moved = replace(obj, position=push.object_final)
            replay.remaining = [moved if o is obj else o for o in replay.remaining]
    replay.removed.update(leaving)
    replay.remaining = [o for o in replay.remaining if o.id not in leaving]
    replay.robot = push.robot_final if push is not None else None


def _check_ending(plan: Any, outcome: Optional[str], replay: _Replay, scenario: _Scenario, out: list[str]) -> None:
    """`outcome` and `remaining` against the objects left after the replay."""
    if outcome == "cleared" and replay.remaining:
        ids = ", ".join(o.id for o in replay.remaining)
        out.append(f"plan: outcome 'cleared' but {len(replay.remaining)} objects remain: {ids}")
    if outcome is not None and outcome != "cleared" and not replay.remaining:
        out.append(f"plan: outcome '{outcome}' but no objects remain")
    remaining = _member(plan, "remaining")
    if not isinstance(remaining, (list, tuple)):
        out.append("plan: remaining is not an array")
        return
    listed: set[str] = set()
    for k, entry in enumerate(remaining):
        prefix = f"remaining {k}"
        object_id = _read_string(_member(entry, "object"), f"{prefix}: object", out)
        if object_id is not None:
            prefix += f" ({object_id})"
        reason = _read_string(_member(entry, "reason"), f"{prefix}: reason", out)
        cancelled_reason = reason == "not_examined" and outcome == "cancelled"
        if reason is not None and reason not in REASONS and not cancelled_reason:
            out.append(f"{prefix}: unknown reason '{reason}'")
        if object_id is None:
            continue
        if object_id in listed:
            out.append(f"{prefix}: listed twice")
        elif _find_object(replay.remaining, object_id) is None:
            known = _find_object(scenario.objects, object_id) is not None
            out.append(f"{prefix}: {'object was pushed out' if known else 'unknown object'}")
        listed.add(object_id)
    for obj in replay.remaining:
        if obj.id not in listed:
            out.append(f"plan: {obj.id} remains on the territory but is not in remaining")


def _version_text(version: Any) -> str:
    """`version` as the C++ checker writes it (JSON text)."""
    if version is _MISSING:
        return "missing"
    if isinstance(version, bool):
        return "true" if version else "false"
    if isinstance(version, str):
        return f'"{version}"'
    return "null" if version is None else str(version)


@dataclass(frozen=True)
class _Header:
    """What the header says: the outcome, if readable, and the format version
    the pushes are read by (1 when the version is not a known one)."""

    outcome: Optional[str] = None
    version: int = 1


def _check_header(plan: Any, out: list[str]) -> _Header:
    """Format, version 1 or 2, and the names of algorithm and outcome
    ("extended" is an algorithm of version 2 only)."""
    if not isinstance(plan, dict):
        out.append("plan: not a JSON object")
        return _Header()
    fmt = _read_string(_member(plan, "format"), "plan: format", out)
    if fmt is not None and fmt != "terraclean-plan":
        out.append(f"plan: format is '{fmt}', expected 'terraclean-plan'")
    version = _member(plan, "version")
    known_version = isinstance(version, int) and not isinstance(version, bool) and version in VERSIONS
    if not known_version:
        out.append(f"plan: version is {_version_text(version)}, expected 1 or 2")
    read_as = version if known_version else 1
    algorithm = _read_string(_member(plan, "algorithm"), "plan: algorithm", out)
    if algorithm is not None and algorithm not in ALGORITHMS and not (algorithm == "extended" and read_as == 2):
        out.append(f"plan: unknown algorithm '{algorithm}'")
    outcome = _read_string(_member(plan, "outcome"), "plan: outcome", out)
    if outcome is not None and outcome not in OUTCOMES:
        out.append(f"plan: unknown outcome '{outcome}'")
        outcome = None
    stats = _member(plan, "stats")
    if stats is not _MISSING:
        _check_all_finite(stats, "plan: stats", out)
    return _Header(outcome, read_as)


def check_plan(scenario: dict, plan: dict) -> list[str]:
    """Checks `plan` (format "terraclean-plan", version 1 or 2) against
    `scenario` (format "terraclean-scenario", every key present).

    Returns one human-readable message per violation, naming the push by its
    index in `pushes` (from 0) and its object id, and the numbers involved,
    e.g. "push 2 (can4): corridor meets can7: gap -0.0031 m". An empty list
    means the plan is valid. Malformed input is reported, never raised.

    The module docstring lists what is checked.
    """
    out: list[str] = []
    model = _read_scenario(scenario, out)
    header = _check_header(plan, out)
    if model is None:
        return out
    replay = _Replay(list(model.objects), model.robot_position)
    pushes = _member(plan, "pushes")
    if not isinstance(pushes, (list, tuple)):
        out.append("plan: pushes is not an array")
        return out
    for index, push in enumerate(pushes):
        _replay_push(model, header.version, push, index, replay, out)
    _check_ending(plan, header.outcome, replay, model, out)
    return out
