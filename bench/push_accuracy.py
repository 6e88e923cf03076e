#!/usr/bin/env python3
"""How far pushed objects end from their corridor axis, in simulation.

    .venv/bin/python bench/push_accuracy.py [--seeds 40]

For one object at a random place in the 1 m ring (a can, then a 5 cm box at
varying angles), plans the push, runs the closed loop, and measures the
distance of the object's final centre from the planned axis. Prints the
median and the largest lateral error per shape, and how many were cleared.
"""

from __future__ import annotations

import argparse
import math
import statistics

import terraclean
from terraclean import _core


def lateral_error(scenario: terraclean.Scenario) -> tuple[float, str]:
    push = terraclean.plan(scenario).pushes[0]
    cx, cy = scenario.objects[0].position
    ux, uy = math.cos(push.direction), math.sin(push.direction)
    run = terraclean.simulate(scenario)
    fx, fy = run.objects[0]["final_position"]
    return abs(ux * (fy - cy) - uy * (fx - cx)), run.outcome


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=40)
    args = parser.parse_args()
    for shape in ("circle", "box"):
        errors, cleared = [], 0
        for seed in range(1, args.seeds + 1):
            document = terraclean.generate(
                seed=seed, objects=1, territory="circle:0.5", min_gap=2 * _core.DEFAULT_MANEUVER_RADIUS, boundary_gap=0.1
            ).to_dict()
            if shape == "box":
                document["objects"][0].update(shape="box", size=[0.05, 0.05], angle=0.3 * seed, radius=0.0355)
            error, outcome = lateral_error(terraclean.Scenario.from_dict(document))
            errors.append(error)
            cleared += outcome == "cleared"
        print(f"{shape:6}: cleared {cleared} of {args.seeds}; lateral error median "
              f"{1000 * statistics.median(errors):.1f} mm, max {1000 * max(errors):.1f} mm")


if __name__ == "__main__":
    main()
