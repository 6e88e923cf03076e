"""terraclean.simulate() and `terraclean simulate`: the closed loop in the
Box2D simulator, from Python and from the command line."""

from __future__ import annotations

import json
import subprocess

import numpy as np
import pytest

import terraclean


def test_kegelring_is_cleared_in_contest_time():
    run = terraclean.simulate(terraclean.Scenario.load("kegelring"))
    assert run.outcome == "cleared", run.summary()
    assert run.sim_time <= 120
    assert all(o["removed"] for o in run.objects)
    assert run.robot["time_outside"] < 5
    assert run.trajectory.shape == (len(run.times), 3)
    assert np.all(np.diff(run.times) > 0)
    document = run.to_dict()
    assert document["format"] == "terraclean-run" and document["outcome"] == "cleared"
    assert json.loads(run.to_json()) == document


def test_same_seed_same_run():
    scenario = terraclean.Scenario.load("fig7")
    first = terraclean.simulate(scenario, seed=3).to_dict()
    second = terraclean.simulate(scenario, seed=3).to_dict()
    first.pop("wall_time")
    second.pop("wall_time")
    assert first == second


def test_bad_arguments_are_named():
    scenario = terraclean.Scenario.load("fig7")
    with pytest.raises(ValueError, match='unknown policy "random"; known: primitive, extended, ordered, cost, minimal, naive'):
        terraclean.simulate(scenario, policy="random")
    with pytest.raises(ValueError, match="apply to policy='extended' only"):
        terraclean.simulate(scenario, policy="primitive", contact_pushes=0)
    with pytest.raises(ValueError, match="odometry_noise"):
        terraclean.simulate(scenario, odometry_noise=-1)


def test_run_picture(tmp_path):
    run = terraclean.simulate(terraclean.Scenario.load("fig12"))
    run.render(tmp_path / "run.png", width=300)
    assert (tmp_path / "run.png").read_bytes()[:4] == b"\x89PNG"
    assert run._repr_png_()[:4] == b"\x89PNG"


def test_cli_runs_are_identical_across_processes(cli, tmp_path):
    outputs = []
    for k in range(2):
        out = tmp_path / f"run{k}.json"
        result = subprocess.run([cli, "simulate", "kegelring", "--seed", "7", "-o", str(out), "-q"],
                                capture_output=True, text=True, check=False)
        assert result.returncode == 0, result.stderr
        document = json.loads(out.read_text())
        document.pop("wall_time")
        outputs.append(document)
    assert outputs[0] == outputs[1]


def test_cli_simulate_writes_picture_and_video(cli, tmp_path):
    picture = tmp_path / "run.png"
    video = tmp_path / "run.mp4"
    result = subprocess.run([cli, "simulate", "fig7", "--image", str(picture), "--video", str(video)],
                            capture_output=True, text=True, check=False)
    assert result.returncode == 0, result.stderr
    assert "cleared" in result.stdout
    assert picture.read_bytes()[:4] == b"\x89PNG"
    assert video.stat().st_size > 1000


def test_cli_simulate_impossible_exits_1(cli):
    result = subprocess.run([cli, "simulate", "fig10", "--json"], capture_output=True, text=True, check=False)
    assert result.returncode == 1
    assert json.loads(result.stdout)["outcome"] == "impossible"


@pytest.mark.parametrize("name", ["fig9", "fig10"])
def test_the_extended_policy_clears_the_papers_failure_cases(name):
    scenario = terraclean.Scenario.load(name)
    assert terraclean.simulate(scenario).outcome != "cleared"
    run = terraclean.simulate(scenario, policy="extended")
    assert run.outcome == "cleared", run.reason
    assert run.to_dict()["policy"] == "extended"
    assert run.pushes_unchecked == 0


def test_every_policy_runs_and_says_its_name(cli):
    scenario = terraclean.Scenario.load("kegelring")
    for policy in ("primitive", "extended", "cost", "minimal", "naive"):
        document = terraclean.simulate(scenario, policy=policy).to_dict()
        assert document["policy"] == policy
        assert set(document["pushes"]) == {"attempted", "succeeded", "unchecked"}
    result = subprocess.run([cli, "simulate", "fig9", "--policy", "extended", "--json"], capture_output=True,
                            text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert json.loads(result.stdout)["outcome"] == "cleared"
    result = subprocess.run([cli, "simulate", "fig9", "--policy", "greedy"], capture_output=True, text=True, timeout=60)
    assert result.returncode == 2 and "unknown policy \"greedy\"" in result.stderr
