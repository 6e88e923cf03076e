"""The independent plan checker (tests/python/plan_checker.py) on hand-built
scenarios and plans whose numbers are worked out by hand.

Common setup: the robot has R_MR = 0.11 m and a 0.15 m x 0.13 m footprint, so
its circumscribed radius is rho = 0.099247 m; an object of radius r has its
start place r + R_MR behind its centre, and ends fully outside once its centre
is r beyond the boundary. The scenarios and plans of format version 2 are the
same as in tests/cpp/test_planning_checker.cpp, with the same messages.
"""

from __future__ import annotations

import copy
import math

import pytest
from plan_checker import check_plan

PI = math.pi


def robot_at(x: float, y: float) -> dict:
    return {
        "pose": [x, y, 0.0],
        "maneuver_radius": 0.11,
        "footprint": {"length": 0.15, "width": 0.13},
        "max_speed": 0.35,
        "max_angular_speed": 4.0,
        "max_acceleration": 1.5,
        "wheel_base": 0.12,
        "mass": 0.8,
        "marker_size": 0.06,
    }


def obj(object_id: str, x: float, y: float, radius: float) -> dict:
    return {"id": object_id, "position": [x, y], "radius": radius, "shape": "circle", "mass": 0.05}


def scenario_with(territory: dict, objects: list, robot: dict) -> dict:
    return {
        "format": "terraclean-scenario",
        "version": 1,
        "name": "checker-test",
        "territory": territory,
        "line_width": 0.05,
        "robot": robot,
        "objects": objects,
        "physics": {"floor_friction": 0.35, "object_friction": 0.5, "time_step": 0.0166667},
        "time_limit": 120.0,
    }


def circle_scenario(objects: list, robot: dict | None = None) -> dict:
    """The disc of radius 0.5 m about the origin."""
    territory = {"circle": {"center": [0.0, 0.0], "radius": 0.5}}
    return scenario_with(territory, objects, robot or robot_at(0.0, 0.0))


def square_scenario(objects: list, clockwise: bool = True, robot: dict | None = None) -> dict:
    """The square [-0.5, 0.5]^2, its vertices listed clockwise or counter-clockwise."""
    if clockwise:
        vertices = [[-0.5, -0.5], [-0.5, 0.5], [0.5, 0.5], [0.5, -0.5]]
    else:
        vertices = [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]
    return scenario_with({"polygon": vertices}, objects, robot or robot_at(0.0, 0.0))


def push(object_id, direction, rotation, start, length, width, path, object_final, robot_final) -> dict:
    return {
        "object": object_id,
        "direction": direction,
        "rotation": rotation,
        "start": list(start),
        "corridor": {"length": length, "width": width},
        "path": [list(p) for p in path],
        "object_final": list(object_final),
        "robot_final": list(robot_final),
    }


def plan_with(pushes: list, outcome: str = "cleared", remaining: list | None = None) -> dict:
    return {
        "format": "terraclean-plan",
        "version": 1,
        "algorithm": "primitive",
        "outcome": outcome,
        "pushes": pushes,
        "remaining": remaining or [],
        "stats": {"planning_ms": 0.4, "astar_expansions": 1800},
    }


def left(object_id: str, reason: str) -> dict:
    return {"object": object_id, "reason": reason}


# can1 at (0.25, 0), r = 0.035, in the disc; the robot at the origin. The
# minimal corridor points along +x: 0.25 m long, 0.22 m wide. Start place at
# x = 0.105; the object ends at x = 0.535, the robot 0.145 behind it at 0.39.
CAN1 = obj("can1", 0.25, 0.0, 0.035)


def can1_push() -> dict:
    return push("can1", 0.0, 0.0, (0.105, 0.0), 0.25, 0.22, [(0.0, 0.0), (0.105, 0.0)], (0.535, 0.0), (0.39, 0.0))


def can1_plan() -> dict:
    return plan_with([can1_push()])


# Two boxes in the square, the robot at the origin.
# boxA at (0, 0.25), r = 0.05: minimal corridor up, 0.25 m; start (0, 0.09).
# boxB at (-0.3, -0.1), r = 0.05: minimal corridor left, 0.2 m; start (-0.14, -0.1).
TWO_BOXES = [obj("boxA", 0.0, 0.25, 0.05), obj("boxB", -0.3, -0.1, 0.05)]


def box_a_push() -> dict:
    return push("boxA", PI / 2, 0.0, (0.0, 0.09), 0.25, 0.22, [(0.0, 0.0), (0.0, 0.09)], (0.0, 0.55), (0.0, 0.39))


def box_b_push() -> dict:
    return push(
        "boxB", PI, 0.0, (-0.14, -0.1), 0.2, 0.22, [(0.0, 0.39), (-0.14, -0.1)], (-0.55, -0.1), (-0.39, -0.1)
    )


def two_box_plan() -> dict:
    return plan_with([box_a_push(), box_b_push()])


# boxC at (0.2, 0) is blocked to the right by boxD at (0.4, 0), so it goes up
# (rotation pi/2), reached round the corner (0, -0.145); then boxD goes right.
BLOCKED_BOXES = [obj("boxC", 0.2, 0.0, 0.035), obj("boxD", 0.4, 0.0, 0.035)]


def box_c_push(path=((0.0, 0.0), (0.0, -0.145), (0.2, -0.145))) -> dict:
    return push("boxC", PI / 2, PI / 2, (0.2, -0.145), 0.5, 0.22, path, (0.2, 0.535), (0.2, 0.39))


