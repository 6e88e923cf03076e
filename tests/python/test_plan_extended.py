"""The extended planner from Python and the command line: the paper's
failure cases planned beyond the paper, every plan replayed by the
independent checker, the push kinds, version-1 plan files still read."""

from __future__ import annotations

import json
import subprocess

import pytest
from plan_checker import check_plan

import terraclean
from terraclean.experiments import sweep


def run(cli, *args):
    return subprocess.run([cli, *args], capture_output=True, text=True, timeout=120)


@pytest.mark.parametrize("name", ["fig9", "fig10"])
def test_the_papers_failure_cases_are_cleared(name):
    scenario = terraclean.Scenario.load(name)
    assert terraclean.plan(scenario).outcome == "impossible"
    plan = terraclean.plan(scenario, algorithm="extended")
    assert plan.outcome == "cleared"
    assert plan.algorithm == 4
    assert check_plan(scenario.to_dict(), plan.to_dict()) == []
    assert {push.kind for push in plan.pushes} <= {"out", "group", "relocate"}
    assert any(push.kind == "group" and push.carried for push in plan.pushes)


def test_every_plan_on_the_hard_sweep_passes_the_checker():
    kinds = set()
    cleared = 0
    families = sweep("hard")
    for family in families:
        for seed in (11, 12):
            scenario = terraclean.generate(seed=seed, **family)
            for group_pushes in (True, False):
                plan = terraclean.plan(scenario, algorithm="extended", group_pushes=group_pushes)
                assert check_plan(scenario.to_dict(), plan.to_dict()) == [], scenario.name
                kinds |= {push.kind for push in plan.pushes}
                cleared += plan.outcome == "cleared"
                if plan.outcome != "cleared":
                    assert plan.remaining and plan.stats["bound"] in (None, "depth", "nodes", "relocations")
    assert kinds == {"out", "group", "relocate"}
    assert cleared > len(families)  # most, not all: tight layouts are locked under the paper's conditions


def test_relocations_carry_their_distance_and_stay_inside():
    scenario = terraclean.generate(seed=0, **sweep("hard")[2])  # a ring of 10, the robot outside
    plan = terraclean.plan(scenario, algorithm="extended", group_pushes=False)
    relocations = [push for push in plan.pushes if push.kind == "relocate"]
    assert relocations
    for push in relocations:
        assert push.distance > 0 and push.corridor_length == push.distance
        assert push.carried == []
    document = plan.to_dict()
    assert document["version"] == 2 and document["stats"]["relocations"] == len(relocations)
    assert "relocated" in plan.summary()


def test_cli_plans_beyond_the_paper_and_draws_it(cli, tmp_path):
    plan_file = tmp_path / "plan.json"
    picture = tmp_path / "plan.png"
    result = run(cli, "plan", "fig10", "--algorithm", "extended", "-o", str(plan_file), "--image", str(picture))
    assert result.returncode == 0, result.stderr
    assert "carrying" in result.stdout
    document = json.loads(plan_file.read_text())
    assert document["algorithm"] == "extended"
    assert check_plan(terraclean.Scenario.load("fig10").to_dict(), document) == []
    drawn = tmp_path / "drawn.png"
    assert run(cli, "render", "fig10", "--plan", str(plan_file), "-o", str(drawn)).returncode == 0
    assert drawn.read_bytes() == picture.read_bytes()
    bad = run(cli, "plan", "fig10", "--algorithm", "4")
    assert bad.returncode == 2 and "--algorithm" in bad.stderr


def test_a_version_one_plan_file_is_still_read(cli, tmp_path):
    document = terraclean.plan(terraclean.Scenario.load("fig7")).to_dict()
    document["version"] = 1
    for push in document["pushes"]:
        del push["kind"]
    for key in ("relocations", "search_nodes", "bound"):
        del document["stats"][key]
    old = tmp_path / "old.json"
    old.write_text(json.dumps(document))
    result = run(cli, "render", "fig7", "--plan", str(old), "-o", str(tmp_path / "old.png"))
    assert result.returncode == 0, result.stderr
    document["pushes"][0]["kind"] = "out"  # kinds belong to version 2
    old.write_text(json.dumps(document))
    result = run(cli, "render", "fig7", "--plan", str(old), "-o", str(tmp_path / "bad.png"))
    assert result.returncode == 2
    assert "/pushes/0/kind: unknown key" in result.stderr
    assert not (tmp_path / "bad.png").exists()


def test_a_bad_version_two_plan_names_the_field(cli, tmp_path):
    document = terraclean.plan(terraclean.Scenario.load("fig10"), algorithm="extended").to_dict()
    group = next(k for k, push in enumerate(document["pushes"]) if push["kind"] == "group")
    document["pushes"][group]["carried"] = []
    broken = tmp_path / "broken.json"
    broken.write_text(json.dumps(document))
    result = run(cli, "render", "fig10", "--plan", str(broken), "-o", str(tmp_path / "x.png"))
    assert result.returncode == 2
    assert f"/pushes/{group}/carried: must be a non-empty array of object ids, got []" in result.stderr
