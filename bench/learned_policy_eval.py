#!/usr/bin/env python3
"""The learned macro policy against the paper's primitive model and
RandomMacro (a uniformly random action among those the mask allows), on
held-out episodes of its training distribution.

    .venv/bin/python bench/learned_policy_eval.py [--model PATH] [--episodes 300] [--json results.json]

Without ``--model``, the v0 model shipped in the package
(``models/macro_maskable_ppo.zip``, trained on gap-mix; the v1 model's study
is ``bench/policy_study.py``). Episode i is held-out
scenario i of the model's training distribution (for the default gap-mix
distribution: generator seeds from 1,000,000 on, never in the training
pool), reset with seed i; every policy plays the same episodes. Prints, per
policy: success rate (terminated: every object out), mean sim time over all
episodes (a truncated one counts the time it ended: its time limit, or when
nothing could be pushed any more), mean time to clear over the
episodes that every policy cleared, mean episode reward and mean macro steps,
then the same by minimum-gap band (fraction of 2 R_MR). One core.

``--objects N --gap-fraction F`` evaluates instead on scenes beyond the
training distribution: ``terraclean.generate`` with N objects on the 0.5 m
circle and smallest gap F * 2 R_MR, from generator seed 2,000,000 on
(seeds that cannot be packed are skipped).
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium
import numpy as np

import terraclean  # noqa: F401  (registers the envs)
from terraclean.distributions import HELD_OUT_FIRST_SEED, MANEUVER_RADIUS, gap_mix_draws
from terraclean.policies import PrimitivePolicy, RandomMacro
from terraclean.policies.learned import load, shipped_model_path

ENV_ID = "terraclean/TerritoryCleaningMacro-v0"
BANDS = [(0.25, 0.75), (0.75, 1.25), (1.25, 2.0)]


def episodes_for(policy, count: int) -> list[dict]:
    """The held-out draws: gap-mix seeds from HELD_OUT_FIRST_SEED, else the recorded scenario/generator."""
    distribution = policy.metadata["training"]["distribution"]
    if distribution["kind"] == "gap-mix":
        settings = {k: distribution[k] for k in ("objects", "gap_fraction", "maneuver_radius", "territory")}
        return gap_mix_draws(count, first_seed=HELD_OUT_FIRST_SEED, **settings)
    kwargs = policy.training_env_kwargs()  # a scenario or a generator: held out by the reset seeds
    return [{"seed": None, "objects": None, "gap_fraction": None, "kwargs": kwargs,
             "reset_seed": HELD_OUT_FIRST_SEED + i} for i in range(count)]


def fixed_draws(objects: int, gap_fraction: float, count: int) -> list[dict]:
    """``count`` scenes of ``objects`` objects at smallest gap ``gap_fraction`` * 2 R_MR, seeds from 2,000,000."""
    draws, seed = [], 2_000_000
    while len(draws) < count:
        try:
            scenario = terraclean.generate(seed=seed, objects=objects, min_gap=round(gap_fraction * 2 * MANEUVER_RADIUS, 4),
                                           max_attempts=2000)
            draws.append({"seed": seed, "objects": objects, "gap_fraction": gap_fraction, "scenario": scenario})
        except terraclean.GeneratorError:
            pass
        seed += 1
    return draws


def run_episode(make_policy, env: gymnasium.Env, seed: int) -> dict:
    policy = make_policy(env)
    policy.reset(seed=seed)
    observation, info = env.reset(seed=seed)
    total, steps = 0.0, 0
    while True:
        observation, reward, terminated, truncated, info = env.step(policy.act(observation, info))
        total += reward
        steps += 1
        if terminated or truncated:
            break
    return {"terminated": bool(terminated), "sim_time": float(info["sim_time"]), "reward": total, "steps": steps,
            "removed": int(info["removed"])}


def summarise(results: dict[str, list[dict]], rows: list[int]) -> dict[str, dict]:
    cleared_by_all = [i for i in rows if all(results[name][i]["terminated"] for name in results)]
    table = {}
    for name, episodes in results.items():
        chosen = [episodes[i] for i in rows]
        table[name] = {
            "episodes": len(chosen),
            "success_rate": float(np.mean([e["terminated"] for e in chosen])),
            "mean_sim_time": float(np.mean([e["sim_time"] for e in chosen])),
            "mean_time_to_clear_common": float(np.mean([episodes[i]["sim_time"] for i in cleared_by_all]))
            if cleared_by_all else float("nan"),
            "common_cleared": len(cleared_by_all),
            "mean_reward": float(np.mean([e["reward"] for e in chosen])),
            "mean_steps": float(np.mean([e["steps"] for e in chosen])),
        }
    return table


def paired(results: dict[str, list[dict]], baseline: str) -> dict[str, dict]:
    """Per policy: the mean per-episode difference to ``baseline`` in sim time and reward, with 95% intervals."""
    out = {}
    for name, episodes in results.items():
        if name == baseline:
            continue
        row = {}
        for key in ("sim_time", "reward"):
            d = np.array([e[key] - b[key] for e, b in zip(episodes, results[baseline])])
            row[key] = (float(d.mean()), float(1.96 * d.std(ddof=1) / np.sqrt(len(d))) if len(d) > 1 else float("nan"))
        row["faster"] = float(np.mean([e["sim_time"] < b["sim_time"] for e, b in zip(episodes, results[baseline])]))
        row["slower"] = float(np.mean([e["sim_time"] > b["sim_time"] for e, b in zip(episodes, results[baseline])]))
        out[name] = row
    return out


def print_table(title: str, table: dict[str, dict]) -> None:
    print(f"\n{title}")
    print("| policy | success | mean sim time [s] | time to clear, common [s] | mean reward | macro steps |")
    print("|---|---|---|---|---|---|")
    for name, row in table.items():
        print(f"| {name} | {row['success_rate']:.1%} | {row['mean_sim_time']:.1f} | "
              f"{row['mean_time_to_clear_common']:.1f} (n={row['common_cleared']}) | {row['mean_reward']:+.2f} | "
              f"{row['mean_steps']:.1f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--model", default=None, help="a model .zip (default: the shipped one)")
    parser.add_argument("--episodes", type=int, default=300)
    parser.add_argument("--json", default=None, help="also write the per-episode results here")
    parser.add_argument("--objects", type=int, default=None, help="scenes beyond the training distribution: objects")
    parser.add_argument("--gap-fraction", type=float, default=None, help="... and smallest gap / (2 R_MR)")
    args = parser.parse_args()

    import torch

    torch.set_num_threads(1)
    model_path = args.model or str(shipped_model_path().parent / "macro_maskable_ppo.zip")
    learned = load(model_path)
    if learned.action_mode != "macro":
        raise SystemExit("this evaluation is for macro policies")
    if (args.objects is None) != (args.gap_fraction is None):
        parser.error("give --objects and --gap-fraction together")
    if args.objects is not None:
        draws = fixed_draws(args.objects, args.gap_fraction, args.episodes)
    else:
        draws = episodes_for(learned, args.episodes)
    policies = {
        "learned": learned.bind,
        "primitive": PrimitivePolicy,
        "RandomMacro": RandomMacro,
    }
    results: dict[str, list[dict]] = {name: [] for name in policies}
    for name, make_policy in policies.items():
        began = time.perf_counter()
        for i, draw in enumerate(draws):
            kwargs = draw.get("kwargs") or {**learned.env_kwargs, "scenario": draw["scenario"]}
            env = gymnasium.make(ENV_ID, **kwargs)
            results[name].append({**run_episode(make_policy, env, draw.get("reset_seed", i)), "gap_fraction": draw["gap_fraction"],
                                  "objects": draw["objects"], "generator_seed": draw["seed"]})
            env.close()
        print(f"{name}: {len(draws)} episodes in {time.perf_counter() - began:.0f} s", flush=True)

    everything = list(range(len(draws)))
    what = f"{args.objects} objects, gap {args.gap_fraction} x 2 R_MR" if args.objects else "held-out"
    print_table(f"All {len(draws)} {what} episodes", summarise(results, everything))
    differences = {baseline: paired(results, baseline) for baseline in ("RandomMacro", "primitive")}
    for baseline, rows in differences.items():
        print(f"\nPer episode, against {baseline}:")
        for name, row in rows.items():
            (dt, ct), (dr, cr) = row["sim_time"], row["reward"]
            print(f"- {name}: sim time {dt:+.2f} ± {ct:.2f} s, reward {dr:+.3f} ± {cr:.3f} (95%); "
                  f"faster in {row['faster']:.0%} of episodes, slower in {row['slower']:.0%}")
    bands = {}
    if args.objects is None and draws and draws[0]["gap_fraction"] is not None:
        for low, high in BANDS:
            rows = [i for i, d in enumerate(draws) if low <= d["gap_fraction"] < high or (high == 2.0 and d["gap_fraction"] == 2.0)]
            if rows:
                bands[f"{low}-{high}"] = summarise(results, rows)
                print_table(f"Minimum gap {low}-{high} x 2 R_MR ({len(rows)} episodes)", bands[f"{low}-{high}"])
    if args.json:
        with open(args.json, "w") as file:
            json.dump({"model": args.model or "shipped", "summary": summarise(results, everything),
                       "paired": differences, "bands": bands, "episodes": results}, file, indent=1)


if __name__ == "__main__":
    main()
