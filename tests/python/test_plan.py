"""terraclean.plan() and `terraclean plan`: the paper's Algorithm 3 from
Python and from the command line. Every plan is checked by the independent
checker (plan_checker.py), which shares no code with the planner."""

from __future__ import annotations

import json
import math
import subprocess

import numpy as np
import pytest
from plan_checker import check_plan

import terraclean

EXAMPLES = ["kegelring", "fig7", "fig9", "fig10", "fig12", "bench-push"]


def checked(scenario: terraclean.Scenario, **options) -> terraclean.Plan:
    plan = terraclean.plan(scenario, **options)
    assert check_plan(scenario.to_dict(), plan.to_dict()) == []
    return plan


@pytest.mark.parametrize("name", EXAMPLES)
def test_every_example_gives_a_checked_plan(name):
    plan = checked(terraclean.Scenario.load(name))
    assert plan.outcome in ("cleared", "impossible")
    assert len(plan.pushes) + len(plan.remaining) == len(plan.scenario.objects)


def test_outcomes_of_the_paper_figures():
    assert checked(terraclean.Scenario.load("kegelring")).outcome == "cleared"
    assert checked(terraclean.Scenario.load("fig12")).outcome == "cleared"
    ring = checked(terraclean.Scenario.load("fig10"))
    assert ring.outcome == "impossible"
    assert {left.reason for left in ring.remaining} == {"no_path"}
    example1 = checked(terraclean.Scenario.load("fig9"))
    assert sorted(p.object for p in example1.pushes) == ["free1", "free2"]
    assert {left.reason for left in example1.remaining} == {"start_blocked"}


def test_plan_fields_are_python_values():
    plan = terraclean.plan(terraclean.Scenario.load("fig7"))
    push = plan.pushes[0]
    assert isinstance(push.object, str)
    assert isinstance(push.path, np.ndarray) and push.path.shape[1] == 2
    assert push.path[0].tolist() == list(plan.scenario.robot.pose[:2])
    assert math.isclose(push.path_length, float(np.linalg.norm(np.diff(push.path, axis=0), axis=1).sum()))
    assert len(push.start) == 2 and len(push.object_final) == 2 and len(push.robot_final) == 2
    assert plan.algorithm == 3
    assert set(plan.stats) == {
        "planning_ms", "astar_expansions", "decisions", "candidates", "relocations", "search_nodes", "bound"
    }
    assert push.kind == "out" and push.carried == [] and push.distance == 0.0
    assert "fig7" in repr(plan) and "cleared" in plan.summary()
    document = plan.to_dict()
    assert document["format"] == "terraclean-plan" and document["version"] == 2
    assert json.loads(plan.to_json()) == document


def test_same_scenario_same_plan():
    scenario = terraclean.Scenario.load("fig12")
    first = terraclean.plan(scenario).to_dict()
    second = terraclean.plan(scenario).to_dict()
    first.pop("stats")
    second.pop("stats")
    assert first == second


def test_settings_reach_the_planner():
    scenario = terraclean.Scenario.load("fig7")
    coarse = checked(scenario, angle_step_deg=45, grid=0.03)
    fine = checked(scenario, angle_step_deg=1)
    steps = [math.degrees(p.rotation) / 45 for p in coarse.pushes]
    assert all(abs(step - round(step)) < 1e-9 for step in steps)
    assert coarse.to_dict()["pushes"] != fine.to_dict()["pushes"]


def test_algorithm_preconditions_raise_with_their_name():
    with pytest.raises(terraclean.PreconditionError) as error:
        terraclean.plan(terraclean.Scenario.load("kegelring"), algorithm=1)
    assert error.value.precondition == "one_object"
    with pytest.raises(terraclean.PreconditionError) as error:
        terraclean.plan(terraclean.Scenario.load("fig7"), algorithm=2)
    assert error.value.precondition == "spacing"
    assert isinstance(error.value, ValueError)


