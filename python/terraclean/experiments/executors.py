"""Where the chunks run: in this process, a local process pool, or Ray.

Every executor returns the chunks' rows in the chunks' order, so the table
does not depend on which worker finished first.

The process pool starts its workers with "spawn": the parent may hold C++
threads (a ``terraclean.vector`` env's pool, a BLAS or torch thread pool, a
Ray client), and a forked child would inherit their locks but not the
threads, and could deadlock. Spawned workers import terraclean afresh; the
cost (about a second) is paid once per worker, not per chunk.
"""

from __future__ import annotations

import multiprocessing
import os
from concurrent.futures import FIRST_EXCEPTION, ProcessPoolExecutor, wait
from typing import Any, Callable, Sequence

from terraclean.experiments.runner import Chunk, run_chunk

__all__ = ["EXECUTORS", "run", "default_workers"]

EXECUTORS = ("process", "ray", "serial")

Rows = list[dict[str, Any]]


def default_workers() -> int:
    """The CPUs this process may use."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # macOS, Windows
        return max(1, os.cpu_count() or 1)


def _progress(total: int, enabled: bool, description: str):
    try:
        from tqdm.auto import tqdm
    except ImportError:  # the bar is a convenience, not a requirement
        enabled = False
        tqdm = None
    if not enabled:
        return _NoBar()
    return tqdm(total=total, desc=description, unit="episode", smoothing=0.05, dynamic_ncols=True)


class _NoBar:
    def update(self, n: int = 1) -> None:
        pass

    def close(self) -> None:
        pass


def _serial(chunks: Sequence[Chunk], workers: int, bar) -> list[Rows]:
    results = []
    for chunk in chunks:
        results.append(run_chunk(chunk))
        bar.update(len(chunk.episodes))
    return results


def _process(chunks: Sequence[Chunk], workers: int, bar) -> list[Rows]:
    if workers == 1 or len(chunks) == 1:
        return _serial(chunks, workers, bar)
    results: list[Rows | None] = [None] * len(chunks)
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(max_workers=min(workers, len(chunks)), mp_context=context) as pool:
        futures = {pool.submit(run_chunk, chunk): index for index, chunk in enumerate(chunks)}
        pending = set(futures)
        try:
            while pending:
                done, pending = wait(pending, return_when=FIRST_EXCEPTION)
                for future in done:
                    results[futures[future]] = future.result()  # re-raises a worker's error
                    bar.update(len(chunks[futures[future]].episodes))
        except BaseException:
            for future in pending:
                future.cancel()
            raise
    return results  # type: ignore[return-value]


def _import_ray():
    try:
        import ray
    except ImportError as error:
        raise ImportError(
            'executor="ray" needs Ray, which is not installed: pip install "terraclean[ray]"'
        ) from error
    return ray


def _ray(chunks: Sequence[Chunk], workers: int, bar) -> list[Rows]:
    ray = _import_ray()
    if not ray.is_initialized():
        # A local Ray of `workers` CPUs; an initialised Ray (a cluster) is used as it is.
        ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=True)
    remote = ray.remote(num_cpus=1, max_retries=0)(run_chunk)
    references = [remote.remote(chunk) for chunk in chunks]
    index = {reference: i for i, reference in enumerate(references)}
    results: list[Rows | None] = [None] * len(chunks)
    pending = list(references)
    try:
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for reference in done:
                try:
                    results[index[reference]] = ray.get(reference)
                except ray.exceptions.RayTaskError as error:
                    raise error.as_instanceof_cause() from None
                bar.update(len(chunks[index[reference]].episodes))
    except BaseException:
        for reference in pending:
            ray.cancel(reference)
        raise
    return results  # type: ignore[return-value]


_RUNNERS: dict[str, Callable[[Sequence[Chunk], int, Any], list[Rows]]] = {
    "serial": _serial,
    "process": _process,
    "ray": _ray,
}


def run(chunks: Sequence[Chunk], executor: str, workers: int, progress: bool) -> list[Rows]:
    """Runs every chunk on ``executor`` with ``workers`` workers; rows per chunk, in order."""
    if executor not in _RUNNERS:
        raise ValueError(f"executor must be one of {', '.join(EXECUTORS)}, got {executor!r}")
    if executor == "ray":
        _import_ray()  # the missing-Ray error comes before the bar
    bar = _progress(sum(len(chunk.episodes) for chunk in chunks), progress, f"evaluate ({executor})")
    try:
        return _RUNNERS[executor](chunks, workers, bar)
    finally:
        bar.close()
