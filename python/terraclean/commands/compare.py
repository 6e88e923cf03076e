"""``python -m terraclean compare``: policies against each other over sweeps.

    python -m terraclean compare --episodes 50 --out results.parquet --plot results.png
    python -m terraclean compare --policies primitive,naive,ppo --sweep gap --episodes 50

Runs ``terraclean.experiments.evaluate`` on each sweep of ``--sweep``
(default: the paper's model, the policies beyond it, the baselines and the
shipped model on the gap, hard and kegelring sweeps), writes its table (one
row per episode, with the ``sweep`` it came from; ``.parquet`` or ``.csv``),
prints per sweep and policy the success rate with its 95 % Wilson interval,
the mean and median time to clear, the pushes and the CPU per decision, and
per gap fraction where a sweep varies it, and draws them with ``--plot``.
Exit status 0 on success, 2 for bad arguments, 1 when the run fails.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import sys
import time
from pathlib import Path

from terraclean._atomic_write import atomic_write

__all__ = ["main", "parser"]

_TABLE_SUFFIXES = (".parquet", ".csv")
#: The study's policies and sweeps when none are given.
DEFAULT_POLICIES = "primitive,extended,ordered,naive,random,ppo"
DEFAULT_SWEEPS = "gap,hard,kegelring"


class _Parser(argparse.ArgumentParser):
    def error(self, message: str):  # argparse's own exit status is 2 as well; say how to get help
        self.print_usage(sys.stderr)
        self.exit(2, f"{self.prog}: error: {message}\n(see --help)\n")


def parser() -> argparse.ArgumentParser:
    from terraclean.experiments.executors import EXECUTORS

    p = _Parser(
        prog="python -m terraclean compare",
        description="Run policies over a sweep of scenarios and compare their success rates and times to clear.",
        epilog="Sweeps: --list shows them, and the registered policies.",
    )
    p.add_argument("--policies", default=DEFAULT_POLICIES,
                   help="comma-separated policy names, e.g. primitive,naive,sweep,ppo or ppo:model.zip "
                        "(default: %(default)s)")
    p.add_argument(
        "--sweep", default=DEFAULT_SWEEPS,
        help="comma-separated named sweeps (gap, hard, clutter, count, kegelring, ...), built-in example names or "
             "scenario files, each studied and summarised on its own (default: %(default)s)",
    )
    p.add_argument("--episodes", type=int, default=50, help="episodes per policy and scenario (default: 50)")
    p.add_argument("--out", help="the table to write: .parquet or .csv")
    p.add_argument("--plot", help="also draw success rate and time to clear to this picture (.png, .pdf, .svg)")
    p.add_argument("--workers", type=int, default=None, help="parallel workers (default: the CPUs available)")
    p.add_argument("--executor", choices=EXECUTORS, default="process", help="where episodes run (default: process)")
    p.add_argument("--seed", type=int, default=0, help="the study's seed (default: 0)")
    p.add_argument("--chunk-size", type=int, default=None, help="episodes per task (default: 25)")
    p.add_argument("--no-progress", action="store_true", help="no progress bar")
    p.add_argument("--list", action="store_true", help="list the sweeps and policies, and exit")
    return p


def _bad(message: str) -> int:
    print(f"python -m terraclean compare: error: {message}", file=sys.stderr)
    return 2


def _check_output(path: str, option: str, suffixes: tuple[str, ...]) -> str | None:
    target = Path(path)
    if target.suffix.lower() not in suffixes:
        return f"{option} {path!r}: the name must end in {' or '.join(suffixes)}"
    if target.is_dir():
        return f"{option} {path!r} is a directory"
    parent = target.parent if str(target.parent) else Path(".")
    if not parent.is_dir():
        return f"{option} {path!r}: the directory {str(parent)!r} does not exist"
    if not os.access(parent, os.W_OK):
        return f"{option} {path!r}: cannot write in {str(parent)!r}"
    return None


def _write_table(table, path: str) -> None:
    """Writes the table to ``path`` whole or not at all (``atomic_write``)."""
    with atomic_write(path) as temporary:
        if Path(path).suffix.lower() == ".csv":
            table.to_csv(temporary, index=False)
        else:
            table.to_parquet(temporary, index=False)


def main(argv: list[str] | None = None) -> int:
    try:
        from terraclean import experiments
        from terraclean.experiments import report
    except ImportError as error:
        print(f"python -m terraclean compare: {error}", file=sys.stderr)
        return 2
    from terraclean import policies as registry

    argv = sys.argv[1:] if argv is None else list(argv)
    try:
        args = parser().parse_args(argv)
    except SystemExit as exit:  # --help (0) or a bad argument (2)
        return int(exit.code or 0)

    if args.list:
        print("sweeps:")
        for name, description in experiments.sweeps().items():
            print(f"  {name:10s} {description}")
        print("policies:")
        for name in registry.names():
            spec = registry.spec(name)
            print(f"  {name:20s} {spec.action_mode:8s} {spec.description}")
        return 0

    # Every check before any work: a typo must not cost an hour of episodes.
    if not args.policies.strip():
        return _bad("--policies is empty; name them, e.g. --policies primitive,naive (--list shows them)")
    names = [name.strip() for name in args.policies.split(",")]
    if any(not name for name in names):
        return _bad(f"--policies {args.policies!r} has an empty name")
    if len(set(names)) != len(names):
        return _bad(f"--policies {args.policies!r} names a policy twice")
    for name in names:
        try:
            registry.spec(name)
        except ValueError as error:
            return _bad(f"--policies: {error}")
    if args.episodes < 1:
        return _bad(f"--episodes must be >= 1, got {args.episodes}")
    if args.workers is not None and args.workers < 1:
        return _bad(f"--workers must be >= 1, got {args.workers}")
    if args.seed < 0:
        return _bad(f"--seed must be >= 0, got {args.seed}")
    if args.chunk_size is not None and args.chunk_size < 1:
        return _bad(f"--chunk-size must be >= 1, got {args.chunk_size}")
    sweeps = [name.strip() for name in args.sweep.split(",")]
    if any(not name for name in sweeps):
        return _bad(f"--sweep {args.sweep!r} has an empty name")
    if len(set(sweeps)) != len(sweeps):
        return _bad(f"--sweep {args.sweep!r} names a sweep twice")
    for name in sweeps:
        try:
            experiments.resolve(name)
        except (ValueError, TypeError) as error:
            return _bad(f"--sweep: {error}")
        except Exception as error:  # a scenario file that does not load
            return _bad(f"--sweep {name!r}: {error}")
    if args.out:
        problem = _check_output(args.out, "--out", _TABLE_SUFFIXES)
        if problem:
            return _bad(problem)
        if Path(args.out).suffix.lower() == ".parquet" and importlib.util.find_spec("pyarrow") is None:
            return _bad('writing .parquet needs pyarrow: pip install "terraclean[experiments]" (or write .csv)')
    if args.plot:
        problem = _check_output(args.plot, "--plot", (".png", ".pdf", ".svg"))
        if problem:
            return _bad(problem)
        if importlib.util.find_spec("matplotlib") is None:
            return _bad('--plot needs matplotlib: pip install "terraclean[experiments]"')
    if args.executor == "ray" and importlib.util.find_spec("ray") is None:
        return _bad('--executor ray needs Ray: pip install "terraclean[ray]"')

    import pandas as pd

    start = time.perf_counter()
    try:
        tables = []
        for name in sweeps:
            if not args.no_progress and len(sweeps) > 1:
                print(f"sweep {name}:", file=sys.stderr)
            table = experiments.evaluate(
                names,
                scenarios=name,
                episodes=args.episodes,
                seed=args.seed,
                workers=args.workers,
                executor=args.executor,
                progress=not args.no_progress,
                chunk_size=args.chunk_size,
            )
            table.insert(0, "sweep", name)
            tables.append(table)
        table = pd.concat(tables, ignore_index=True)
    except experiments.PolicyError as error:  # e.g. ppo:model.zip where there is no such file
        return _bad(f"--policies: {error}")
    except KeyboardInterrupt:
        print("python -m terraclean compare: interrupted; nothing written", file=sys.stderr)
        return 130
    except Exception as error:
        print(f"python -m terraclean compare: the run failed: {type(error).__name__}: {error}", file=sys.stderr)
        return 1
    elapsed = time.perf_counter() - start

    print(f"{len(table)} episodes in {elapsed:.1f} s ({args.executor}, sweep {args.sweep}, seed {args.seed})")
    print(report.format_summary(table))
    if args.out:
        _write_table(table, args.out)
        print(f"table: {args.out}")
    if args.plot:
        report.plot(table, args.plot,
                    title=f"{', '.join(names)} on {', '.join(sweeps)} ({args.episodes} episodes per scenario)")
        print(f"figure: {args.plot}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
