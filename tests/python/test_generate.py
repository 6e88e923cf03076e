"""terraclean.generate: valid, deterministic, and the same as the CLI."""

from __future__ import annotations

import subprocess

import pytest

import terraclean


def test_same_arguments_same_bytes():
    a = terraclean.generate(seed=3, objects=15, territory="square:2", min_gap=0.22)
    b = terraclean.generate(seed=3, objects=15, territory="square:2", min_gap=0.22)
    assert a.to_json() == b.to_json()
    assert terraclean.generate(seed=4, objects=15, territory="square:2", min_gap=0.22) != a


def test_gap_and_radius_range_hold():
    scenario = terraclean.generate(seed=1, objects=20, territory="circle:1", min_gap=0.22, radius=(0.02, 0.05))
    assert len(scenario.objects) == 20
    assert scenario.smallest_gap >= 0.22
    assert all(0.02 <= o.radius <= 0.05 for o in scenario.objects)


def test_matches_the_cli_byte_for_byte(cli, tmp_path):
    out = tmp_path / "g.json"
    subprocess.run(
        [cli, "generate", "--seed", "9", "--objects", "6", "--territory", "square:1.5", "--min-gap", "0.1",
         "--radius", "0.03:0.04", "-o", str(out)],
        check=True, capture_output=True,
    )
    python = terraclean.generate(seed=9, objects=6, territory="square:1.5", min_gap=0.1, radius=(0.03, 0.04))
    assert out.read_text() == python.to_json()


def test_impossible_packing_is_a_clear_error():
    with pytest.raises(terraclean.GeneratorError, match=r"cannot place object \d+ of 300"):
        terraclean.generate(objects=300, min_gap=0.22, max_attempts=500)


def test_bad_territory_spec():
    with pytest.raises(terraclean.GeneratorError, match="circle:RADIUS or square:SIDE"):
        terraclean.generate(territory="triangle:1")


@pytest.mark.parametrize("kwargs", [{"seed": -1}, {"objects": "3"}, {"objects": 2**40}, {"radius": (1, 2, 3)}])
def test_wrong_argument_types_name_the_argument(kwargs):
    (name,) = kwargs
    with pytest.raises(TypeError, match=name):
        terraclean.generate(**kwargs)
