#!/usr/bin/env python3
"""The extended planner against the paper's model and the careless pusher, in
plans and in the Box2D closed loop, on layouts none of them was tuned on.

    .venv/bin/python bench/extended_closed_loop.py                  # 2 seeds per hard family, 60 Kegelrings
    .venv/bin/python bench/extended_closed_loop.py --hard-seeds 5 --kegelring 100 --json out.json

Two sets of held-out layouts (seeds from 70000 on):
- the ``hard`` sweep's families (rings with the robot outside, some with cans
  inside; tight clusters, some against the line), 300 s limit;
- random Kegelring layouts: 6 to 9 cans in the 1 m ring, 120 s limit.

For each: the plans of Algorithm 3 and of the extended planner (cleared, and
how many layouts are locked: no push or relocation at all meets the paper's
conditions), then the closed loop (``terraclean.simulate``) of ``primitive``,
``extended`` and ``naive`` (and ``extended`` with no contact pushes,
``extended-strict``): layouts cleared with a 95 % Wilson interval,
mean and median time to clear, the ratios of ``extended`` to ``naive``
on the layouts both clear and to ``primitive`` on those it clears, and the
contact pushes ``extended`` made where no push met the conditions. Exit
status 0.
"""

from __future__ import annotations

import argparse
import json
import statistics
from concurrent.futures import ProcessPoolExecutor

import terraclean
from terraclean.experiments.report import wilson_interval
from terraclean.experiments.sweeps import sweep

try:
    from tqdm import tqdm
except ImportError:  # progress is optional
    def tqdm(iterable, **_):
        return iterable

POLICIES = ("primitive", "extended", "naive")
#: Beside them, the extended executive without contact pushes: what its plans alone achieve.
STRICT = "extended-strict"
FIRST_SEED = 70000


def layouts(hard_seeds: int, kegelring: int) -> dict[str, list[tuple[str, dict]]]:
    """Generator arguments of every held-out layout, by set."""
    hard = [
        (f"hard-{k}-{seed}", {**family, "seed": FIRST_SEED + seed})
        for k, family in enumerate(sweep("hard"))
        for seed in range(hard_seeds)
    ]
    rings = [
        (f"kegelring-{seed}", {"seed": FIRST_SEED + seed, "objects": 6 + seed % 4, "territory": "circle:0.5",
                               "robot_gap": 0.02})
        for seed in range(kegelring)
    ]
    return {"hard": hard, "kegelring": rings}


def run(job: tuple[str, dict]) -> dict:
    label, arguments = job
    scenario = terraclean.generate(**arguments)
    row = {"layout": label}
    for algorithm in (3, "extended"):
        plan = terraclean.plan(scenario, algorithm=algorithm)
        key = "plan_primitive" if algorithm == 3 else "plan_extended"
        row[key] = plan.outcome
        if algorithm == "extended":
            row["locked"] = plan.outcome != "cleared" and plan.stats["bound"] is None
            row["plan_ms"] = plan.stats["planning_ms"]
    for policy in POLICIES:
        result = terraclean.simulate(scenario, policy=policy, seed=arguments["seed"])
        row[policy] = {"outcome": result.outcome, "time": result.sim_time, "unchecked": result.pushes_unchecked}
    strict = terraclean.simulate(scenario, policy="extended", seed=arguments["seed"], contact_pushes=0)
    row[STRICT] = {"outcome": strict.outcome, "time": strict.sim_time, "unchecked": 0}
    return row


def describe(name: str, rows: list[dict]) -> dict:
    n = len(rows)
    summary: dict = {"layouts": n}
    print(f"\n== {name}: {n} held-out layouts")
    plans = {key: sum(row[key] == "cleared" for row in rows) for key in ("plan_primitive", "plan_extended")}
    locked = sum(row["locked"] for row in rows)
    plan_ms = [row["plan_ms"] for row in rows]
    print(f"plans cleared: Algorithm 3 {plans['plan_primitive']}/{n}, extended {plans['plan_extended']}/{n}; "
          f"{locked} locked (no push or relocation meets the conditions); extended plan "
          f"median {statistics.median(plan_ms):.1f} ms, longest {max(plan_ms):.1f} ms")
    summary["plans"] = {**plans, "locked": locked}
    both = [row for row in rows if all(row[p]["outcome"] == "cleared" for p in ("extended", "naive"))]
    base = [row for row in rows if row["primitive"]["outcome"] == "cleared"]
    for policy in (*POLICIES, STRICT):
        cleared = [row for row in rows if row[policy]["outcome"] == "cleared"]
        low, high = wilson_interval(len(cleared), n)
        times = [row[policy]["time"] for row in cleared]
        entry = {"cleared": len(cleared), "interval": [low, high],
                 "mean_time": statistics.mean(times) if times else None,
                 "median_time": statistics.median(times) if times else None}
        line = f"{policy:9s} cleared {len(cleared):3d}/{n} [{100 * low:5.1f}, {100 * high:5.1f}] %"
        if times:
            line += f"  time to clear: mean {entry['mean_time']:5.1f} s, median {entry['median_time']:5.1f} s"
        if policy == "extended":
            contact = [row[policy]["unchecked"] for row in rows]
            entry["contact_pushes"] = sum(contact)
            entry["layouts_with_contact_pushes"] = sum(1 for c in contact if c)
            line += f"; contact pushes {sum(contact)}, in {entry['layouts_with_contact_pushes']} layouts"
        summary[policy] = entry
        print(line)
    if both:
        extended = statistics.mean(row["extended"]["time"] for row in both)
        naive = statistics.mean(row["naive"]["time"] for row in both)
        summary["extended_over_naive"] = extended / naive
        print(f"on the {len(both)} layouts both clear: extended {extended:.1f} s, naive {naive:.1f} s "
              f"(extended / naive = {extended / naive:.2f})")
    if base:
        extended = statistics.mean(row["extended"]["time"] for row in base)
        primitive = statistics.mean(row["primitive"]["time"] for row in base)
        summary["extended_over_primitive"] = extended / primitive
        print(f"on the {len(base)} layouts primitive clears: extended {extended:.1f} s, primitive {primitive:.1f} s "
              f"(extended / primitive = {extended / primitive:.2f})")
    lost = [row["layout"] for row in rows
            if row["primitive"]["outcome"] == "cleared" and row["extended"]["outcome"] != "cleared"]
    print(f"cleared by primitive but not by extended: {lost or 'none'}")
    summary["primitive_only"] = lost
    return summary


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--hard-seeds", type=int, default=5, help="seeds per hard family (16 families)")
    parser.add_argument("--kegelring", type=int, default=100, help="random Kegelring layouts")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--json", metavar="FILE", help="also write the summary as JSON")
    args = parser.parse_args()
    summaries = {}
    with ProcessPoolExecutor(args.workers) as pool:
        for name, jobs in layouts(args.hard_seeds, args.kegelring).items():
            rows = list(tqdm(pool.map(run, jobs), total=len(jobs), desc=name, unit="layout"))
            summaries[name] = describe(name, rows)
    if args.json:
        with open(args.json, "w", encoding="utf-8") as out:
            json.dump(summaries, out, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