@pytest.mark.parametrize(
    "options, message",
    [
        ({"algorithm": 5}, "algorithm must be 1, 2, 3 or 'extended'"),
        ({"algorithm": "fastest"}, "algorithm must be 1, 2, 3 or 'extended', got 'fastest'"),
        ({"algorithm": 3, "group_pushes": False}, "group_pushes=False applies to algorithm='extended' only"),
        ({"angle_step_deg": 0}, "angle_step_deg must be in (0, 180]"),
        ({"angle_step_deg": 181}, "angle_step_deg"),
        ({"grid": -0.01}, "grid must be"),
        ({"grid": float("nan")}, "grid must be"),
    ],
)
def test_bad_settings_name_the_setting(options, message):
    with pytest.raises(ValueError, match=message.replace("(", r"\(").replace("]", r"\]")):
        terraclean.plan(terraclean.Scenario.load("fig7"), **options)


def test_plan_picture(tmp_path):
    plan = terraclean.plan(terraclean.Scenario.load("fig7"))
    out = tmp_path / "plan.png"
    plan.render(out, width=400)
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert plan.png(width=300)[:4] == b"\x89PNG"
    assert plan._repr_png_()[:4] == b"\x89PNG"
    with pytest.raises(ValueError, match="width"):
        plan.render(tmp_path / "bad.png", width=3)
    assert not (tmp_path / "bad.png").exists()


def test_save_writes_the_plan_file(tmp_path):
    plan = terraclean.plan(terraclean.Scenario.load("kegelring"))
    out = tmp_path / "plan.json"
    plan.save(out)
    assert json.loads(out.read_text()) == plan.to_dict()


def test_generated_spaced_scenarios_are_cleared():
    for seed in range(1, 31):
        scenario = terraclean.generate(seed=seed, objects=8, territory="circle:1.0", min_gap=0.22, boundary_gap=0.22)
        assert checked(scenario).outcome == "cleared", seed


# --- the command line -------------------------------------------------------


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True, check=False)


def test_cli_plan_json_is_checked_and_matches_python(cli):
    result = run(cli, "plan", "kegelring", "--json")
    assert result.returncode == 0, result.stderr
    document = json.loads(result.stdout)
    scenario = terraclean.Scenario.load("kegelring")
    assert check_plan(scenario.to_dict(), document) == []
    from_python = terraclean.plan(scenario).to_dict()
    document.pop("stats")
    from_python.pop("stats")
    assert document == from_python


def test_cli_plan_exit_codes(cli, tmp_path):
    impossible = run(cli, "plan", "fig10")
    assert impossible.returncode == 1
    assert "impossible" in impossible.stdout and "no_path" in impossible.stdout
    precondition = run(cli, "plan", "kegelring", "--algorithm", "1")
    assert precondition.returncode == 1
    assert "one_object" in precondition.stderr
    missing = run(cli, "plan", str(tmp_path / "nope.json"))
    assert missing.returncode == 2
    bad_step = run(cli, "plan", "kegelring", "--angle-step", "0")
    assert bad_step.returncode == 2


def test_cli_plan_writes_files_and_render_draws_them(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    picture = tmp_path / "plan.png"
    result = run(cli, "plan", "fig7", "-o", str(plan_file), "--image", str(picture))
    assert result.returncode == 0, result.stderr
    assert "cleared" in result.stdout
    assert picture.read_bytes()[:4] == b"\x89PNG"
    drawn = tmp_path / "drawn.png"
    result = run(cli, "render", "fig7", "--plan", str(plan_file), "-o", str(drawn))
    assert result.returncode == 0, result.stderr
    assert drawn.read_bytes() == picture.read_bytes()


def test_cli_render_rejects_a_plan_for_another_scenario(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    assert run(cli, "plan", "fig7", "-o", str(plan_file)).returncode == 0
    result = run(cli, "render", "kegelring", "--plan", str(plan_file), "-o", str(tmp_path / "x.png"))
    assert result.returncode == 2
    assert "blocked" in result.stderr or "crowd" in result.stderr
    assert not (tmp_path / "x.png").exists()
