#!/usr/bin/env python3
"""How often the closed loop clears generated scenarios that meet the paper's
sufficient condition (gaps >= 2 R_MR between objects and from the line).

    .venv/bin/python bench/sim_clear_rate.py                 # 200 seeds
    .venv/bin/python bench/sim_clear_rate.py --seeds 50 --objects 8 --json rate.json

Prints the clearance rate and, for every seed that is not cleared, the
outcome and its reason. Exit status 0 when every seed is cleared, 1 if not.
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys

import terraclean
from terraclean import _core

try:
    from tqdm import tqdm
except ImportError:  # progress is optional
    def tqdm(iterable, **_):
        return iterable


TWO_R_MR = 2 * _core.DEFAULT_MANEUVER_RADIUS  # the paper's sufficient gap [m], for generate's robot


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=200, help="scenarios to run (seeds 1..N)")
    parser.add_argument("--objects", type=int, default=8, help="objects per scenario")
    parser.add_argument("--territory", default="circle:0.9", help="territory spec, as for terraclean generate")
    parser.add_argument("--time-limit", type=float, help="simulated seconds allowed (default: the scenario's, 120)")
    parser.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    args = parser.parse_args()

    failures = []
    sim_times = []
    wall_times = []
    for seed in tqdm(range(1, args.seeds + 1), desc="runs", unit="run"):
        scenario = terraclean.generate(
            seed=seed, objects=args.objects, territory=args.territory, min_gap=TWO_R_MR, boundary_gap=TWO_R_MR
        )
        if args.time_limit is not None:
            document = scenario.to_dict()
            document["time_limit"] = args.time_limit
            scenario = terraclean.Scenario.from_dict(document)
        run = terraclean.simulate(scenario, seed=seed)
        sim_times.append(run.sim_time)
        wall_times.append(run.wall_time)
        if run.outcome != "cleared":
            left = [o["id"] for o in run.objects if not o["removed"]]
            failures.append({"seed": seed, "outcome": run.outcome, "reason": run.reason, "left": left})

    cleared = args.seeds - len(failures)
    print(f"cleared {cleared} of {args.seeds} ({100.0 * cleared / args.seeds:.1f}%), "
          f"{args.objects} objects in {args.territory}, gaps >= 2 R_MR")
    print(f"simulated time: median {statistics.median(sim_times):.1f} s, max {max(sim_times):.1f} s; "
          f"wall time median {1000 * statistics.median(wall_times):.1f} ms")
    for failure in failures:
        print(f"  seed {failure['seed']}: {failure['outcome']}: {failure['reason'] or '-'}; left {failure['left']}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump({"seeds": args.seeds, "cleared": cleared, "failures": failures}, out, indent=2)
    return 0 if not failures else 1


if __name__ == "__main__":
    sys.exit(main())
