#!/usr/bin/env python3
"""The clean-up from the synthetic camera's pixels against ground-truth
perception, over the same seeds.

    .venv/bin/python bench/vision_closed_loop.py                  # Kegelring, 50 seeds
    .venv/bin/python bench/vision_closed_loop.py --seeds 10 --tilt 20 --noise 2

Seed s turns the robot's start heading at random and nudges it by up to
2 cm, the same for both perceptions; with vision it also seeds the camera's
noise. Prints, per perception, the clearing rate (within the scenario's
time limit) and the median and largest simulated time to clear, and the
wall time per run. Runs two simulations at a time (they release the GIL).
"""

from __future__ import annotations

import argparse
import json
import math
import random
import statistics
from concurrent.futures import ThreadPoolExecutor

import terraclean

try:
    from tqdm import tqdm
except ImportError:  # progress is optional
    def tqdm(iterable, **_):
        return iterable


def started(scenario: terraclean.Scenario, seed: int) -> terraclean.Scenario:
    """`scenario` with the robot's start pose jittered by `seed`."""
    rng = random.Random(seed)
    document = scenario.to_dict()
    x, y, _ = document["robot"]["pose"]
    angle, distance = rng.uniform(0, 2 * math.pi), rng.uniform(0, 0.02)
    document["robot"]["pose"] = [x + distance * math.cos(angle), y + distance * math.sin(angle),
                                 rng.uniform(-math.pi, math.pi)]
    return terraclean.Scenario.from_dict(document)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="kegelring", help="example name or file")
    parser.add_argument("--seeds", type=int, default=50, help="seeds 0..N-1")
    parser.add_argument("--tilt", type=float, default=0.0, help="camera tilt from vertical [deg]")
    parser.add_argument("--noise", type=float, default=1.0, help="camera noise, 0 clean, 1 moderate")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--json", metavar="FILE", help="also write every run's outcome and times as JSON")
    args = parser.parse_args()

    base = terraclean.Scenario.load(args.scenario)
    scenarios = [started(base, seed) for seed in range(args.seeds)]

    def simulate(job):
        perception, seed = job
        run = terraclean.simulate(scenarios[seed], seed=seed, perception=perception,
                                  camera_tilt=math.radians(args.tilt), camera_noise=args.noise)
        return {"perception": perception, "seed": seed, "outcome": run.outcome, "reason": run.reason,
                "sim_time": run.sim_time, "wall_time": run.wall_time}

    jobs = [(perception, seed) for perception in ("truth", "vision") for seed in range(args.seeds)]
    with ThreadPoolExecutor(max_workers=args.workers) as pool:
        runs = list(tqdm(pool.map(simulate, jobs), total=len(jobs), desc="runs", unit="run"))

    print(f"{base.name}: {args.seeds} seeds, camera tilt {args.tilt:g} deg, noise {args.noise:g}")
    print(f"{'perception':<11}{'cleared':>12}{'median time':>13}{'max time':>10}{'wall/run':>10}")
    for perception in ("truth", "vision"):
        mine = [r for r in runs if r["perception"] == perception]
        cleared = [r for r in mine if r["outcome"] == "cleared"]
        times = [r["sim_time"] for r in cleared] or [float("nan")]
        print(f"{perception:<11}{len(cleared):>5} of {len(mine):<4}{statistics.median(times):>11.1f} s"
              f"{max(times):>8.1f} s{statistics.median(r['wall_time'] for r in mine):>8.2f} s")
        for r in mine:
            if r["outcome"] != "cleared":
                print(f"  seed {r['seed']}: {r['outcome']} {r['reason']}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(runs, out, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
