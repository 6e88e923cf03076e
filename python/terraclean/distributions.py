"""The training and held-out layout distributions of the learned policies.

A model file records the distribution it was trained on (``training.distribution``
in its ``terraclean.json``); ``distribution_kwargs`` turns such a record into
the env's ``scenario=`` or ``generator=`` arguments, for the training pool or
for held-out layouts of the same distribution (generator seeds from
``HELD_OUT_FIRST_SEED`` on). Distances are in metres.

- ``gap-mix`` (``DEFAULT_DISTRIBUTION``, ``gap_mix_draws``): 3 to 8 objects on
  the 0.5 m circle, their smallest gap 0.25 to 2 times 2 R_MR.
- ``mixture`` (``MIXTURE_DISTRIBUTION``): a gap-mix pool, then the ``hard``
  and ``clutter`` sweeps' layouts (docs/learning.md).
- ``scenario`` and ``generator``: one scenario, or ``terraclean.generate``'s
  arguments, as given to ``python -m terraclean train``.

Importing this module imports neither torch nor Stable-Baselines3.
"""

from __future__ import annotations

from typing import Any, Sequence

from terraclean import _core

__all__ = [
    "DEFAULT_DISTRIBUTION",
    "HELD_OUT_FIRST_SEED",
    "MANEUVER_RADIUS",
    "MIXTURE_DISTRIBUTION",
    "distribution_kwargs",
    "gap_mix_draws",
    "gap_mix_scenarios",
    "mixture_scenarios",
]

# The default training distribution ("gap-mix"): pool scenarios drawn by generator seeds 0, 1, ...
MANEUVER_RADIUS = _core.DEFAULT_MANEUVER_RADIUS  # R_MR [m], the C++ robot's default
DEFAULT_DISTRIBUTION: dict[str, Any] = {
    "kind": "gap-mix",
    "objects": [3, 8],             # inclusive range of object counts
    "gap_fraction": [0.25, 2.0],   # smallest edge-to-edge gap / (2 R_MR)
    "maneuver_radius": MANEUVER_RADIUS,
    "territory": "circle:0.5",
    "pool": 4096,                  # scenarios in the training pool
    "first_seed": 0,               # generator seeds first_seed, first_seed + 1, ...
}
# The "mixture" distribution (--distribution mixture): easy, hard and cluttered layouts together,
# for TerritoryCleaningMacro-v1: a gap-mix pool, and generator seeds of the named sweeps' scenarios.
MIXTURE_DISTRIBUTION: dict[str, Any] = {
    "kind": "mixture",
    "gap_mix": {k: v for k, v in DEFAULT_DISTRIBUTION.items() if k != "kind"} | {"pool": 1024},
    "sweeps": {"hard": 48, "clutter": 256},  # sweep -> seeds per scenario of the sweep
    "first_seed": 0,                          # sweep scenarios' generator seeds first_seed, first_seed + 1, ...
}
# Generator seeds from here on are never in a training pool of the default size: held-out scenarios.
HELD_OUT_FIRST_SEED = 1_000_000
_GOLDEN = 0.6180339887498949


