"""terraclean.distributions: the training and held-out layout distributions of the learned policies."""

from __future__ import annotations

import subprocess
import sys

import pytest

import terraclean
from terraclean import _core, distributions


def test_importing_it_imports_no_learning_library():
    code = ("import sys, terraclean.distributions; "
            "heavy = [m for m in ('torch', 'stable_baselines3', 'sb3_contrib') if m in sys.modules]; "
            "assert not heavy, heavy")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)


def test_the_default_radius_is_the_cores():
    assert distributions.MANEUVER_RADIUS == _core.DEFAULT_MANEUVER_RADIUS
    assert distributions.DEFAULT_DISTRIBUTION["maneuver_radius"] == _core.DEFAULT_MANEUVER_RADIUS


def test_gap_mix_draws_follow_their_definition():
    draws = distributions.gap_mix_draws(12)
    assert len(draws) == 12
    seeds = [draw["seed"] for draw in draws]
    assert seeds == sorted(set(seeds)) and seeds[0] == 0
    two_r_mr = 2 * distributions.MANEUVER_RADIUS
    for draw in draws:
        assert draw["objects"] == 3 + draw["seed"] % 6
        assert 0.25 <= draw["gap_fraction"] <= 2.0
        scenario = draw["scenario"]
        assert len(scenario.objects) == draw["objects"]
        assert scenario.robot.maneuver_radius == distributions.MANEUVER_RADIUS
        assert scenario.smallest_gap >= round(draw["gap_fraction"] * two_r_mr, 4) - 1e-9
    again = distributions.gap_mix_draws(12)
    assert [d["scenario"].to_dict() for d in again] == [d["scenario"].to_dict() for d in draws]


def test_bad_gap_mix_is_refused():
    with pytest.raises(ValueError, match="bad gap-mix"):
        distributions.gap_mix_draws(3, objects=(5, 4))
    with pytest.raises(ValueError, match="bad gap-mix"):
        distributions.gap_mix_draws(0)


def test_held_out_layouts_are_not_the_training_pool():
    recorded = dict(distributions.DEFAULT_DISTRIBUTION, pool=20)
    pool = distributions.distribution_kwargs(recorded)["scenario"]
    held_out = distributions.distribution_kwargs(recorded, held_out=True, count=5)["scenario"]
    assert len(pool) == 20 and len(held_out) == 5
    expected = distributions.gap_mix_scenarios(5, first_seed=distributions.HELD_OUT_FIRST_SEED)
    assert [s.to_dict() for s in held_out] == [s.to_dict() for s in expected]
    pool_layouts = {s.to_json() for s in pool}
    assert not any(s.to_json() in pool_layouts for s in held_out)


def test_recorded_scenario_and_generator_pass_through():
    assert distributions.distribution_kwargs({"kind": "scenario", "scenario": "kegelring"}) == {"scenario": "kegelring"}
    generator = {"objects": 4, "min_gap": 0.05}
    kwargs = distributions.distribution_kwargs({"kind": "generator", "generator": generator})
    assert kwargs == {"generator": generator} and kwargs["generator"] is not generator
    with pytest.raises(ValueError, match="unknown training distribution"):
        distributions.distribution_kwargs({"kind": "nothing"})


def test_the_mixture_is_its_gap_mix_pool_then_its_sweeps():
    pytest.importorskip("pandas")  # the sweeps live in terraclean.experiments
    recorded = {"kind": "mixture", "gap_mix": dict(distributions.MIXTURE_DISTRIBUTION["gap_mix"], pool=4),
                "sweeps": {"clutter": 1}, "first_seed": 0}
    scenarios = distributions.mixture_scenarios(recorded)
    gap_mix = distributions.gap_mix_scenarios(4)
    assert [s.to_dict() for s in scenarios[:4]] == [s.to_dict() for s in gap_mix]
    assert len(scenarios) > 4
    assert all(isinstance(s, terraclean.Scenario) for s in scenarios)
    thinned = distributions.distribution_kwargs(recorded, count=3)["scenario"]
    assert len(thinned) == 3
