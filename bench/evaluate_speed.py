#!/usr/bin/env python3
"""How fast terraclean.experiments.evaluate runs a study, and what Ray costs.

    .venv/bin/python bench/evaluate_speed.py [--episodes 1000] [--velocity-episodes 200] [--workers 2] [--no-ray]

Times ``evaluate(["primitive"], scenarios="kegelring", episodes=1000,
workers=2)`` on the process pool (the issue's bar: under 60 s on 2 cores),
the same in one process, the velocity primitive with fewer episodes, and the
macro study on a local Ray (``ray.init(num_cpus=workers)``). Ray's overhead
per episode is (Ray's wall time - the pool's) / episodes, with Ray's start-up
(``ray.init``) reported apart. Wall-clock seconds on a shared machine: the
ratios matter more than the figures.
"""

from __future__ import annotations

import argparse
import importlib.util
import time

import terraclean  # noqa: F401  (registers the envs and policies)
from terraclean import experiments


def _timed(label: str, episodes: int, **arguments) -> float:
    began = time.perf_counter()
    table = experiments.evaluate(episodes=episodes, progress=False, **arguments)
    elapsed = time.perf_counter() - began
    cleared = (table["outcome"] == "cleared").mean()
    per_episode = table["wall_time"].mean()
    print(
        f"{label:44s} {elapsed:7.2f} s  {1e3 * elapsed / len(table):7.2f} ms/episode wall  "
        f"(episode itself {1e3 * per_episode:6.2f} ms; {100 * cleared:.0f} % cleared)"
    )
    return elapsed


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=1000, help="macro Kegelring episodes (default 1000)")
    parser.add_argument("--velocity-episodes", type=int, default=200, help="velocity Kegelring episodes (default 200)")
    parser.add_argument("--tasks", type=int, default=200, help="one-episode tasks for the per-task overhead (default 200)")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--no-ray", action="store_true", help="skip the Ray measurements")
    args = parser.parse_args()
    n, w = args.episodes, args.workers
    macro = {"policies": ["primitive"], "scenarios": "kegelring"}
    print(f"Kegelring, chunks of {experiments.DEFAULT_CHUNK_SIZE} episodes, {w} workers")

    serial = _timed("primitive (macro), serial", n, executor="serial", **macro)
    startup = _timed(f"process pool start-up (2 one-episode tasks)", 2, workers=w, chunk_size=1, **macro)
    pool = _timed(f"primitive (macro), process pool x{w}", n, workers=w, **macro)
    _timed(
        f"primitive-velocity, process pool x{w}",
        args.velocity_episodes,
        policies=["primitive-velocity"],
        scenarios="kegelring",
        workers=w,
    )
    print(f"=> {pool * 1000 / n:.1f} s per 1000 macro episodes on the pool: the 60 s bar is "
          f"{'met' if pool * 1000 / n < 60 else 'MISSED'}; speed-up over serial {serial / pool:.2f}x")
    ideal = serial / n * args.tasks / w  # the episodes' own time, spread over the workers
    tasks_pool = _timed(f"{args.tasks} one-episode tasks, process pool x{w}", args.tasks, workers=w, chunk_size=1, **macro)
    print(f"=> process pool: {1e3 * (tasks_pool - startup - ideal) / args.tasks:+.2f} ms per task beyond the episode")

    if args.no_ray:
        return
    if importlib.util.find_spec("ray") is None:
        print('Ray: not installed (pip install "terraclean[ray]"); skipped')
        return
    import ray

    began = time.perf_counter()
    ray.init(num_cpus=w, include_dashboard=False, log_to_driver=False)
    print(f"{'ray.init (local, ' + str(w) + ' CPUs)':44s} {time.perf_counter() - began:7.2f} s")
    try:
        cold = _timed(f"primitive (macro), Ray x{w}, cold", n, executor="ray", **macro)
        warm = _timed(f"primitive (macro), Ray x{w}, warm", n, executor="ray", **macro)
        tasks_ray = _timed(f"{args.tasks} one-episode tasks, Ray x{w}", args.tasks, executor="ray", chunk_size=1, **macro)
    finally:
        ray.shutdown()
    steady = pool - startup
    print(
        f"=> Ray vs the pool (start-up excluded), per episode: {1e3 * (cold - steady) / n:+.2f} ms cold, "
        f"{1e3 * (warm - steady) / n:+.2f} ms warm; Ray: {1e3 * (tasks_ray - ideal) / args.tasks:+.2f} ms per task "
        "beyond the episode"
    )


if __name__ == "__main__":
    main()
