#!/usr/bin/env python3
"""Grid A*: terraclean._core.grid_astar against pyastar2d on the same grids.

How to run (from the repository root, with terraclean built into the venv):

    .venv/bin/pip install ".[bench]"            # pyastar2d and tqdm
    .venv/bin/python bench/astar_vs_pyastar2d.py
    .venv/bin/python bench/astar_vs_pyastar2d.py --sizes 256 1024 --json astar.json
    .venv/bin/python bench/astar_vs_pyastar2d.py --clock cpu   # on a busy machine

To time a module built elsewhere, put the directory holding its package on
PYTHONPATH (the directory that holds terraclean/_core*.so), or name another
module with --module (e.g. --module _core when the _core extension itself is
on PYTHONPATH).

Grids, seeded and identical for both planners, at 256^2, 1024^2 and 2048^2:
random obstacles (density 27%, start (0, 0) and goal (n-1, n-1) free and
connected; the next seed is tried otherwise) and perfect mazes (a seeded
randomized depth-first search on a lattice of cells at odd (row, col), with
1-cell walls; start and goal in opposite corner cells, connected as every
cell is). Both planners run 8-connected with corner cutting. pyastar2d
charges a diagonal step the weight of the cell entered (1 here; np.inf for
obstacles), so the comparison runs ours with diagonal_cost=1 (Chebyshev
lengths), where both costs must be equal: pyastar2d's cost is len(path) - 1.
Ours with the default octile cost (sqrt 2 diagonals) is timed for
information.

Each measurement is repeated after one warm-up call (ours and pyastar2d
alternate, swapping order every repeat; ours with octile costs runs after),
and the medians are reported; the speed ratio is pyastar2d's median over
ours. Exit status: 0 if all costs agree, 1 if not, 2 if pyastar2d (or the
terraclean module) cannot be imported.
"""

from __future__ import annotations

import argparse
import importlib
import json
import math
import platform
import random
import statistics
import sys
import time

import numpy as np

DENSITY = 0.27


def random_grid(n: int, seed: int, astar) -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """Random obstacles; start (0, 0) and goal (n-1, n-1) free and connected."""
    start, goal = (0, 0), (n - 1, n - 1)
    for attempt in range(100):
        rng = np.random.default_rng([seed, n, attempt])
        blocked = rng.random((n, n)) < DENSITY
        blocked[:2, :2] = False
        blocked[-2:, -2:] = False
        path, _, _ = astar(blocked, start, goal, diagonal_cost=1.0)
        if path is not None:
            return blocked, start, goal
    raise RuntimeError(f"no connected random {n}x{n} grid found")


def maze_grid(n: int, seed: int) -> tuple[np.ndarray, tuple[int, int], tuple[int, int]]:
    """A perfect maze: cells at odd (row, col) of an m x m lattice, 1-cell walls.

    Randomized depth-first search (iterative), choices from Python's seeded
    random.Random (the same maze on every platform). Every cell is reachable,
    so the corner cells are connected.
    """
    m = (n - 1) // 2
    rng = random.Random(seed * 1_000_003 + n)
    free = np.zeros((n, n), dtype=bool)
    free[1 : 2 * m : 2, 1 : 2 * m : 2] = True  # the cells
    visited = bytearray(m * m)
    visited[0] = 1
    stack = [0]
    passages_r: list[int] = []
    passages_c: list[int] = []
    while stack:
        cell = stack[-1]
        i, j = divmod(cell, m)
        options = []
        if i > 0 and not visited[cell - m]:
            options.append(cell - m)
        if i < m - 1 and not visited[cell + m]:
            options.append(cell + m)
        if j > 0 and not visited[cell - 1]:
            options.append(cell - 1)
        if j < m - 1 and not visited[cell + 1]:
            options.append(cell + 1)
        if not options:
            stack.pop()
            continue
        nxt = options[int(rng.random() * len(options))]
        visited[nxt] = 1
        ni, nj = divmod(nxt, m)
        passages_r.append(i + ni + 1)  # the wall cell between the two cells, opened
        passages_c.append(j + nj + 1)
        stack.append(nxt)
    free[passages_r, passages_c] = True
    return ~free, (1, 1), (2 * m - 1, 2 * m - 1)


def check_path(blocked: np.ndarray, path: np.ndarray, start, goal) -> None:
    """Our path is a chain of free, 8-adjacent cells from start to goal."""
    assert tuple(path[0]) == tuple(start) and tuple(path[-1]) == tuple(goal), "path ends"
    steps = np.abs(np.diff(path.astype(np.int64), axis=0))
    assert steps.max() == 1 and (steps.sum(axis=1) >= 1).all(), "path steps"
    assert not blocked[path[:, 0], path[:, 1]].any(), "path through an obstacle"


