"""The independent plan checker (tests/python/plan_checker.py) on hand-built
scenarios and plans whose numbers are worked out by hand.

Common setup: the robot has R_MR = 0.11 m and a 0.15 m x 0.13 m footprint, so
its circumscribed radius is rho = 0.099247 m; an object of radius r has its
start place r + R_MR behind its centre, and ends fully outside once its centre
is r beyond the boundary.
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
    plan.update(format="terraclean-run", version=2, algorithm="greedy", outcome="done")
    messages = check_plan(circle_scenario([CAN1]), plan)
    assert_has(messages, "plan: format is 'terraclean-run', expected 'terraclean-plan'")
    assert_has(messages, "plan: version is 2, expected 1")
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