def gap_mix_draws(
    count: int,
    *,
    first_seed: int = 0,
    objects: Sequence[int] = (3, 8),
    gap_fraction: Sequence[float] = (0.25, 2.0),
    maneuver_radius: float = MANEUVER_RADIUS,
    territory: str = "circle:0.5",
) -> list[dict[str, Any]]:
    """``count`` draws of the gap-mix distribution, from generator seeds ``first_seed`` on.

    Generator seed s asks ``terraclean.generate`` for ``objects[0] + s mod
    (objects[1] - objects[0] + 1)`` objects whose smallest gap is
    ``f * 2 * maneuver_radius``, f running through ``gap_fraction`` by the
    golden-ratio sequence (s * 0.618... mod 1, evenly spread and the same on
    every machine). Seeds whose objects cannot be packed (many objects with a
    wide gap) are skipped, so wide gaps come with fewer objects. Each draw is
    a dict: ``seed``, ``objects``, ``gap_fraction``, ``scenario``.
    """
    import terraclean

    low, high = int(objects[0]), int(objects[1])
    f_low, f_high = float(gap_fraction[0]), float(gap_fraction[1])
    if count < 1 or low < 1 or high < low or f_low < 0 or f_high < f_low:
        raise ValueError(f"bad gap-mix distribution: count {count}, objects {objects}, gap_fraction {gap_fraction}")
    draws = []
    seed = int(first_seed)
    while len(draws) < count:
        n = low + seed % (high - low + 1)
        f = f_low + (f_high - f_low) * ((seed * _GOLDEN) % 1.0)
        try:
            scenario = terraclean.generate(
                seed=seed, objects=n, territory=territory, min_gap=round(f * 2 * maneuver_radius, 4),
                maneuver_radius=maneuver_radius, max_attempts=500)
        except terraclean.GeneratorError:
            scenario = None
        if scenario is not None:
            draws.append({"seed": seed, "objects": n, "gap_fraction": f, "scenario": scenario})
        seed += 1
    return draws


def gap_mix_scenarios(count: int, **distribution: Any) -> list:
    """The scenarios of ``gap_mix_draws(count, **distribution)``."""
    return [draw["scenario"] for draw in gap_mix_draws(count, **distribution)]


def distribution_kwargs(distribution: dict[str, Any], *, held_out: bool = False, count: int | None = None) -> dict:
    """The env keyword arguments (``scenario=`` or ``generator=``) for a recorded training distribution.

    ``held_out=True`` gives gap-mix scenarios from ``HELD_OUT_FIRST_SEED`` on
    (``count`` of them, default the pool size), never in the training pool;
    for a mixture, its parts from those seeds (``count`` of them, spread
    evenly over the parts, default all).
    """
    kind = distribution.get("kind")
    if kind == "gap-mix":
        first = HELD_OUT_FIRST_SEED if held_out else distribution["first_seed"]
        return {"scenario": gap_mix_scenarios(
            count or distribution["pool"], first_seed=first, objects=distribution["objects"],
            gap_fraction=distribution["gap_fraction"], maneuver_radius=distribution["maneuver_radius"],
            territory=distribution["territory"])}
    if kind == "mixture":
        scenarios = mixture_scenarios(distribution, held_out=held_out)
        if count is not None and count < len(scenarios):
            scenarios = [scenarios[i * len(scenarios) // count] for i in range(count)]
        return {"scenario": scenarios}
    if kind == "scenario":
        return {"scenario": distribution["scenario"]}
    if kind == "generator":
        return {"generator": dict(distribution["generator"])}
    raise ValueError(f"unknown training distribution {distribution!r}")


def mixture_scenarios(distribution: dict[str, Any], *, held_out: bool = False) -> list:
    """The scenarios of a "mixture" distribution: its gap-mix pool, then for each
    sweep each of its generated scenarios at ``seeds`` generator seeds (from
    ``first_seed``, or ``HELD_OUT_FIRST_SEED`` when ``held_out``; seeds the
    generator cannot pack are skipped)."""
    import terraclean
    from terraclean.experiments import sweep

    gap_mix = dict(distribution["gap_mix"])
    pool = gap_mix.pop("pool")
    first = HELD_OUT_FIRST_SEED if held_out else gap_mix.pop("first_seed")
    gap_mix.pop("first_seed", None)
    scenarios = gap_mix_scenarios(pool, first_seed=first, **gap_mix)
    sweep_first = HELD_OUT_FIRST_SEED if held_out else int(distribution["first_seed"])
    for name, seeds in distribution["sweeps"].items():
        for arguments in sweep(name):
            if "scenario" in arguments:
                scenarios.append(terraclean.Scenario.load(arguments["scenario"]))
                continue
            for seed in range(sweep_first, sweep_first + int(seeds)):
                try:
                    scenarios.append(terraclean.generate(seed=seed, **arguments))
                except terraclean.GeneratorError:
                    continue
    return scenarios
