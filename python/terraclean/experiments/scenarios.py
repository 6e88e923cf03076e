"""What ``evaluate(scenarios=...)`` accepts, made into ScenarioSpecs.

- a sweep name (``"gap"``; see ``terraclean.experiments.sweeps()``),
- a built-in example name (``"kegelring"``) or a scenario file's path,
- a ``terraclean.Scenario`` (sent to workers as its JSON text),
- a dict of ``terraclean.generate``'s keyword arguments (without ``seed``),
  or ``{"scenario": NAME_OR_PATH}``,
- or a list of any of these.
"""

from __future__ import annotations

import inspect
import json
import math
import os
from dataclasses import dataclass
from typing import Any, Iterable, Union

import terraclean
from terraclean.experiments import sweeps as _sweeps
from terraclean.experiments.labels import require_unique

__all__ = ["ScenarioSpec", "resolve", "GENERATOR_ARGUMENTS"]

ScenariosLike = Union[
    str, "os.PathLike[str]", dict, "terraclean.Scenario", Iterable[Union[str, "os.PathLike[str]", dict, "terraclean.Scenario"]]
]

# terraclean.generate's keyword arguments and defaults; the episode gives the seed.
_SIGNATURE = inspect.signature(terraclean.generate).parameters
GENERATOR_ARGUMENTS: dict[str, Any] = {name: p.default for name, p in _SIGNATURE.items() if name != "seed"}


@dataclass(frozen=True)
class ScenarioSpec:
    """One scenario of a study: a fixed file or example, or generator arguments."""

    label: str                          # the table's "scenario" column
    key: str                            # canonical text; episode seeds derive from it
    scenario: str | None = None         # fixed: what Scenario.load takes
    generator: tuple[tuple[str, Any], ...] | None = None  # generated: generate's arguments
    document: str | None = None         # given: a Scenario's JSON text

    def env_kwargs(self) -> dict[str, Any]:
        """The scenario arguments of the env's constructor."""
        if self.generator is not None:
            return {"scenario": None, "generator": dict(self.generator)}
        if self.document is not None:
            return {"scenario": terraclean.Scenario.from_json(self.document)}
        return {"scenario": self.scenario}

    def columns(self) -> dict[str, Any]:
        """The scenario's parameter columns (NaN/None where not generated)."""
        if self.generator is None:
            return {
                "layout": None,
                "objects": None,
                "territory": None,
                "min_gap": math.nan,
                "radius_min": math.nan,
                "radius_max": math.nan,
                "boundary_gap": math.nan,
                "robot_gap": math.nan,
                "maneuver_radius": math.nan,
                "gap_fraction": math.nan,
            }
        arguments = {**GENERATOR_ARGUMENTS, **dict(self.generator)}
        radius = arguments["radius"]
        low, high = (radius, radius) if not isinstance(radius, (tuple, list)) else radius
        r_mr = float(arguments["maneuver_radius"])
        return {
            "layout": str(arguments["layout"]),
            "objects": _object_count(arguments),
            "territory": str(arguments["territory"]),
            "min_gap": float(arguments["min_gap"]),
            "radius_min": float(low),
            "radius_max": float(high),
            "boundary_gap": float(arguments["boundary_gap"]),
            "robot_gap": float(arguments["robot_gap"]),
            "maneuver_radius": r_mr,
            "gap_fraction": round(_layout_gap(arguments, float(high)) / (2.0 * r_mr), 6),
        }


def _object_count(arguments: dict[str, Any]) -> int:
    """The objects the generator places."""
    if arguments["layout"] == "cluster":
        return int(arguments["clusters"]) * int(arguments["cluster_size"])
    if arguments["layout"] == "ring":
        return int(arguments["objects"]) + int(arguments["inside"])
    return int(arguments["objects"])


def _layout_gap(arguments: dict[str, Any], radius_max: float) -> float:
    """The edge gap the layout sets between neighbouring objects [m]: min_gap
    (uniform), the ring's gap, or the gap within a cluster."""
    if arguments["layout"] == "cluster":
        return float(arguments["gap_fraction"]) * 2.0 * float(arguments["maneuver_radius"])
    if arguments["layout"] == "ring":
        if arguments["ring_radius"] is not None:
            count = int(arguments["objects"])
            return 2.0 * float(arguments["ring_radius"]) * math.sin(math.pi / count) - 2.0 * radius_max
        return float(arguments["ring_gap"] if arguments["ring_gap"] is not None else terraclean._core.DEFAULT_RING_GAP)
    return float(arguments["min_gap"])