def box_d_push() -> dict:
    return push("boxD", 0.0, 0.0, (0.255, 0.0), 0.1, 0.22, [(0.2, 0.39), (0.255, 0.0)], (0.535, 0.0), (0.39, 0.0))


def corner_box_push(rotation: float) -> dict:
    """boxE at (0.2, 0.2) is 0.3 m from both the right and the top edge."""
    return push("boxE", 0.0, rotation, (0.055, 0.2), 0.3, 0.22, [(0.0, 0.0), (0.055, 0.2)], (0.535, 0.2), (0.39, 0.2))


def assert_has(messages: list[str], fragment: str) -> None:
    assert any(fragment in m for m in messages), f"no message contains {fragment!r}: {messages}"


# ---------------------------------------------------------------- valid plans


def test_valid_one_object_circle_plan_passes():
    assert check_plan(circle_scenario([CAN1]), can1_plan()) == []


@pytest.mark.parametrize("clockwise", [True, False])
def test_valid_two_object_square_plan_passes_in_both_orientations(clockwise):
    assert check_plan(square_scenario(TWO_BOXES, clockwise), two_box_plan()) == []


def test_rotated_corridor_passes():
    assert check_plan(square_scenario(BLOCKED_BOXES), plan_with([box_c_push(), box_d_push()])) == []


def test_impossible_plan_with_the_right_remaining_list_passes():
    plan = plan_with([box_c_push()], "impossible", [left("boxD", "no_path")])
    assert check_plan(square_scenario(BLOCKED_BOXES), plan) == []


def test_cancelled_plan_with_no_pushes_passes():
    plan = plan_with([], "cancelled", [left("can1", "no_clear_corridor")])
    assert check_plan(circle_scenario([CAN1]), plan) == []


def test_corridor_just_touching_another_object_passes():
    scenario = circle_scenario([CAN1, obj("can2", 0.4, 0.145, 0.035)])
    plan = plan_with([can1_push()], "impossible", [left("can2", "no_path")])
    assert check_plan(scenario, plan) == []


def test_two_point_path_at_the_start_place_is_allowed():
    plan = can1_plan()
    plan["pushes"][0]["path"] = [[0.105, 0.0], [0.105, 0.0]]
    assert check_plan(circle_scenario([CAN1], robot_at(0.105, 0.0)), plan) == []


def test_start_within_one_millimetre_passes():
    plan = can1_plan()
    plan["pushes"][0]["start"] = [0.1055, 0.0]
    plan["pushes"][0]["path"][1] = [0.1055, 0.0]
    assert check_plan(circle_scenario([CAN1]), plan) == []


@pytest.mark.parametrize("rotation", [0.0, 0.3, -2.5])
def test_object_at_circle_centre_accepts_any_rotation(rotation):
    cx, sy = math.cos(1.0), math.sin(1.0)
    scenario = circle_scenario([obj("can1", 0.0, 0.0, 0.035)], robot_at(0.0, -0.3))
    start = (-0.145 * cx, -0.145 * sy)
    object_final, robot_final = (0.535 * cx, 0.535 * sy), (0.39 * cx, 0.39 * sy)
    plan = plan_with([push("can1", 1.0, rotation, start, 0.5, 0.22, [(0.0, -0.3), start], object_final, robot_final)])
    assert check_plan(scenario, plan) == []


def test_equidistant_edges_accept_either_minimal_corridor():
    scenario = square_scenario([obj("boxE", 0.2, 0.2, 0.035)])
    assert check_plan(scenario, plan_with([corner_box_push(0.0)])) == []  # from the right edge
    assert check_plan(scenario, plan_with([corner_box_push(-PI / 2)])) == []  # from the top edge
    assert_has(
        check_plan(scenario, plan_with([corner_box_push(PI / 4)])),
        "push 0 (boxE): direction - rotation leads 0.424264 m to the boundary",
    )


def test_does_not_modify_its_inputs():
    scenario, plan = circle_scenario([CAN1]), can1_plan()
    before = copy.deepcopy((scenario, plan))
    check_plan(scenario, plan)
    assert (scenario, plan) == before


# ---------------------------------------------------------------- Condition 1


def test_catches_corridor_meeting_another_object():
    scenario = circle_scenario([CAN1, obj("can2", 0.4, 0.05, 0.035)])
    plan = plan_with([can1_push()], "impossible", [left("can2", "no_path")])
    assert check_plan(scenario, plan) == ["push 0 (can1): corridor meets can2: gap -0.035 m"]


def test_catches_wrong_corridor_width():
    plan = can1_plan()
    plan["pushes"][0]["corridor"]["width"] = 0.07
    assert_has(
        check_plan(circle_scenario([CAN1]), plan),
        "push 0 (can1): corridor width 0.07 m, expected max(2r, 2R_MR) = 0.22 m",
    )


def test_catches_wrong_corridor_length():
    plan = can1_plan()
    plan["pushes"][0]["corridor"]["length"] = 0.26
    assert_has(check_plan(circle_scenario([CAN1]), plan), "push 0 (can1): corridor length 0.26 m, expected 0.25 m")


# ---------------------------------------------------------------- rotation


def test_catches_rotation_not_from_the_minimal_corridor():
    plan = can1_plan()
    plan["pushes"][0]["rotation"] = 0.2
    assert_has(check_plan(circle_scenario([CAN1]), plan), "push 0 (can1): direction - rotation")


