"""Scripted baselines: what a robot with no model of the task does.

- ``RandomMacro`` (macro mode): a uniformly random action among those the
  action mask allows.
- ``Sweep`` (velocity mode): a lawnmower (boustrophedon) pass over the
  territory that bulldozes everything ahead of it.
- ``Star`` (velocity mode): the "star" of can-clearing contests: out from
  the centre along evenly spaced rays, past the line, and back.

``Sweep`` and ``Star`` read only the vector observation (the robot's pose
and the territory descriptor; of the objects only their radii, to decide how
far past the line to drive) and the robot's fixed geometry and speed limits
from ``env.unwrapped.scenario``. They work in the observation's normalised
frame: lengths relative to the territory's bounding-box centre, divided by S,
half its larger side; written "[S]" in the comments below. Besides, they read
two pieces of bookkeeping, no state of the world: the env's control period
(for their time budgets) and its reset counter (``env.unwrapped.episodes``),
so that they start a new plan on a new episode even when ``reset`` was not
called. All three are deterministic given ``reset(seed)`` and the env's seed.

>>> import gymnasium, terraclean
>>> env = gymnasium.make("terraclean/TerritoryCleaning-v0", scenario="kegelring")
>>> policy = terraclean.policies.make("star", env)
>>> observation, info = env.reset(seed=0)
>>> policy.reset(seed=0)
>>> action = policy.act(observation, info)
>>> env.action_space.contains(action)
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Iterator

import gymnasium
import numpy as np

from terraclean.envs import TerritoryCleaningEnv
from terraclean.policies.registry import register

__all__ = ["RandomMacro", "Sweep", "Star"]


def _unwrap(env: gymnasium.Env, policy: str, action_mode: str) -> TerritoryCleaningEnv:
    unwrapped = env.unwrapped
    if not isinstance(unwrapped, TerritoryCleaningEnv):
        raise TypeError(f"{policy} needs a terraclean TerritoryCleaningEnv, got {type(unwrapped).__name__}")
    if unwrapped.action_mode != action_mode:
        raise ValueError(f"{policy} needs a {action_mode} env, got a {unwrapped.action_mode} env")
    return unwrapped


class RandomMacro:
    """Macro mode: a uniformly random action among those the mask allows.

    Each ``act`` reads ``env.unwrapped.action_masks()`` (the one piece of the
    env's state it reads) and draws one of the allowed actions with
    ``np.random.default_rng``. ``reset(seed)`` reseeds the generator;
    ``reset()`` / ``reset(None)`` keeps the current stream. Without any seed
    (constructor or reset), the stream is seeded from the operating system.

    Since every unmasked macro pushes an object out, it clears a territory
    whenever the mask keeps allowing pushes. Known weaknesses: it has no
    preference for short approaches, near objects or pushes that keep other
    objects' corridors open, so it spends more simulated time than the
    paper's model, and where the mask allows nothing that pushes (the
    fallback of every present object's actions) it picks blindly among
    failing macros, each of which waits one control period.
    """

    action_mode = "macro"

    def __init__(self, env: gymnasium.Env, seed: int | None = None):
        self._env = _unwrap(env, "RandomMacro", self.action_mode)
        self._rng = np.random.default_rng(seed)

    def reset(self, seed: int | None = None) -> None:
        if seed is not None:
            self._rng = np.random.default_rng(seed)

    def act(self, observation: Any, info: dict[str, Any] | None = None) -> np.int64:
        allowed = np.flatnonzero(self._env.action_masks())
        if allowed.size == 0:  # cannot happen while an object is present; wait with action 0
            return np.int64(0)
        return np.int64(allowed[self._rng.integers(allowed.size)])


@dataclass
class _Leg:
    """One straight leg to follow: from ``start`` (None: wherever the robot
    is when the leg begins) to ``end`` [S], driving forward or in reverse."""

    start: np.ndarray | None
    end: np.ndarray
    reverse: bool = False
    stop: bool = True  # slow down towards the end (False: drive through at speed)


def _wrap(angle: float) -> float:
    """The angle in (-pi, pi] [rad]."""
    return math.atan2(math.sin(angle), math.cos(angle))


class _LegFollower:
    """Shared machinery of Sweep and Star: a plan of straight legs, followed
    with pure pursuit on the observed pose; wheel speeds in [-1, 1].

    Subclasses define ``_plan()``, a generator of ``_Leg``s that may look at
    ``self._position`` and ``self._heading`` (the pose when the leg is asked
    for). A leg ends when the robot has passed its end (projected on the
    leg), or after a time budget (its length at the commanded speed, a turn
    and some slack), so that a robot held back by something never stalls
    the plan.
    """

    action_mode = "velocity"

    def __init__(
        self,
        env: gymnasium.Env,
        *,
        speed: float = 1.0,
        lookahead: float | None = None,
        heading_gain: float = 5.0,
        turn_in_place: float = 0.4,
        tolerance: float | None = None,
        backup: float | None = None,
        overshoot: float | None = None,
    ):
        """``speed``: forward speed as a fraction of max_speed; ``lookahead``
        [m]: pure-pursuit look-ahead (default: the robot's length);
        ``heading_gain`` [1/s]: turn rate per radian of heading error (less
        near the goal heading where the robot's angular acceleration could
        not stop it in time); ``turn_in_place`` [rad]: heading error above
        which the robot turns on the spot; ``tolerance`` [m]: how close
        counts as arrived (default: an eighth of the robot's length);
        ``backup`` [m]: how far to reverse after a push (default: two
        thirds of the robot's length); ``overshoot`` [m]: how far the
        robot's front goes past the boundary line at the end of a push
        (default: two of the largest object radius observed plus half the
        line width). The defaults are read when an episode begins, from its
        scenario's robot."""
        name = type(self).__name__
        self._env = _unwrap(env, name, self.action_mode)
        if self._env.observation != "vector":
            raise ValueError(f"{name} reads the vector observation; make the env with observation='vector'")
        if not 0.0 < speed <= 1.0:
            raise ValueError(f"speed must be in (0, 1], got {speed!r}")
        self._speed_fraction = float(speed)
        self._lookahead_m = lookahead
        self._heading_gain = float(heading_gain)
        self._turn_in_place = float(turn_in_place)
        self._tolerance_m = tolerance
        self._backup_m = backup
        self._overshoot_m = overshoot
        names = self._env.observation_names
        index = {name: i for i, name in enumerate(names)}
        self._pose_index = [index[n] for n in ("robot_x", "robot_y", "robot_cos", "robot_sin")]
        territory = ("territory_is_circle", "territory_half_width", "territory_half_height", "territory_line_width")
        self._territory_index = [index[n] for n in territory]
        slots = sorted(
            int(n[len("object") : -len("_present")]) for n in names if n.startswith("object") and n.endswith("_present")
        )
        self._radius_index = [index[f"object{k}_radius"] for k in slots]
        self._present_index = [index[f"object{k}_present"] for k in slots]
        self._dt = float(getattr(self._env._core, "control_period", 0.1))  # [s] per act
        self._episode = None
        self._begun = False

    # --- episode bookkeeping -------------------------------------------------

    def reset(self, seed: int | None = None) -> None:
        """Forget the current plan; the next act() plans afresh from its
        observation. (The policy draws nothing at random; ``seed`` is
        accepted for the common interface.)"""
        self._begun = False

    def _begin(self, observation: np.ndarray) -> None:
        scenario = self._env.scenario
        territory = scenario.territory
        if territory.is_circle:
            half = territory.radius  # [m]
        else:
            vertices = np.asarray(territory.vertices, dtype=float)
            half = 0.5 * float(np.max(vertices.max(axis=0) - vertices.min(axis=0)))  # [m]
        self._S = half  # [m] per observation unit
        robot = scenario.robot
        length, width = robot.footprint  # [m]
        self._length = length / half  # [S]
        self._width = width / half  # [S]
        self._max_speed = robot.max_speed  # [m/s]
        self._max_turn = robot.max_angular_speed  # [rad/s]
        self._wheel_base = robot.wheel_base  # [m]
        self._max_acceleration = robot.max_acceleration  # [m/s^2], per wheel
        # Angular acceleration the wheels allow [rad/s^2].
        self._max_turn_acceleration = 2.0 * robot.max_acceleration / robot.wheel_base
        # Distance [m] over which a stopping leg slows: twice the braking distance, at least 0.1 m.
        cruise = self._speed_fraction * robot.max_speed  # [m/s]
        self._slow_distance = max(0.1, cruise * cruise / robot.max_acceleration)
        self._lookahead = (length if self._lookahead_m is None else float(self._lookahead_m)) / half  # [S]
        self._tolerance = (length / 8.0 if self._tolerance_m is None else float(self._tolerance_m)) / half  # [S]
        self._backup = (2.0 * length / 3.0 if self._backup_m is None else float(self._backup_m)) / half  # [S]
        circle, half_width, half_height, line_width = (float(observation[i]) for i in self._territory_index)
        self._circle = circle > 0.5
        self._half_width = half_width  # [S]; 1 for a circle
        self._half_height = half_height  # [S]
        if self._overshoot_m is not None:
            self._overshoot = float(self._overshoot_m) / half  # [S]
        else:
            radii = [
                float(observation[r]) for r, p in zip(self._radius_index, self._present_index) if observation[p] > 0.5
            ]
            self._overshoot = 2.0 * max(radii, default=0.0) + 0.5 * line_width  # [S]
        self._update_pose(observation)
        self._plan_iterator: Iterator[_Leg] = self._plan()
        self._leg: _Leg | None = None
        self._begun = True
        self._episode = self._env.episodes

    def _update_pose(self, observation: np.ndarray) -> None:
        x, y, c, s = (float(observation[i]) for i in self._pose_index)
        self._position = np.array([x, y])  # [S]
        self._heading = math.atan2(s, c)  # [rad]

    def _plan(self) -> Iterator[_Leg]:
        raise NotImplementedError

    # --- following legs --------------------------------------------------------

    def _next_leg(self) -> None:
        while True:
            planned = next(self._plan_iterator)
            end = np.asarray(planned.end, dtype=float)
            if planned.start is None and np.linalg.norm(end - self._position) < self._tolerance:
                continue  # already there
            start = self._position.copy() if planned.start is None else np.asarray(planned.start, dtype=float)
            leg = _Leg(start, end, planned.reverse, planned.stop)
            length = float(np.linalg.norm(leg.end - leg.start))  # [S]
            # Time budget [s]: the length at the commanded speed, a half turn, and 3 s of slack.
            seconds = length * self._S / (self._speed_fraction * self._max_speed) + math.pi / self._max_turn + 3.0
            self._leg = leg
            self._leg_steps_left = int(math.ceil(seconds / self._dt))
            return

    def _leg_done(self) -> bool:
        leg = self._leg
        if self._leg_steps_left <= 0:
            return True
        to_end = leg.end - self._position
        if np.linalg.norm(to_end) < self._tolerance:
            return True
        direction = leg.end - leg.start
        length = float(np.linalg.norm(direction))
        if length < 1e-9:
            return False
        # Passed the end, measured along the leg.
        return float(np.dot(self._position - leg.start, direction / length)) >= length - self._tolerance

    def act(self, observation: Any, info: dict[str, Any] | None = None) -> np.ndarray:
        observation = np.asarray(observation)
        if not self._begun or self._episode != self._env.episodes:
            self._begin(observation)
        else:
            self._update_pose(observation)
        if self._leg is None or self._leg_done():
            self._next_leg()
        self._leg_steps_left -= 1
        return self._steer(self._leg)

    def _steer(self, leg: _Leg) -> np.ndarray:
        """Pure pursuit of the point ``lookahead`` ahead of the robot's
        projection on the leg's line; turns on the spot when far off."""
        direction = leg.end - leg.start
        length = float(np.linalg.norm(direction))
        if length < 1e-9:
            target = leg.end
            remaining = float(np.linalg.norm(leg.end - self._position))  # [S]
        else:
            unit = direction / length
            along = float(np.dot(self._position - leg.start, unit))  # [S]
            remaining = length - along
            # The look-ahead point runs on along the leg's line past its end.
            target = leg.start + unit * (max(along, 0.0) + self._lookahead)
        heading = self._heading + (math.pi if leg.reverse else 0.0)  # the leading end [rad]
        offset = target - self._position
        error = _wrap(math.atan2(offset[1], offset[0]) - heading)  # [rad]
        # Proportional, but never faster than the robot could brake to zero
        # within half the remaining error.
        braking = math.sqrt(self._max_turn_acceleration * abs(error))  # [rad/s]
        turn = math.copysign(min(self._heading_gain * abs(error), braking, self._max_turn), error)  # [rad/s]
        if abs(error) > self._turn_in_place:
            speed = 0.0
        else:
            speed = self._speed_fraction * self._max_speed * math.cos(error)  # [m/s]
            if leg.stop:
                # Slow over the last stretch, to 30 % of the speed.
                speed *= min(1.0, max(0.3, remaining * self._S / self._slow_distance))
        if leg.reverse:
            speed = -speed
        left = speed - 0.5 * turn * self._wheel_base  # [m/s]
        right = speed + 0.5 * turn * self._wheel_base  # [m/s]
        scale = max(1.0, abs(left) / self._max_speed, abs(right) / self._max_speed)  # keep the curvature
        wheels = np.array([left, right]) / (self._max_speed * scale)
        return np.clip(wheels, -1.0, 1.0).astype(np.float32)

    # --- geometry of the territory descriptor ---------------------------------

    def _half_chord(self, across: float, axis: int, margin: float) -> float:
        """Half the length [S] of the line at ``across`` [S] parallel to axis
        ``axis`` (0: x, 1: y) inside the territory grown by ``margin`` [S]
        (a circle: its chord; a polygon: its bounding box's)."""
        if self._circle:
            radius = 1.0 + margin
            return math.sqrt(max(radius * radius - across * across, 0.0))
        return (self._half_width if axis == 0 else self._half_height) + margin

    def _ray_length(self, angle: float, margin: float) -> float:
        """Distance [S] from the centre along ``angle`` [rad] to the boundary
        of the territory grown by ``margin`` [S] (a polygon: its bounding
        box's)."""
        if self._circle:
            return 1.0 + margin
        c, s = abs(math.cos(angle)), abs(math.sin(angle))
        limits = []
        if c > 1e-9:
            limits.append((self._half_width + margin) / c)
        if s > 1e-9:
            limits.append((self._half_height + margin) / s)
        return min(limits)


class Sweep(_LegFollower):
    """Velocity mode: a lawnmower (boustrophedon) sweep that bulldozes
    everything ahead of it; what a robot with no planning does.

    Lanes run parallel to one axis of the territory's bounding box (first
    the longer one), about one robot width apart, each the chord of the
    territory at that lane (a circle's chord; for a polygon, the bounding
    box's, which is all the observation describes). The robot drives each
    lane from one side to the other, starting with its front on the line
    and ending with its front ``overshoot`` past it, so that what it pushed
    leaves; it then backs up ``backup`` and turns onto the next lane, which
    it drives the other way. The first lane is the one whose start is
    nearest the robot. When all lanes are done, it sweeps again across the
    other axis, and so on, alternating, until the episode ends.

    Steering: pure pursuit on the observed pose (``_LegFollower``), turning
    on the spot when the heading is more than ``turn_in_place`` off.

    Known weaknesses: objects slide off the robot's flat front to the side
    and are left on a lane already swept (the crossing pass catches some);
    objects near the centre ride along most of a lane; the robot's rear can
    push objects back in while it reverses and turns; for a polygon it
    sweeps its whole bounding box, wasting time outside the territory; it
    never looks at where the objects are, so it spends time on empty lanes.
    """

    def __init__(self, env: gymnasium.Env, *, lane_spacing: float | None = None, **kwargs: Any):
        """``lane_spacing`` [m]: distance between lanes (default: the
        robot's width); other keywords as ``_LegFollower``'s."""
        super().__init__(env, **kwargs)
        self._lane_spacing_m = lane_spacing

    def _lanes(self, axis: int) -> list[tuple[np.ndarray, np.ndarray]]:
        """(start, end) [S] of each lane parallel to ``axis``, in driving
        order, starting at the corner nearest the robot."""
        half_across = 1.0 if self._circle else (self._half_height if axis == 0 else self._half_width)  # [S]
        spacing = self._width if self._lane_spacing_m is None else self._lane_spacing_m / self._S  # [S]
        count = max(1, math.ceil(2.0 * half_across / spacing - 1e-9))
        step = 2.0 * half_across / count  # [S]
        across = [-half_across + step * (i + 0.5) for i in range(count)]
        front = 0.5 * self._length  # robot centre to front [S]

        def point(along: float, at: float) -> np.ndarray:
            return np.array([along, at] if axis == 0 else [at, along])

        candidates = []
        for order in (across, across[::-1]):
            for first_direction in (1.0, -1.0):
                lanes = []
                for i, at in enumerate(order):
                    direction = first_direction if i % 2 == 0 else -first_direction
                    # Start: front on the line; end: front `overshoot` past it.
                    start = -direction * (self._half_chord(at, axis, 0.0) + front)
                    end = direction * (self._half_chord(at, axis, self._overshoot) - front)
                    lanes.append((point(start, at), point(end, at)))
                candidates.append(lanes)
        distances = [float(np.linalg.norm(lanes[0][0] - self._position)) for lanes in candidates]
        return candidates[int(np.argmin(distances))]

    def _plan(self) -> Iterator[_Leg]:
        longer = 0 if self._circle or self._half_width >= self._half_height else 1
        sweep = 0
        while True:
            axis = longer if sweep % 2 == 0 else 1 - longer
            for start, end in self._lanes(axis):
                unit = (end - start) / max(float(np.linalg.norm(end - start)), 1e-9)
                yield _Leg(None, start)  # to the lane's start
                yield _Leg(start, end, stop=False)  # the lane, through the line
                yield _Leg(None, end - unit * self._backup, reverse=True)  # back off
            sweep += 1


class Star(_LegFollower):
    """Velocity mode: the "star" strategy of can-clearing contests.

    From the centre of the territory's bounding box, the robot drives out
    along a ray until its front is ``overshoot`` past the boundary line
    (for a polygon, its bounding box's), reverses to the centre, turns to
    the next ray and repeats: ``rays`` rays at evenly spaced angles, the
    first along the robot's heading when the episode starts, counter-
    clockwise. Each later round turns the rays by half a spacing, to cover
    the gaps between the last round's.

    Known weaknesses: rays diverge, so near the line their gaps are wider
    than the robot (with 16 rays on the 1 m Kegelring, 0.2 m apart at the
    line against a 0.13 m robot) and objects there may be missed until the
    next round; objects slide off the front of the robot sideways into the
    gaps; reversing to the centre pushes objects behind the robot back
    inwards; and it never looks at where the objects are.
    """

    def __init__(self, env: gymnasium.Env, *, rays: int = 16, **kwargs: Any):
        """``rays``: rays per round; other keywords as ``_LegFollower``'s."""
        if int(rays) < 1:
            raise ValueError(f"rays must be at least 1, got {rays!r}")
        super().__init__(env, **kwargs)
        self._rays = int(rays)

    def _plan(self) -> Iterator[_Leg]:
        centre = np.zeros(2)  # [S]: the bounding box's centre
        first = self._heading  # [rad]
        spacing = 2.0 * math.pi / self._rays  # [rad]
        front = 0.5 * self._length  # robot centre to front [S]
        round_ = 0
        while True:
            offset = 0.5 * spacing if round_ % 2 else 0.0
            for k in range(self._rays):
                angle = first + offset + k * spacing
                reach = self._ray_length(angle, self._overshoot) - front  # robot centre's reach [S]
                end = centre + reach * np.array([math.cos(angle), math.sin(angle)])
                yield _Leg(None, centre)  # to the centre (no leg when there already)
                yield _Leg(centre, end, stop=False)  # out through the line
                yield _Leg(None, centre, reverse=True)  # back to the centre
            round_ += 1


register(
    "random",
    "macro",
    lambda env, arg: RandomMacro(env),
    "uniformly random unmasked macro action (seeded by reset(seed))",
)
register(
    "sweep",
    "velocity",
    lambda env, arg: Sweep(env),
    "lawnmower sweep of the territory, lanes a robot width apart, through the line at each end",
)
register(
    "star",
    "velocity",
    lambda env, arg: Star(env),
    "star of 16 rays from the centre, out past the line and back",
)
