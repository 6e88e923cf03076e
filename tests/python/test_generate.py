"""terraclean.generate: valid, deterministic, and the same as the CLI."""

from __future__ import annotations

import math
import subprocess

import pytest

import terraclean
from terraclean import _core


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


# -- layouts: the paper's failure cases ---------------------------------------

R_MR = _core.DEFAULT_MANEUVER_RADIUS  # terraclean.generate's robot [m]


def _edge_gap(a, b) -> float:
    return math.dist(a.position, b.position) - a.radius - b.radius


def test_ring_keywords():
    scenario = terraclean.generate(seed=2, layout="ring", objects=12, ring_gap=0.055, territory="circle:0.6",
                                   robot_gap=0.02, inside=2)
    assert scenario.name == "generated-ring-circle:0.6-n12-in2-gap0.055-seed2"
    ring, inside = scenario.objects[:12], scenario.objects[12:]
    assert len(inside) == 2
    for can, neighbour in zip(ring, ring[1:] + ring[:1]):
        assert _edge_gap(can, neighbour) == pytest.approx(0.055, abs=2 * 0.002 + 2e-4)
    centre = [sum(c.position[i] for c in ring) / 12 for i in (0, 1)]
    radius = (0.07 + 0.055) / (2 * math.sin(math.pi / 12))
    robot = scenario.robot.pose[:2]
    assert math.dist(robot, centre) > radius + 0.035 + R_MR
    assert all(math.dist(o.position, centre) + o.radius < radius - 0.035 + 0.005 for o in inside)
    assert all(math.dist(robot, o.position) >= R_MR + 0.02 + o.radius for o in scenario.objects)


def test_ring_radius_and_robot_inside():
    scenario = terraclean.generate(seed=1, layout="ring", objects=10, ring_radius=0.3, robot_side="inside",
                                   jitter=0.0, territory="circle:0.6")
    ring = scenario.objects
    centre = [sum(c.position[i] for c in ring) / 10 for i in (0, 1)]
    assert all(math.dist(c.position, centre) == pytest.approx(0.3, abs=2e-4) for c in ring)
    assert math.dist(scenario.robot.pose[:2], centre) + R_MR <= 0.3 - 0.035


def test_cluster_keywords():
    scenario = terraclean.generate(seed=4, layout="cluster", clusters=2, cluster_size=6, gap_fraction=0.3,
                                   against_line=True, territory="circle:0.75", robot_gap=0.02)
    assert scenario.name == "generated-cluster-circle:0.75-n2x6-fraction0.3-line-seed4"
    assert len(scenario.objects) == 12
    pitch = 0.07 + 0.3 * 2 * R_MR
    for first in (0, 6):
        cluster = scenario.objects[first:first + 6]
        for can in cluster:
            assert any(abs(math.dist(can.position, other.position) - pitch) < 2e-4 for other in cluster if other is not can)
        line_gaps = [-(scenario.territory.signed_distance(*c.position) + c.radius) for c in cluster]
        assert min(line_gaps) >= 0.001 and min(line_gaps) <= 0.003
    assert scenario.smallest_gap == pytest.approx(pitch - 0.07, abs=2e-4)


def test_layouts_are_deterministic():
    for kwargs in ({"layout": "ring", "objects": 9, "inside": 1}, {"layout": "cluster", "cluster_size": 7}):
        a = terraclean.generate(seed=8, **kwargs)
        assert terraclean.generate(seed=8, **kwargs).to_json() == a.to_json()
        assert terraclean.generate(seed=9, **kwargs) != a