def test_catches_small_rotation_error_where_the_distance_barely_changes():
    plan = can1_plan()
    plan["pushes"][0]["rotation"] = 1e-3
    assert_has(check_plan(circle_scenario([CAN1]), plan), "push 0 (can1): rotation 0.001 rad, expected 0 rad")


def test_catches_rotation_outside_minus_pi_to_pi():
    plan = can1_plan()
    plan["pushes"][0]["rotation"] = 2 * PI
    assert_has(check_plan(circle_scenario([CAN1]), plan), "is outside [-pi, pi]")


# ---------------------------------------------------------------- Condition 2


def test_catches_start_not_behind_the_object():
    plan = can1_plan()
    plan["pushes"][0]["start"] = [0.1, 0.0]
    plan["pushes"][0]["path"][1] = [0.1, 0.0]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan),
        "push 0 (can1): start (0.1, 0) is 0.005 m from c - u(r + R_MR) = (0.105, 0)",
    )


def test_catches_maneuver_area_outside_the_territory():
    # can1 at (-0.3, 0) pushed the long way, along +x (rotation pi): the start
    # place (-0.445, 0) is only 0.055 m inside.
    scenario = circle_scenario([obj("can1", -0.3, 0.0, 0.035)])
    plan = plan_with(
        [push("can1", 0.0, PI, (-0.445, 0.0), 0.8, 0.22, [(0.0, 0.0), (-0.445, 0.0)], (0.535, 0.0), (0.39, 0.0))]
    )
    messages = check_plan(scenario, plan)
    assert_has(messages, "push 0 (can1): F_MR at start leaves the territory: margin -0.055 m")
    assert_has(messages, "push 0 (can1): path point 1 (-0.445, 0) leaves the territory")


def test_catches_maneuver_area_meeting_an_object():
    # can2 is 0.14 m from the start place (F_MR needs 0.145) and from the path
    # (which needs only rho + r = 0.134247).
    scenario = circle_scenario([CAN1, obj("can2", 0.105, 0.14, 0.035)])
    plan = plan_with([can1_push()], "impossible", [left("can2", "start_blocked")])
    assert check_plan(scenario, plan) == ["push 0 (can1): F_MR at start meets can2: gap -0.005 m"]


# ---------------------------------------------------------------- Condition 3


def test_catches_path_not_starting_at_the_robot():
    plan = can1_plan()
    plan["pushes"][0]["path"][0] = [0.01, 0.0]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan),
        "push 0 (can1): path starts at (0.01, 0), not at the robot position (0, 0)",
    )


def test_catches_second_path_not_starting_at_the_first_robot_final():
    plan = two_box_plan()
    plan["pushes"][1]["path"][0] = [0.0, 0.0]
    assert_has(
        check_plan(square_scenario(TWO_BOXES), plan),
        "push 1 (boxB): path starts at (0, 0), not at the robot position (0, 0.39)",
    )


def test_catches_path_not_ending_at_start():
    plan = can1_plan()
    plan["pushes"][0]["path"][1] = [0.1, 0.0]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan), "push 0 (can1): path ends at (0.1, 0), not at start (0.105, 0)"
    )


def test_catches_path_with_one_point():
    plan = can1_plan()
    plan["pushes"][0]["path"] = [[0.105, 0.0]]
    messages = check_plan(circle_scenario([CAN1], robot_at(0.105, 0.0)), plan)
    assert_has(messages, "push 0 (can1): path has 1 points, expected at least 2")


def test_catches_path_clipping_the_pushed_object():
    # Straight from the origin to (0.2, -0.145) passes 0.117 m from boxC's centre.
    plan = plan_with([box_c_push([(0.0, 0.0), (0.2, -0.145)]), box_d_push()])
    assert_has(check_plan(square_scenario(BLOCKED_BOXES), plan), "push 0 (boxC): path segment 0 meets boxC")


def test_catches_path_clipping_another_object():
    scenario = circle_scenario([CAN1, obj("can2", 0.05, -0.2, 0.035)])
    plan = plan_with([can1_push()], "impossible", [left("can2", "no_path")])
    plan["pushes"][0]["path"] = [[0.0, 0.0], [0.0, -0.2], [0.105, -0.2], [0.105, 0.0]]
    assert_has(check_plan(scenario, plan), "push 0 (can1): path segment 1 meets can2: gap -0.134247 m")


def test_catches_path_leaving_the_territory():
    plan = can1_plan()
    plan["pushes"][0]["path"] = [[0.0, 0.0], [0.0, -0.45], [0.105, -0.45], [0.105, 0.0]]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan),
        "push 0 (can1): path point 1 (0, -0.45) leaves the territory: margin -0.0492472 m",
    )


def test_catches_path_leaving_a_square_territory():
    plan = two_box_plan()
    plan["pushes"][0]["path"] = [[0.0, 0.0], [0.45, 0.0], [0.0, 0.09]]
    assert_has(
        check_plan(square_scenario(TWO_BOXES), plan),
        "push 0 (boxA): path point 1 (0.45, 0) leaves the territory: margin -0.0492472 m",
    )


# ---------------------------------------------------------------- final positions


def test_catches_object_final_not_fully_outside():
    plan = can1_plan()
    plan["pushes"][0]["object_final"] = [0.52, 0.0]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan),
        "push 0 (can1): object_final (0.52, 0) is not fully outside the territory: gap -0.015 m",
    )


def test_catches_object_final_off_the_axis():
    plan = can1_plan()
    plan["pushes"][0]["object_final"] = [0.535, 0.01]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan), "push 0 (can1): object_final (0.535, 0.01) is off the axis by 0.01 m"
    )


