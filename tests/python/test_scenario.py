"""terraclean.Scenario from Python: load, from_dict, to_dict, save, errors."""

from __future__ import annotations

import copy
import json
import math
import pickle

import numpy as np
import pytest

import terraclean
from terraclean import Scenario, ScenarioError


def test_load_builtin_example_by_name():
    ring = Scenario.load("kegelring")
    assert ring.name == "kegelring-8"
    assert len(ring.objects) == 8
    assert ring.territory.is_circle and ring.territory.radius == 0.5
    assert all(obj.radius == 0.035 for obj in ring.objects)
    assert ring.robot.maneuver_radius == 0.11


def test_examples_lists_every_required_layout():
    names = terraclean.examples()
    for name in ["kegelring", "fig7", "fig9", "fig10", "fig12", "bench-push"]:
        assert name in names and names[name]
        Scenario.load(name)


def test_dict_round_trip_is_lossless(valid_dict):
    scenario = Scenario.from_dict(valid_dict)
    data = scenario.to_dict()
    assert data["objects"][1]["angle"] == 0.0  # defaults are written out
    again = Scenario.from_dict(data)
    assert again == scenario
    assert again.to_json() == scenario.to_json()
    assert json.loads(scenario.to_json()) == data


def test_save_and_load_file(tmp_path, valid_dict):
    path = tmp_path / "s.json"
    Scenario.from_dict(valid_dict).save(path)
    assert Scenario.load(path) == Scenario.from_dict(valid_dict)
    assert Scenario.load(str(path)).objects[0].id == "can1"


def test_error_carries_json_path_rule_and_value(valid_dict):
    bad = copy.deepcopy(valid_dict)
    bad["objects"][1]["radius"] = -0.1
    bad["colour"] = "red"
    with pytest.raises(ScenarioError) as caught:
        Scenario.from_dict(bad, source="mine.json")
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.source == "mine.json"
    assert [p.path for p in error.problems] == ["/colour", "/objects/1/radius"]
    assert error.problems[1].rule == "must be > 0"
    assert error.problems[1].value == "-0.1"
    assert "mine.json: /objects/1/radius: must be > 0, got -0.1" in str(error)
    assert error.path == "/colour"


def test_nan_from_python_is_reported_at_its_path(valid_dict):
    bad = copy.deepcopy(valid_dict)
    bad["robot"]["pose"] = [0.0, math.nan, 0.0]
    with pytest.raises(ScenarioError, match=r"/robot/pose: must have finite coordinates"):
        Scenario.from_dict(bad)


def test_numpy_values_are_accepted(valid_dict):
    data = copy.deepcopy(valid_dict)
    data["objects"][0]["position"] = np.array([0.25, 0.1])
    data["objects"][0]["radius"] = np.float32(0.035)
    data["version"] = np.int64(1)
    assert Scenario.from_dict(data).objects[0].position == (0.25, 0.1)


def test_non_string_keys_are_a_type_error(valid_dict):
    data = copy.deepcopy(valid_dict)
    data["objects"][0][3] = "x"
    with pytest.raises(TypeError, match=r"/objects/0: keys must be strings"):
        Scenario.from_dict(data)


def test_malformed_json_gives_line_and_column():
    with pytest.raises(ScenarioError) as caught:
        Scenario.from_json('{\n  "territory": ]', source="broken.json")
    assert caught.value.problems[0].path == "line 2, column 16"
    assert "malformed JSON" in str(caught.value)


def test_unknown_name_lists_examples():
    with pytest.raises(ScenarioError, match="kegelring"):
        Scenario.load("no-such-scenario")


def test_save_invalid_changes_nothing(tmp_path, valid_dict):
    path = tmp_path / "keep.json"
    path.write_text("old")
    with pytest.raises(ScenarioError):
        Scenario.from_dict({**valid_dict, "line_width": -1}).save(path)
    assert path.read_text() == "old"


def test_pickle_keeps_the_scenario():
    ring = Scenario.load("fig10")
    assert pickle.loads(pickle.dumps(ring)) == ring


def test_problem_error_pickles(valid_dict):
    with pytest.raises(ScenarioError) as caught:
        Scenario.from_dict({**valid_dict, "line_width": 0})
    copy_of = pickle.loads(pickle.dumps(caught.value))
    assert copy_of.problems == caught.value.problems


def test_summary_mentions_the_guarantee():
    assert "no guarantee" in Scenario.load("fig10").summary()


def test_reference_cycle_is_a_value_error_not_a_crash():
    cycle: list = []
    cycle.append(cycle)
    with pytest.raises(ValueError, match="nested deeper than 64"):
        Scenario.from_dict({"objects": cycle})


def test_lone_surrogate_is_a_value_error(valid_dict):
    with pytest.raises(ValueError, match="/name: must be valid Unicode"):
        Scenario.from_dict({**valid_dict, "name": "\ud800"})


def test_file_problems_are_os_errors(tmp_path, valid_dict):
    scenario = Scenario.from_dict(valid_dict)
    with pytest.raises(OSError, match="missing"):
        scenario.save(tmp_path / "missing" / "s.json")
    with pytest.raises(OSError):
        scenario.render(tmp_path / "missing" / "s.png")