@pytest.mark.parametrize(
    "kwargs, message",
    [
        ({"layout": "cluster", "gap_fraction": -1}, r"^gap-fraction: must be > 0 and <= 1e6, got -1$"),
        ({"layout": "ring", "ring_gap": 0.1, "ring_radius": 0.3}, r"^ring-gap and ring-radius: give one or the other"),
        ({"layout": "ring", "ring_gap": -0.1}, r"^ring-gap: must be >= 0"),
        ({"layout": "ring", "ring_radius": 0.05, "objects": 12}, r"^ring-radius: a ring of 12 cans .* needs a radius"),
        ({"layout": "ring", "objects": 2}, r"^objects: a ring needs at least 3 cans, got 2"),
        ({"layout": "hexagonal"}, r'^layout: must be uniform, ring or cluster, got "hexagonal"'),
        ({"layout": "ring", "robot_side": "left"}, r"^robot-side: must be outside or inside"),
        ({"ring_gap": 0.1}, r"^ring-gap: only applies to layout ring, got layout uniform"),
        ({"layout": "ring", "clusters": 2}, r"^clusters: only applies to layout cluster, got layout ring"),
        ({"layout": "cluster", "against_line": True, "boundary_gap": 0.1}, r"^boundary-gap: must be <= 0.001 m"),
        ({"layout": "ring", "objects": 14, "ring_gap": 0.1, "territory": "circle:0.4"},
         r"^ring: a ring of 14 cans with ring-gap 0.1 m has radius 0.382 m and does not fit in circle:0.4"),
        ({"layout": "cluster", "cluster_size": 40, "gap_fraction": 1, "max_attempts": 200},
         r"^cannot place cluster 1 of 1"),
    ],
)
def test_layout_errors_name_the_option(kwargs, message):
    with pytest.raises(terraclean.GeneratorError, match=message) as error:
        terraclean.generate(**kwargs)
    assert isinstance(error.value, ValueError)


def test_layout_argument_types():
    with pytest.raises(TypeError, match="against_line"):
        terraclean.generate(layout="cluster", against_line=1)
    with pytest.raises(TypeError, match="inside"):
        terraclean.generate(layout="ring", inside=1.5)


@pytest.mark.parametrize(
    "flags, kwargs",
    [
        (["--layout", "ring", "--objects", "11", "--ring-gap", "0.08", "--inside", "2", "--jitter", "0.001",
          "--territory", "circle:0.6"],
         {"layout": "ring", "objects": 11, "ring_gap": 0.08, "inside": 2, "jitter": 0.001, "territory": "circle:0.6"}),
        (["--layout", "ring", "--objects", "9", "--ring-radius", "0.3", "--robot-side", "inside", "--territory",
          "circle:0.6"],
         {"layout": "ring", "objects": 9, "ring_radius": 0.3, "robot_side": "inside", "territory": "circle:0.6"}),
        (["--layout", "cluster", "--clusters", "2", "--cluster-size", "6", "--gap-fraction", "0.3", "--against-line",
          "--territory", "square:1.4"],
         {"layout": "cluster", "clusters": 2, "cluster_size": 6, "gap_fraction": 0.3, "against_line": True,
          "territory": "square:1.4"}),
    ],
)
def test_layout_flags_match_the_python_arguments(cli, tmp_path, flags, kwargs):
    out = tmp_path / "g.json"
    subprocess.run([cli, "generate", "--seed", "5", *flags, "-o", str(out)], check=True, capture_output=True)
    assert out.read_text() == terraclean.generate(seed=5, **kwargs).to_json()


@pytest.mark.parametrize(
    "flags, option",
    [
        (["--layout", "spiral"], "layout"),
        (["--layout", "cluster", "--gap-fraction", "0"], "gap-fraction"),
        (["--layout", "ring", "--ring-gap", "0.1", "--ring-radius", "0.3"], "ring-gap and ring-radius"),
        (["--layout", "ring", "--robot-side", "above"], "robot-side"),
        (["--against-line"], "against-line"),
        (["--layout", "cluster", "--clusters", "0"], "clusters"),
    ],
)
def test_bad_layout_flags_exit_2_naming_the_option(cli, flags, option):
    result = subprocess.run([cli, "generate", *flags], capture_output=True, text=True)
    assert result.returncode == 2, result.stderr
    assert f"terraclean generate: {option}:" in result.stderr


def test_the_hard_sweep_generates_for_every_seed():
    from terraclean.experiments import sweep

    descriptions = sweep("hard")
    assert 10 <= len(descriptions) <= 16
    assert {d["layout"] for d in descriptions} == {"ring", "cluster"}
    for description in descriptions:
        for seed in range(50):
            scenario = terraclean.generate(seed=seed, **description)  # no GeneratorError
            assert scenario.objects, (description, seed)


def test_the_hard_sweep_defeats_algorithm_3():
    """The sweep's point: the paper's planner cannot clear these layouts."""
    from terraclean.experiments import sweep

    for description in sweep("hard"):
        outcomes = [terraclean.plan(terraclean.generate(seed=seed, **description)).outcome for seed in range(5)]
        assert outcomes.count("impossible") >= 4, (description, outcomes)