def test_catches_object_final_behind_the_object():
    plan = can1_plan()
    plan["pushes"][0]["object_final"] = [-0.6, 0.0]
    assert_has(check_plan(circle_scenario([CAN1]), plan), "is not ahead of the object")


def test_catches_robot_final_off_the_axis():
    plan = can1_plan()
    plan["pushes"][0]["robot_final"] = [0.39, 0.01]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan), "push 0 (can1): robot_final (0.39, 0.01) is off the axis by 0.01 m"
    )


def test_catches_robot_final_centre_outside():
    plan = can1_plan()
    plan["pushes"][0]["robot_final"] = [0.51, 0.0]
    assert_has(
        check_plan(circle_scenario([CAN1]), plan),
        "push 0 (can1): robot_final centre (0.51, 0) is outside the territory by 0.01 m",
    )


def test_catches_robot_final_circle_outside():
    plan = two_box_plan()
    plan["pushes"][0]["robot_final"] = [0.0, 0.45]
    plan["pushes"][1]["path"][0] = [0.0, 0.45]
    assert_has(
        check_plan(square_scenario(TWO_BOXES), plan),
        "push 0 (boxA): robot_final (0, 0.45): robot circle leaves the territory: margin -0.0492472 m",
    )


# ---------------------------------------------------------------- replay and ending


def test_catches_pushing_an_already_removed_object():
    plan = two_box_plan()
    plan["pushes"][1] = box_a_push()
    plan["pushes"][1]["path"][0] = [0.0, 0.39]
    assert_has(check_plan(square_scenario(TWO_BOXES), plan), "push 1 (boxA): object was already pushed out")


def test_catches_pushing_an_unknown_object():
    plan = can1_plan()
    plan["pushes"][0]["object"] = "ghost"
    assert_has(check_plan(circle_scenario([CAN1]), plan), "push 0 (ghost): unknown object")


def test_catches_cleared_with_objects_left():
    messages = check_plan(square_scenario(TWO_BOXES), plan_with([box_a_push()]))
    assert_has(messages, "plan: outcome 'cleared' but 1 objects remain: boxB")
    assert_has(messages, "plan: boxB remains on the territory but is not in remaining")


def test_catches_impossible_with_no_objects_left():
    plan = can1_plan()
    plan["outcome"] = "impossible"
    assert_has(check_plan(circle_scenario([CAN1]), plan), "plan: outcome 'impossible' but no objects remain")


def test_catches_wrong_remaining_list():
    remaining = [left("boxA", "no_path"), left("boxB", "no_path"), left("boxB", "no_path"), left("ghost", "no_path")]
    messages = check_plan(square_scenario(TWO_BOXES), plan_with([box_a_push()], "impossible", remaining))
    assert sorted(messages) == sorted(
        [
            "remaining 0 (boxA): object was pushed out",
            "remaining 2 (boxB): listed twice",
            "remaining 3 (ghost): unknown object",
        ]
    )


def test_catches_remaining_entry_in_a_cleared_plan():
    plan = can1_plan()
    plan["remaining"] = [left("can1", "no_path")]
    assert_has(check_plan(circle_scenario([CAN1]), plan), "remaining 0 (can1): object was pushed out")


def test_catches_unknown_reason():
    plan = plan_with([box_a_push()], "impossible", [left("boxB", "too_heavy")])
    assert check_plan(square_scenario(TWO_BOXES), plan) == ["remaining 0 (boxB): unknown reason 'too_heavy'"]


# ---------------------------------------------------------------- format


def test_catches_wrong_format_version_algorithm_and_outcome():
    plan = can1_plan()
    plan.update(format="terraclean-run", version=3, algorithm="greedy", outcome="done")
    messages = check_plan(circle_scenario([CAN1]), plan)
    assert_has(messages, "plan: format is 'terraclean-run', expected 'terraclean-plan'")
    assert_has(messages, "plan: version is 3, expected 1 or 2")
    assert_has(messages, "plan: unknown algorithm 'greedy'")
    assert_has(messages, "plan: unknown outcome 'done'")


def test_catches_boolean_version():
    plan = can1_plan()
    plan["version"] = True
    assert_has(check_plan(circle_scenario([CAN1]), plan), "plan: version is true, expected 1")


def test_catches_non_finite_numbers():
    plan = can1_plan()
    plan["pushes"][0]["direction"] = math.nan
    plan["stats"]["planning_ms"] = math.inf
    messages = check_plan(circle_scenario([CAN1]), plan)
    assert_has(messages, "push 0 (can1): direction is not finite")
    assert_has(messages, "plan: stats/planning_ms is not finite")


def test_reports_malformed_pushes_instead_of_raising():
    plan = can1_plan()
    del plan["pushes"][0]["corridor"]
    plan["pushes"][0]["path"] = "straight"
    messages = check_plan(circle_scenario([CAN1]), plan)
    assert_has(messages, "push 0 (can1): corridor.length is missing")
    assert_has(messages, "push 0 (can1): path is not an array")
    assert check_plan([], "not a plan")  # type: ignore[arg-type]
    assert check_plan({}, {})


# ---------------------------------------------------------------- format version 2
# Plans of format version 2 are built from the same pushes, each given its kind.


def plan_v2(pushes: list, outcome: str = "cleared", remaining: list | None = None) -> dict:
    plan = plan_with(pushes, outcome, remaining)
    plan.update(version=2, algorithm="extended")
    plan["stats"].update(relocations=0, search_nodes=12, bound=None)
    return plan


