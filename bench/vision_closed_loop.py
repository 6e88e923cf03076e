#!/usr/bin/env python3
"""The clean-up from the synthetic camera's pixels against ground-truth
perception, over the same seeds.

    .venv/bin/python bench/vision_closed_loop.py                  # Kegelring, 50 seeds
    .venv/bin/python bench/vision_closed_loop.py --seeds 10 --tilt 20 --noise 2
    .venv/bin/python bench/vision_closed_loop.py --layouts 50     # 50 random layouts, three cameras

Seed s turns the robot's start heading at random and nudges it by up to
2 cm, the same for both perceptions; with vision it also seeds the camera's
noise. Prints, per perception, the clearing rate (within the scenario's
time limit) and the median and largest simulated time to clear, the wall
time per run and the median real-time factor (simulated over wall time).
Runs two simulations at a time (they release the GIL), each on one core.

With --layouts N, layout s is terraclean.generate(seed=s, objects=6 to 9,
territory="circle:0.5", radius=0.035, robot_gap=0.02), the robot's marker
--marker-height above the floor, each run from ground truth, from pixels
through the default camera (30 frames a second, one frame of latency,
moderate noise, JPEG at 80) and through that camera tilted by --tilt
(default 20) degrees with noise --noise (default 2).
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


def layout(seed: int, marker_height: float) -> terraclean.Scenario:
    """Random layout `seed`: 6 to 9 cans of 3.5 cm in a circle of 0.5 m."""
    objects = 6 + random.Random(seed).randrange(4)
    scenario = terraclean.generate(seed=seed, objects=objects, territory="circle:0.5", radius=0.035,
                                   robot_gap=0.02, name=f"layout-{seed}")
    document = scenario.to_dict()
    document["robot"]["marker_height"] = marker_height
    return terraclean.Scenario.from_dict(document)


def report(label: str, runs: list[dict], truth: list[dict] | None = None) -> None:
    cleared = [r for r in runs if r["outcome"] == "cleared"]
    times = [r["sim_time"] for r in cleared] or [float("nan")]
    factor = statistics.median(r["sim_time"] / r["wall_time"] for r in runs)
    line = (f"{label:<28}{len(cleared):>5} of {len(runs):<4}{statistics.median(times):>11.1f} s"
            f"{max(times):>8.1f} s{statistics.median(r['wall_time'] for r in runs):>8.2f} s{factor:>9.0f}x")
    print(line)
    cleared_by_truth = {r["seed"] for r in truth or [] if r["outcome"] == "cleared"}
    for r in runs:
        if r["outcome"] != "cleared":
            note = " (ground truth clears it)" if r["seed"] in cleared_by_truth else ""
            print(f"  seed {r['seed']}: {r['outcome']} {r['reason']}{note}")


def main_layouts(args) -> int:
    scenarios = [layout(seed, args.marker_height) for seed in range(args.layouts)]
    cameras = {
        "truth": dict(perception="truth"),
        "vision": dict(perception="vision"),
        f"vision, tilt {args.tilt:g}, noise {args.noise:g}": dict(
            perception="vision", camera_tilt=math.radians(args.tilt), camera_noise=args.noise),
    }

    def simulate(job):
        label, seed = job
        run = terraclean.simulate(scenarios[seed], seed=seed, camera_jpeg=args.jpeg, camera_fps=args.fps,
                                  camera_latency=args.latency, **cameras[label])
        return {"camera": label, "seed": seed, "outcome": run.outcome, "reason": run.reason,
                "sim_time": run.sim_time, "wall_time": run.wall_time}

    jobs = [(label, seed) for label in cameras for seed in range(args.layouts)]
    with ThreadPoolExecutor(max_workers=args.workers) as pool:
        runs = list(tqdm(pool.map(simulate, jobs), total=len(jobs), desc="runs", unit="run"))

    print(f"{args.layouts} random layouts (6 to 9 cans in circle:0.5), marker {args.marker_height:g} m up, "
          f"camera {args.fps:g} frames/s, latency {args.latency}, JPEG {args.jpeg or 'off'}")
    print(f"{'perception':<28}{'cleared':>12}{'median time':>13}{'max time':>10}{'wall/run':>10}{'realtime':>10}")
    truth = [r for r in runs if r["camera"] == "truth"]
    for label in cameras:
        report(label, [r for r in runs if r["camera"] == label], truth)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(runs, out, indent=1)
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="kegelring", help="example name or file")
    parser.add_argument("--seeds", type=int, default=50, help="seeds 0..N-1")
    parser.add_argument("--layouts", type=int, default=0,
                        help="instead: N random layouts, from truth and two cameras")
    parser.add_argument("--tilt", type=float, default=None,
                        help="camera tilt from vertical [deg] (default 0; 20 for the layouts' second camera)")
    parser.add_argument("--noise", type=float, default=None,
                        help="camera noise, 0 clean, 1 moderate (default 1; 2 for the layouts' second camera)")
    parser.add_argument("--fps", type=float, default=30.0, help="camera frames per simulated second")
    parser.add_argument("--latency", type=int, default=1, help="camera latency [frames]")
    parser.add_argument("--jpeg", type=int, default=80, help="JPEG quality of the frames, 0 none")
    parser.add_argument("--marker-height", type=float, default=0.1,
                        help="with --layouts: the robot's marker above the floor [m]")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--json", metavar="FILE", help="also write every run's outcome and times as JSON")
    args = parser.parse_args()
    if args.layouts:
        args.tilt = 20.0 if args.tilt is None else args.tilt
        args.noise = 2.0 if args.noise is None else args.noise
        return main_layouts(args)
    args.tilt = 0.0 if args.tilt is None else args.tilt
    args.noise = 1.0 if args.noise is None else args.noise

    base = terraclean.Scenario.load(args.scenario)
    scenarios = [started(base, seed) for seed in range(args.seeds)]

    def simulate(job):
        perception, seed = job
        run = terraclean.simulate(scenarios[seed], seed=seed, perception=perception,
                                  camera_tilt=math.radians(args.tilt), camera_noise=args.noise,
                                  camera_jpeg=args.jpeg, camera_fps=args.fps, camera_latency=args.latency)
        return {"perception": perception, "seed": seed, "outcome": run.outcome, "reason": run.reason,
                "sim_time": run.sim_time, "wall_time": run.wall_time}

    jobs = [(perception, seed) for perception in ("truth", "vision") for seed in range(args.seeds)]
    with ThreadPoolExecutor(max_workers=args.workers) as pool:
        runs = list(tqdm(pool.map(simulate, jobs), total=len(jobs), desc="runs", unit="run"))

    print(f"{base.name}: {args.seeds} seeds, camera tilt {args.tilt:g} deg, noise {args.noise:g}, "
          f"{args.fps:g} frames/s, latency {args.latency}, JPEG {args.jpeg or 'off'}")
    print(f"{'perception':<28}{'cleared':>12}{'median time':>13}{'max time':>10}{'wall/run':>10}{'realtime':>10}")
    truth = [r for r in runs if r["perception"] == "truth"]
    for perception in ("truth", "vision"):
        report(perception, [r for r in runs if r["perception"] == perception], truth)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(runs, out, indent=1)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