def measure(name, n, blocked, start, goal, astar, pyastar2d, repeats, clock):
    weights = np.where(blocked, np.inf, 1.0).astype(np.float32)
    calls = {
        "ours_chebyshev": lambda: astar(blocked, start, goal, diagonal_cost=1.0),
        "pyastar2d": lambda: pyastar2d.astar_path(weights, start, goal, allow_diagonal=True),
        "ours_octile": lambda: astar(blocked, start, goal),
    }
    results = {key: call() for key, call in calls.items()}  # warm-up, and the answers
    times: dict[str, list[float]] = {key: [] for key in calls}

    def timed(key):
        t0 = clock()
        calls[key]()
        times[key].append(clock() - t0)

    # The compared pair alternates (and swaps order every repeat), so that
    # both see the same machine state; ours with octile costs runs after.
    for r in range(repeats):
        pair = ("ours_chebyshev", "pyastar2d") if r % 2 == 0 else ("pyastar2d", "ours_chebyshev")
        for key in pair:
            timed(key)
    for _ in range(repeats):
        timed("ours_octile")

    ours_path, ours_cost, ours_expansions = results["ours_chebyshev"]
    theirs = results["pyastar2d"]
    octile_path, octile_cost, octile_expansions = results["ours_octile"]
    for path in (ours_path, octile_path):
        if path is not None:
            check_path(blocked, path, start, goal)
    theirs_cost = None if theirs is None else float(len(theirs) - 1)
    median = {key: statistics.median(values) for key, values in times.items()}
    return {
        "grid": name,
        "size": n,
        "free_fraction": float(1.0 - blocked.mean()),
        "repeats": repeats,
        "median_s": median,
        "min_s": {key: min(values) for key, values in times.items()},
        "ratio": median["pyastar2d"] / median["ours_chebyshev"],
        "cost_ours": ours_cost if ours_path is not None else None,
        "cost_pyastar2d": theirs_cost,
        "cost_equal": (ours_path is None and theirs is None)
        or (ours_path is not None and theirs is not None and ours_cost == theirs_cost),
        "cost_octile": octile_cost if octile_path is not None else None,
        "expansions_chebyshev": ours_expansions,
        "expansions_octile": octile_expansions,
    }


def package_version(name: str) -> str | None:
    try:
        from importlib.metadata import version

        return version(name)
    except Exception:  # not installed as a distribution
        return None


def repeats_for(n: int, scale: float) -> int:
    base = 31 if n <= 256 else 15 if n <= 1024 else 7
    return max(3, int(round(base * scale)))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", type=int, nargs="+", default=[256, 1024, 2048], help="grid side lengths")
    parser.add_argument("--kinds", nargs="+", default=["random", "maze"], choices=["random", "maze"])
    parser.add_argument("--seed", type=int, default=1, help="grid seed")
    parser.add_argument("--repeat-scale", type=float, default=1.0,
                        help="scale the repeat counts (31 / 15 / 7 for <=256 / <=1024 / larger)")
    parser.add_argument("--clock", choices=["wall", "cpu"], default="wall",
                        help="wall: time.perf_counter; cpu: time.thread_time (steadier on a busy machine)")
    parser.add_argument("--module", default="terraclean._core", help="module providing grid_astar")
    parser.add_argument("--json", metavar="FILE", help="also write the results as JSON")
    args = parser.parse_args()

    try:
        import pyastar2d
    except ImportError:
        print("pyastar2d is not importable; install it with:  pip install pyastar2d", file=sys.stderr)
        return 2
    try:
        core = importlib.import_module(args.module)
    except ImportError as error:
        print(f"cannot import {args.module} ({error}); build terraclean (pip install .) or set PYTHONPATH",
              file=sys.stderr)
        return 2
    astar = core.grid_astar
    try:
        from tqdm import tqdm
    except ImportError:
        tqdm = None

    clock = time.perf_counter if args.clock == "wall" else time.thread_time
    jobs = [(kind, n) for n in args.sizes for kind in args.kinds]
    progress = tqdm(jobs, desc="grids", unit="grid") if tqdm else jobs
    rows = []
    for kind, n in progress:
        if tqdm:
            progress.set_postfix_str(f"{kind} {n}")
        else:
            print(f"{kind} {n}x{n} ...", file=sys.stderr, flush=True)
        if kind == "random":
            blocked, start, goal = random_grid(n, args.seed, astar)
        else:
            blocked, start, goal = maze_grid(n, args.seed)
        rows.append(measure(kind, n, blocked, start, goal, astar, pyastar2d, repeats_for(n, args.repeat_scale), clock))

    header = (f"{'grid':<7}{'size':>6}{'reps':>5}{'ours cheb ms':>14}{'pyastar2d ms':>14}{'ratio':>8}"
              f"{'ours oct ms':>13}{'cost ours':>11}{'cost pya':>10}{'equal':>7}{'exp cheb':>10}{'exp oct':>10}")
    print(header)
    print("-" * len(header))
    for r in rows:
        m = r["median_s"]
        print(f"{r['grid']:<7}{r['size']:>6}{r['repeats']:>5}{m['ours_chebyshev'] * 1e3:>14.3f}"
              f"{m['pyastar2d'] * 1e3:>14.3f}{r['ratio']:>7.2f}x{m['ours_octile'] * 1e3:>13.3f}"
              f"{r['cost_ours']!s:>11}{r['cost_pyastar2d']!s:>10}{'yes' if r['cost_equal'] else 'NO':>7}"
              f"{r['expansions_chebyshev']:>10}{r['expansions_octile']:>10}")
    ratios = [r["ratio"] for r in rows]
    print(f"speed ratio (pyastar2d / ours, Chebyshev): min {min(ratios):.2f}x, "
          f"geometric mean {math.exp(statistics.fmean(math.log(x) for x in ratios)):.2f}x")
    all_equal = all(r["cost_equal"] for r in rows)
    print("path costs equal on every grid" if all_equal else "PATH COSTS DIFFER")

    if args.json:
        info = {
            "python": sys.version,
            "platform": platform.platform(),
            "processor": platform.processor(),
            "numpy": np.__version__,
            "pyastar2d": package_version("pyastar2d"),
            "module": args.module,
            "seed": args.seed,
            "density": DENSITY,
            "clock": args.clock,
        }
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump({"machine": info, "results": rows}, f, indent=2)
            f.write("\n")
    return 0 if all_equal else 1


if __name__ == "__main__":
    sys.exit(main())