def out_push(base: dict) -> dict:
    return {**base, "kind": "out"}


def group_push(base: dict, carried: list[str]) -> dict:
    return {**base, "kind": "group", "carried": list(carried)}


def relocation(base: dict, distance: float) -> dict:
    return {**base, "kind": "relocate", "distance": distance}


# A group push in the disc: can1 at (0.1, 0), r = 0.035, goes along +x (its
# minimal corridor, 0.4 m) and carries can2 at (0.2, 0.03), r = 0.035, and can3
# at (0.3, -0.02), r = 0.03. Both are ahead (s = 0.1, 0.2) and in the front
# band (lateral 0.03 <= 0.11 - 0.035 = 0.075, 0.02 <= 0.08). The robot comes
# from (-0.3, 0) to the start place (-0.045, 0) and ends at (0.39, 0), its
# circle inside as after a push out. can1 ends at (0.535, 0): D = 0.435, so
# the front face ends 0.4 ahead of c, on the line at x = 0.5. can2's rear
# (s - r = 0.065) moves 0.335 to the face: its centre ends at (0.535, 0.03),
# 0.50084 m from the centre, r beyond the line and more; can3's rear (0.17)
# moves 0.23: centre (0.53, -0.02), 0.500377 m.
GROUP_CANS = [obj("can1", 0.1, 0.0, 0.035), obj("can2", 0.2, 0.03, 0.035), obj("can3", 0.3, -0.02, 0.03)]


def group_scenario(objects: list | None = None) -> dict:
    return circle_scenario(GROUP_CANS if objects is None else objects, robot_at(-0.3, 0.0))


def can1_group_push(carried=("can2", "can3")) -> dict:
    base = push("can1", 0.0, 0.0, (-0.045, 0.0), 0.4, 0.22, [(-0.3, 0.0), (-0.045, 0.0)], (0.535, 0.0), (0.39, 0.0))
    return group_push(base, list(carried))


# A relocation and then a push out of the same object, in the square: can1 at
# (-0.2, 0), r = 0.035, its minimal corridor to the left (0.3 m), moves up
# (rotation -pi/2) by d = 0.25 to (-0.2, 0.25). Start place (-0.2, -0.145),
# reached round the corner (0, -0.145) from the origin; the robot backs off to
# r + R_MR behind the object, (-0.2, 0.105), which is the start place of the
# push out: up, now the minimal corridor (0.25 m to the top, 0.3 m to the left).
RELOCATED_CAN = [obj("can1", -0.2, 0.0, 0.035)]


def can1_relocation(distance: float = 0.25, robot_final=(-0.2, 0.105)) -> dict:
    path = [(0.0, 0.0), (0.0, -0.145), (-0.2, -0.145)]
    base = push("can1", PI / 2, -PI / 2, (-0.2, -0.145), distance, 0.22, path, (-0.2, distance), robot_final)
    return relocation(base, distance)


def relocated_can1_out(path=((-0.2, 0.105), (-0.2, 0.105))) -> dict:
    return out_push(push("can1", PI / 2, 0.0, (-0.2, 0.105), 0.25, 0.22, path, (-0.2, 0.535), (-0.2, 0.39)))


# A relocation that unblocks another object's corridor, in the square: can2 at
# (0.35, 0), r = 0.035, sits in can1's corridor (can1 at (0.2, 0), going
# right). can2 moves down (rotation -pi/2 from its minimal corridor, right) by
# 0.2 to (0.35, -0.2); its corridor, x in [0.24, 0.46], passes can1 0.005 m
# clear. The robot comes from (0, 0.145) to the start place (0.35, 0.145) and
# backs off to (0.35, -0.055). can1's corridor, y in [-0.11, 0.11], now passes
# can2 0.055 m clear; the robot reaches can1's start place (0.055, 0) round it
# from above. Then can2 goes out to the right from its new place (0.15 m),
# reached round (0.205, 0).
UNBLOCKING_CANS = [obj("can1", 0.2, 0.0, 0.035), obj("can2", 0.35, 0.0, 0.035)]


def unblocking_scenario() -> dict:
    return square_scenario(UNBLOCKING_CANS, True, robot_at(0.0, 0.145))


def can2_relocation(distance: float = 0.2) -> dict:
    path = [(0.0, 0.145), (0.35, 0.145)]
    final, robot_final = (0.35, -distance), (0.35, 0.145 - distance)
    base = push("can2", -PI / 2, -PI / 2, (0.35, 0.145), distance, 0.22, path, final, robot_final)
    return relocation(base, distance)


def unblocked_can1_out() -> dict:
    path = [(0.35, -0.055), (0.35, 0.145), (0.055, 0.145), (0.055, 0.0)]
    return out_push(push("can1", 0.0, 0.0, (0.055, 0.0), 0.3, 0.22, path, (0.535, 0.0), (0.39, 0.0)))


def relocated_can2_out() -> dict:
    path = [(0.39, 0.0), (0.205, 0.0), (0.205, -0.2)]
    return out_push(push("can2", 0.0, 0.0, (0.205, -0.2), 0.15, 0.22, path, (0.535, -0.2), (0.39, -0.2)))


