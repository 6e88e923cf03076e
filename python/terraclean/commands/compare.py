"""``python -m terraclean compare``: policies against each other over a sweep.

    python -m terraclean compare --policies primitive,naive,sweep,ppo --sweep gap \\
        --episodes 50 --out results.parquet --plot results.png

Runs ``terraclean.experiments.evaluate``, writes its table (one row per
episode; ``.parquet`` or ``.csv``), prints the success rate and median time
to clear per policy and per gap fraction, and draws them with ``--plot``.
Exit status 0 on success, 2 for bad arguments, 1 when the run fails.
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import sys
import time
from pathlib import Path

__all__ = ["main", "parser"]

_TABLE_SUFFIXES = (".parquet", ".csv")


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
    p.add_argument("--policies", help="comma-separated policy names, e.g. primitive,naive,sweep,ppo or ppo:model.zip")
    p.add_argument(
        "--sweep", default="gap",
        help="a named sweep (gap, count, kegelring, ...), a built-in example name or a scenario file (default: gap)",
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
    """Writes the table to ``path`` whole or not at all (temp file + os.replace)."""
    target = Path(path)
    temporary = target.with_name(f".{target.name}.{os.getpid()}.tmp")
    try:
        if target.suffix.lower() == ".csv":
            table.to_csv(temporary, index=False)
        else:
            table.to_parquet(temporary, index=False)
        os.replace(temporary, target)
    finally:
        temporary.unlink(missing_ok=True)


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
    if not args.policies:
        return _bad("--policies is required, e.g. --policies primitive,naive (--list shows them)")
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
    try:
        experiments.resolve(args.sweep)
    except (ValueError, TypeError) as error:
        return _bad(f"--sweep: {error}")
    except Exception as error:  # a scenario file that does not load
        return _bad(f"--sweep {args.sweep!r}: {error}")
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

    start = time.perf_counter()
    try:
        table = experiments.evaluate(
            names,
            scenarios=args.sweep,
            episodes=args.episodes,
            seed=args.seed,
            workers=args.workers,
            executor=args.executor,
            progress=not args.no_progress,
            chunk_size=args.chunk_size,
        )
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
        report.plot(table, args.plot, title=f"{', '.join(names)} on {args.sweep} ({args.episodes} episodes each)")
        print(f"figure: {args.plot}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
