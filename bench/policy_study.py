#!/usr/bin/env python3
"""The policy study: the paper's model, the policies beyond it, the
baselines and the shipped learned policy, on held-out episodes of several
sweeps, with 95 % intervals, and the issue's targets checked.

    .venv/bin/python bench/policy_study.py [--episodes 10] [--sweeps gap,hard,kegelring,clutter] \\
        [--policies primitive,extended,ordered,naive,random,ppo] [--out study.csv] [--plot study.png]

Each sweep runs through ``terraclean.experiments.evaluate`` (as ``python -m
terraclean compare`` does) with the study's seed. Episode seeds are hashed
from (seed, scenario, episode): the generated layouts are drawn from seeds of
order 10^9, none of them among the training pools' generator seeds (below
1,100,000: the script checks). Prints, per sweep:

- compare's summary: success with its Wilson interval, mean and median time
  to clear, pushes, median CPU per decision;
- the paired times: the mean time to clear over the episodes that every
  policy cleared, and its ratio to the paper's model;

then the targets: on ``hard``, the learned policy clears >= 95 % and at least
as many as ``naive`` and ``extended``; on ``clutter``, it clears as many as
the best scripted policy, and its paired mean time is <= 0.9 x the paper's
model's and no longer than the best scripted policy's; it decides in under
2 ms median, and ``ordered`` in under 20 ms.
"""

from __future__ import annotations

import argparse
import sys
import time

import pandas as pd

import terraclean  # noqa: F401  (registers the envs and policies)
from terraclean import experiments
from terraclean.experiments import report

SCRIPTED = ("primitive", "extended", "ordered", "extended-macro", "ordered-macro", "naive")
# Generator seeds below this may be in a training pool (gap-mix pool, the mixture's sweeps, held-out draws).
TRAINING_SEEDS = 1_100_000


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--episodes", type=int, default=10, help="episodes per scenario of each sweep (default: 10)")
    parser.add_argument("--sweeps", default="gap,hard,kegelring,clutter")
    parser.add_argument("--policies", default="primitive,extended,ordered,naive,random,ppo")
    parser.add_argument("--seed", type=int, default=2027, help="the study's seed (default: 2027)")
    parser.add_argument("--workers", type=int, default=None)
    parser.add_argument("--out", help="write the episode table (.csv)")
    parser.add_argument("--plot", help="draw the study (.png)")
    args = parser.parse_args(argv)
    policies = [p.strip() for p in args.policies.split(",")]
    learned = next((p for p in policies if p.startswith("ppo")), None)
    tables = []
    began = time.perf_counter()
    for sweep in (s.strip() for s in args.sweeps.split(",")):
        print(f"sweep {sweep}:", file=sys.stderr)
        table = experiments.evaluate(policies, scenarios=sweep, episodes=args.episodes, seed=args.seed,
                                     workers=args.workers)
        table.insert(0, "sweep", sweep)
        generated = table[table["layout"].notna()]
        overlap = int((generated["seed"] < TRAINING_SEEDS).sum())
        if overlap:
            print(f"warning: {overlap} generated episodes of {sweep} use seeds a training pool may hold",
                  file=sys.stderr)
        tables.append(table)
    table = pd.concat(tables, ignore_index=True)
    print(f"{len(table)} episodes in {time.perf_counter() - began:.0f} s (seed {args.seed})\n")
    print(report.format_summary(table))
    summaries = {}
    for sweep, part in table.groupby("sweep", sort=False):
        summary = report.summary(part).set_index("policy")
        pairs = report.paired_times(part, "primitive").set_index("policy")
        summaries[sweep] = summary.join(pairs)
        print(f"\n== sweep {sweep}: paired times (episodes every policy cleared) ==")
        print(pairs.to_string(float_format=lambda v: f"{v:.3f}"))
    if args.out:
        table.to_csv(args.out, index=False)
        print(f"\ntable: {args.out}")
    if args.plot:
        report.plot(table, args.plot, title=f"{', '.join(policies)} ({args.episodes} episodes per scenario)")
        print(f"figure: {args.plot}")
    if learned is None:
        return 0
    print("\ntargets")

    def check(text: str, ok: bool) -> None:
        print(f"  [{'met' if ok else 'NOT met'}] {text}")

    if "hard" in summaries:
        hard = summaries["hard"]
        rate = hard["success_rate"]
        check(f"hard: {learned} clears {rate[learned]:.1%} >= 95 %", rate[learned] >= 0.95)
        for other in ("naive", "extended"):
            if other in rate:
                check(f"hard: {learned} clears {hard.loc[learned, 'cleared']} >= {other}'s {hard.loc[other, 'cleared']}",
                      hard.loc[learned, "cleared"] >= hard.loc[other, "cleared"])
    if "clutter" in summaries:
        clutter = summaries["clutter"]
        scripted = [p for p in SCRIPTED if p in clutter.index]
        best_count = max(clutter.loc[p, "cleared"] for p in scripted)
        check(f"clutter: {learned} clears {clutter.loc[learned, 'cleared']} >= the best scripted {best_count}",
              clutter.loc[learned, "cleared"] >= best_count)
        times = clutter["paired_mean_time"]
        if "primitive" in times:
            check(f"clutter: {learned} paired mean {times[learned]:.2f} s <= 0.9 x primitive's {times['primitive']:.2f} s",
                  times[learned] <= 0.9 * times["primitive"])
        best = min(scripted, key=lambda p: times[p])
        check(f"clutter: {learned} paired mean {times[learned]:.2f} s <= the best scripted ({best}) {times[best]:.2f} s",
              times[learned] <= times[best])
    decisions = report.summary(table).set_index("policy")["decision_ms_median"]
    check(f"{learned} decides in {decisions[learned]:.3f} ms median < 2 ms", decisions[learned] < 2.0)
    # ordered-macro's steps are its push decisions; the velocity policy's are control ticks.
    ordered = next((p for p in ("ordered-macro", "ordered") if p in decisions), None)
    if ordered is not None:
        check(f"{ordered} decides in {decisions[ordered]:.3f} ms median per step < 20 ms", decisions[ordered] < 20.0)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