# An oblique group push in the square: boxP at (0.2, -0.1), r = 0.035, goes
# along u = (0.8, 0.6) (rotation atan2(0.6, 0.8) from its minimal corridor,
# right), 0.375 m to the right edge; the robot stands at the start place
# (0.084, -0.187) and ends 0.2 along the axis, at (0.36, 0.02). boxP ends at
# (0.535, 0.15125): D = 0.41875, so the face ends 0.38375 ahead of c. A carried
# box of r = 0.03 at s = 0.1 has its rear at 0.07 and moves 0.31375 along u,
# by (0.251, 0.18825). On the left of the axis (lateral +0.05: centre
# (0.25, 0)) it ends at (0.501, 0.18825), only 0.001 m beyond the right edge;
# on the right (lateral -0.05: centre (0.31, -0.08)) it ends at
# (0.561, 0.10825), fully outside.
def oblique_scenario(carried: dict) -> dict:
    return square_scenario([obj("boxP", 0.2, -0.1, 0.035), carried], True, robot_at(0.084, -0.187))


def oblique_group_push(carried: str) -> dict:
    direction = math.atan2(0.6, 0.8)
    path = [(0.084, -0.187), (0.084, -0.187)]
    base = push("boxP", direction, direction, (0.084, -0.187), 0.375, 0.22, path, (0.535, 0.15125), (0.36, 0.02))
    return group_push(base, [carried])


# ------------------------------------------------ version 2: valid plans


def test_group_push_carrying_two_cans_out_of_the_disc_passes():
    assert check_plan(group_scenario(), plan_v2([can1_group_push()])) == []


def test_carried_object_touching_the_band_edge_passes():
    # can2 0.075 m off the axis: its disc just reaches R_MR from it.
    scenario = group_scenario([GROUP_CANS[0], obj("can2", 0.2, 0.075, 0.035), GROUP_CANS[2]])
    assert check_plan(scenario, plan_v2([can1_group_push()])) == []


def test_relocation_then_push_out_of_the_same_object_passes():
    plan = plan_v2([can1_relocation(), relocated_can1_out()])
    assert check_plan(square_scenario(RELOCATED_CAN), plan) == []


def test_relocation_that_unblocks_another_objects_corridor_passes():
    plan = plan_v2([can2_relocation(), unblocked_can1_out(), relocated_can2_out()])
    assert check_plan(unblocking_scenario(), plan) == []


def test_oblique_group_push_with_the_carried_box_on_the_far_side_passes():
    scenario = oblique_scenario(obj("boxQ", 0.31, -0.08, 0.03))
    assert check_plan(scenario, plan_v2([oblique_group_push("boxQ")])) == []


def test_version_one_plans_read_as_version_two_with_out_pushes():
    plan = two_box_plan()
    plan["version"] = 2
    plan["pushes"] = [out_push(p) for p in plan["pushes"]]
    assert check_plan(square_scenario(TWO_BOXES), plan) == []


@pytest.mark.parametrize("bound", [None, "depth", "nodes", "time", "relocations"])
def test_accepts_every_bound_in_the_stats(bound):
    plan = plan_v2([can1_group_push()])
    plan["stats"].update(relocations=1, bound=bound)
    assert check_plan(group_scenario(), plan) == []


def test_does_not_modify_version_two_inputs():
    scenario, plan = unblocking_scenario(), plan_v2([can2_relocation(), unblocked_can1_out(), relocated_can2_out()])
    before = copy.deepcopy((scenario, plan))
    check_plan(scenario, plan)
    assert (scenario, plan) == before


# ------------------------------------------------ version 2: group pushes


def test_catches_carried_object_outside_the_front_band():
    scenario = group_scenario([GROUP_CANS[0], obj("can2", 0.2, 0.081, 0.035), GROUP_CANS[2]])
    assert check_plan(scenario, plan_v2([can1_group_push()])) == [
        "push 0 (can1): carried can2 is outside the front band: lateral 0.081 m > R_MR - r = 0.075 m"
    ]


def test_catches_carried_object_behind_the_pushed_one():
    # can2 at (0.09, 0.07), r = 0.02: 0.0707 m from can1, 0.01 behind it; it
    # would still end outside (rear -0.03 moves 0.43: centre (0.52, 0.07)).
    scenario = group_scenario([GROUP_CANS[0], obj("can2", 0.09, 0.07, 0.02)])
    assert check_plan(scenario, plan_v2([can1_group_push(["can2"])])) == [
        "push 0 (can1): carried can2 is not ahead of the pushed object: along -0.01 m"
    ]


def test_catches_carried_object_that_would_not_end_outside():
    scenario = oblique_scenario(obj("boxQ", 0.25, 0.0, 0.03))
    assert check_plan(scenario, plan_v2([oblique_group_push("boxQ")])) == [
        "push 0 (boxP): carried boxQ ends at (0.501, 0.18825), not fully outside the territory: gap -0.029 m"
    ]


def test_catches_an_uncarried_object_in_a_group_corridor():
    # can4 at (0.3, 0.1), r = 0.03, lies in the corridor (0.11 to each side)
    # but not in the band (0.1 > 0.08), and is not carried.
    scenario = group_scenario([*GROUP_CANS, obj("can4", 0.3, 0.1, 0.03)])
    plan = plan_v2([can1_group_push()], "impossible", [left("can4", "no_clear_corridor")])
    assert check_plan(scenario, plan) == ["push 0 (can1): corridor meets can4: gap -0.03 m"]


def test_carried_objects_in_the_corridor_need_a_group_push():
    plan = plan_v2([can1_group_push()], "impossible", [left("can2", "no_path"), left("can3", "no_path")])
    del plan["pushes"][0]["carried"]
    plan["pushes"][0]["kind"] = "out"
    assert sorted(check_plan(group_scenario(), plan)) == [
        "push 0 (can1): corridor meets can2: gap -0.035 m",
        "push 0 (can1): corridor meets can3: gap -0.03 m",
    ]