def _fixed(name: Any, label: str | None = None) -> ScenarioSpec:
    text = os.fspath(name)
    if text in terraclean.examples():
        target = text
    elif os.path.exists(text):
        # Workers may run elsewhere (Ray): give them the absolute path.
        target = os.path.abspath(text)
    else:
        raise ValueError(
            f"unknown scenario {text!r}: not a sweep ({', '.join(_sweeps.SWEEPS)}), "
            f"not a built-in example ({', '.join(terraclean.examples())}) and not an existing file"
        )
    terraclean.Scenario.load(target)  # a broken file fails here, before any work starts
    label = text if label is None else label
    return ScenarioSpec(label=label, key=json.dumps({"scenario": label}), scenario=target)


def _given(scenario: "terraclean.Scenario") -> ScenarioSpec:
    """A Scenario object, labelled by its name (from which its episode seeds
    derive), sent to workers as its JSON text."""
    label = scenario.name or "scenario"
    return ScenarioSpec(label=label, key=json.dumps({"scenario": label}), document=scenario.to_json())


def _generated(arguments: dict[str, Any]) -> ScenarioSpec:
    unknown = sorted(set(arguments) - set(GENERATOR_ARGUMENTS))
    if unknown:
        raise ValueError(
            f"unknown generator argument(s) {', '.join(map(repr, unknown))} in {arguments!r}; "
            f"terraclean.generate takes {', '.join(GENERATOR_ARGUMENTS)} (the episode gives seed)"
        )
    if "seed" in arguments:
        raise ValueError(f"a scenario's generator arguments must not hold 'seed' (each episode draws one): {arguments!r}")
    ordered = tuple(
        (name, list(arguments[name]) if isinstance(arguments[name], tuple) else arguments[name])
        for name in GENERATOR_ARGUMENTS
        if name in arguments
    )
    try:
        terraclean.generate(seed=0, **dict(ordered))
    except terraclean.GeneratorError as error:
        # A packing that fails for one seed may work for another; a bad value never does.
        if "cannot place" not in str(error):
            raise ValueError(f"bad generator arguments {arguments!r}: {error}") from None
    except TypeError as error:
        raise ValueError(f"bad generator arguments {arguments!r}: {error}") from None
    label = " ".join(f"{name}={_text(value)}" for name, value in ordered) or "generated"
    key = json.dumps(dict(ordered), sort_keys=True)
    return ScenarioSpec(label=label, key=key, generator=ordered)


def _text(value: Any) -> str:
    if isinstance(value, (list, tuple)):
        return ":".join(_text(v) for v in value)
    return f"{value:g}" if isinstance(value, float) else str(value)


def _one(item: Any) -> list[ScenarioSpec]:
    if isinstance(item, terraclean.Scenario):
        return [_given(item)]
    if isinstance(item, dict):
        if "scenario" in item:
            extra = set(item) - {"scenario"}
            if extra:
                raise ValueError(f"a fixed scenario takes no other keys, got {sorted(extra)} in {item!r}")
            return [_fixed(item["scenario"])]
        return [_generated(item)]
    if isinstance(item, (str, os.PathLike)):
        text = os.fspath(item)
        if text in _sweeps.SWEEPS:
            return [spec for entry in _sweeps.sweep(text) for spec in _one(entry)]
        return [_fixed(text)]
    raise TypeError(
        "a scenario must be a sweep name, an example name, a path, a terraclean.Scenario or a dict of "
        f"generator arguments, got {item!r}"
    )


def resolve(scenarios: ScenariosLike) -> list[ScenarioSpec]:
    """The ScenarioSpecs of ``scenarios``, in order; duplicates are an error."""
    single = (str, os.PathLike, dict, terraclean.Scenario)
    items = [scenarios] if isinstance(scenarios, single) else list(scenarios)
    specs = [spec for item in items for spec in _one(item)]
    if not specs:
        raise ValueError("scenarios names no scenario")
    require_unique([spec.label for spec in specs], "scenario(s)")
    return specs