def test_group_push_takes_the_carried_objects_off_the_territory():
    later = out_push(
        push("can2", 0.0, 0.0, (0.055, 0.03), 0.3, 0.22, [(0.39, 0.0), (0.055, 0.03)], (0.535, 0.03), (0.39, 0.03))
    )
    messages = check_plan(group_scenario(), plan_v2([can1_group_push(), later]))
    assert_has(messages, "push 1 (can2): object was already pushed out")
    assert_has(
        check_plan(group_scenario(), plan_v2([can1_group_push(["can2"])])),
        "plan: outcome 'cleared' but 1 objects remain: can3",
    )


@pytest.mark.parametrize(
    ("carried", "message"),
    [
        (["can2", "can3", "ghost"], "push 0 (can1): carried ghost: unknown object"),
        (["can2", "can3", "can1"], "push 0 (can1): carried lists the pushed object itself"),
        (["can2", "can3", "can2"], "push 0 (can1): carried lists can2 twice"),
    ],
)
def test_catches_carried_ids_that_are_not_other_objects_on_the_territory(carried, message):
    assert_has(check_plan(group_scenario(), plan_v2([can1_group_push(carried)])), message)


# ------------------------------------------------ version 2: relocations


def test_catches_relocation_final_disc_outside():
    # d = 0.48: the disc at (-0.2, 0.48) reaches 0.015 m past the top edge.
    plan = plan_v2([can1_relocation(0.48, (-0.2, 0.335))], "impossible", [left("can1", "no_path")])
    assert check_plan(square_scenario(RELOCATED_CAN), plan) == [
        "push 0 (can1): relocation final disc leaves the territory: margin -0.015 m"
    ]


def test_catches_relocation_final_disc_overlapping_another_object():
    # can2 at (-0.2, 0.3) is 0.015 m beyond the corridor's end, but 0.05 m from
    # the final centre (-0.2, 0.25), where the discs need 0.07.
    scenario = square_scenario([RELOCATED_CAN[0], obj("can2", -0.2, 0.3, 0.035)])
    plan = plan_v2([can1_relocation()], "impossible", [left("can1", "no_clear_corridor"), left("can2", "no_path")])
    assert check_plan(scenario, plan) == ["push 0 (can1): relocation final disc meets can2: gap -0.02 m"]


def test_catches_relocation_corridor_blocked():
    # can2 at (-0.1, 0.15) is 0.1 m off the axis, inside the 0.11 m half-width.
    scenario = square_scenario([RELOCATED_CAN[0], obj("can2", -0.1, 0.15, 0.035)])
    plan = plan_v2([can1_relocation()], "impossible", [left("can1", "no_clear_corridor"), left("can2", "no_path")])
    assert check_plan(scenario, plan) == ["push 0 (can1): corridor meets can2: gap -0.035 m"]


def test_relocation_corridor_ends_at_the_distance():
    # can2 at (-0.2, 0.4) would block a push out of can1 upwards, but not a
    # move of 0.25 m: the corridor ends 0.15 m before it, the final disc 0.08.
    scenario = square_scenario([RELOCATED_CAN[0], obj("can2", -0.2, 0.4, 0.035)])
    plan = plan_v2([can1_relocation()], "impossible", [left("can1", "no_clear_corridor"), left("can2", "no_path")])
    assert check_plan(scenario, plan) == []


def test_later_pushes_see_the_relocated_object_where_it_was_left():
    # Moved only 0.1 m down, can2 at (0.35, -0.1) still lies in can1's
    # corridor, and the robot ended at (0.35, 0.045).
    plan = plan_v2([can2_relocation(0.1), unblocked_can1_out()], "impossible", [left("can2", "no_path")])
    messages = check_plan(unblocking_scenario(), plan)
    assert_has(messages, "push 1 (can1): corridor meets can2: gap -0.035 m")
    assert_has(messages, "push 1 (can1): path starts at (0.35, -0.055), not at the robot position (0.35, 0.045)")


def test_catches_robot_final_maneuver_area_outside():
    # At (-0.2, -0.4) the robot's F_MR reaches 0.01 m past the bottom edge; its
    # circumscribed circle (0.099247 m) is still inside.
    plan = plan_v2([can1_relocation(0.25, (-0.2, -0.4)), relocated_can1_out([(-0.2, -0.4), (-0.2, 0.105)])])
    assert check_plan(square_scenario(RELOCATED_CAN), plan) == [
        "push 0 (can1): F_MR at robot_final leaves the territory: margin -0.01 m"
    ]


@pytest.mark.parametrize(
    ("robot_final", "message"),
    [
        ((-0.19, 0.105), "push 0 (can1): robot_final (-0.19, 0.105) is off the axis by 0.01 m"),
        ((-0.2, 0.3), "push 0 (can1): robot_final (-0.2, 0.3) is not behind object_final along the push"),
    ],
)
def test_catches_relocation_robot_final_off_the_axis_or_ahead(robot_final, message):
    plan = plan_v2([can1_relocation(0.25, robot_final)], "impossible", [left("can1", "no_path")])
    assert_has(check_plan(square_scenario(RELOCATED_CAN), plan), message)


def test_catches_corridor_length_other_than_the_distance():
    plan = plan_v2([can1_relocation(), relocated_can1_out()])
    plan["pushes"][0]["corridor"]["length"] = 0.3
    assert check_plan(square_scenario(RELOCATED_CAN), plan) == [
        "push 0 (can1): corridor length 0.3 m, expected the distance 0.25 m"
    ]


def test_catches_object_final_other_than_the_distance_along_the_push():
    plan = plan_v2([can1_relocation(), relocated_can1_out()])
    plan["pushes"][0]["distance"] = 0.3
    plan["pushes"][0]["corridor"]["length"] = 0.3
    assert check_plan(square_scenario(RELOCATED_CAN), plan) == [
        "push 0 (can1): object_final (-0.2, 0.25) is 0.05 m from c + d u = (-0.2, 0.3)"
    ]


def test_checks_the_relocations_start_place_and_path():
    plan = plan_v2([can1_relocation(), relocated_can1_out()])
    plan["pushes"][0]["start"] = [-0.2, -0.14]
    plan["pushes"][0]["path"] = [[0.0, 0.0], [-0.2, -0.14]]
    messages = check_plan(square_scenario(RELOCATED_CAN), plan)
    assert_has(messages, "push 0 (can1): start (-0.2, -0.14) is 0.005 m from c - u(r + R_MR) = (-0.2, -0.145)")
    assert_has(messages, "push 0 (can1): path segment 0 meets can1")


# ------------------------------------------------ version 2: kinds and keys


def test_catches_carried_on_a_push_that_is_no_group_push():
    plan = plan_v2([can1_relocation(), relocated_can1_out()])
    plan["pushes"][0]["carried"] = ["can2"]
    plan["pushes"][1]["carried"] = ["can2"]
    assert check_plan(square_scenario(RELOCATED_CAN), plan) == [
        "push 0 (can1): carried is only for group pushes, not 'relocate'",
        "push 1 (can1): carried is only for group pushes, not 'out'",
    ]


@pytest.mark.parametrize(
    ("carried", "message"),
    [
        (None, "push 0 (can1): carried is missing"),
        ([], "push 0 (can1): carried is empty"),
        ("can2", "push 0 (can1): carried is not an array"),
        (["can2", 3], "push 0 (can1): carried[1] is not a string"),
    ],
)
def test_catches_group_push_without_carried_objects(carried, message):
    plan = plan_v2([can1_group_push()])
    if carried is None:
        del plan["pushes"][0]["carried"]
    else:
        plan["pushes"][0]["carried"] = carried
    assert_has(check_plan(group_scenario(), plan), message)


def test_catches_distance_on_a_push_that_is_no_relocation():
    plan = plan_v2([can1_group_push()])
    plan["pushes"][0]["distance"] = 0.2
    assert check_plan(group_scenario(), plan) == ["push 0 (can1): distance is only for relocate pushes, not 'group'"]


@pytest.mark.parametrize(
    ("distance", "message"),
    [
        (None, "push 0 (can1): distance is missing"),
        (-0.25, "push 0 (can1): distance -0.25 m is not positive"),
        (0, "push 0 (can1): distance 0 m is not positive"),
        (math.inf, "push 0 (can1): distance is not finite"),
        ("far", "push 0 (can1): distance is not a number"),
    ],
)
def test_catches_relocation_without_a_positive_distance(distance, message):
    plan = plan_v2([can1_relocation(), relocated_can1_out()])
    if distance is None:
        del plan["pushes"][0]["distance"]
    else:
        plan["pushes"][0]["distance"] = distance
    assert_has(check_plan(square_scenario(RELOCATED_CAN), plan), message)


def test_unreadable_relocation_leaves_its_object_on_the_territory():
    plan = plan_v2([can1_relocation()], "impossible", [left("can1", "no_path")])
    del plan["pushes"][0]["distance"]
    assert check_plan(square_scenario(RELOCATED_CAN), plan) == ["push 0 (can1): distance is missing"]


@pytest.mark.parametrize(
    ("kind", "message"),
    [
        ("shove", "push 0 (can1): unknown kind 'shove'"),
        (None, "push 0 (can1): kind is missing"),
        (1, "push 0 (can1): kind is not a string"),
    ],
)
def test_catches_unknown_or_missing_kind(kind, message):
    plan = plan_v2([can1_group_push()])
    if kind is None:
        del plan["pushes"][0]["kind"]
    else:
        plan["pushes"][0]["kind"] = kind
    assert_has(check_plan(group_scenario(), plan), message)


def test_version_one_knows_no_kind_carried_or_distance():
    plan = can1_plan()
    plan["pushes"][0]["kind"] = "out"
    assert check_plan(circle_scenario([CAN1]), plan) == ["push 0 (can1): unknown key 'kind' in version 1"]
    plan["pushes"][0].update(carried=["can2"], distance=0.1)
    assert check_plan(circle_scenario([CAN1]), plan) == [
        "push 0 (can1): unknown key 'kind' in version 1",
        "push 0 (can1): unknown key 'carried' in version 1",
        "push 0 (can1): unknown key 'distance' in version 1",
    ]


def test_extended_algorithm_needs_version_two():
    plan = can1_plan()
    plan["algorithm"] = "extended"
    assert check_plan(circle_scenario([CAN1]), plan) == ["plan: unknown algorithm 'extended'"]


def test_version_two_plans_too_report_non_finite_stats():
    plan = plan_v2([can1_group_push()])
    plan["stats"]["search_nodes"] = math.nan
    assert_has(check_plan(group_scenario(), plan), "plan: stats/search_nodes is not finite")
