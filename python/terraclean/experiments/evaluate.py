"""``evaluate``: policies x scenarios x episodes -> one table row per episode."""

from __future__ import annotations

import pickle
from typing import Any, Iterable, Mapping, Union

import pandas as pd

from terraclean.experiments import executors
from terraclean.experiments.labels import require_unique
from terraclean.experiments.runner import Chunk, PolicyRef
from terraclean.experiments.scenarios import ScenariosLike, resolve
from terraclean.policies import registry

__all__ = ["evaluate", "table", "PolicyError", "COLUMNS", "TIMING_COLUMNS", "DEFAULT_CHUNK_SIZE"]

#: Episodes per task: small enough to spread a study over the workers, large
#: enough that a task's overhead (making the env and the policy, pickling the
#: rows: about a millisecond) stays small beside its episodes (a macro
#: Kegelring episode takes about 4 ms, a velocity one 0.1 s). Independent of
#: the worker count, so that the table is too, even for a policy that keeps
#: state from one episode to the next.
DEFAULT_CHUNK_SIZE = 25

#: The table's columns and their dtypes, in order.
COLUMNS: dict[str, str] = {
    "policy": "string",              # the policy's name (or the key of the policies dict)
    "action_mode": "string",         # "macro" or "velocity": the env it ran on
    "scenario": "string",            # the example name or path, or the generator arguments as text
    "layout": "string",              # generator arguments (missing for a fixed scenario): uniform, ring, cluster
    "objects": "Int64",              # ... the objects it places
    "territory": "string",
    "min_gap": "float64",            # [m]
    "radius_min": "float64",         # [m] (generate's radius, or its range)
    "radius_max": "float64",
    "boundary_gap": "float64",       # [m]
    "robot_gap": "float64",          # [m]
    "maneuver_radius": "float64",    # R_MR [m]
    "gap_fraction": "float64",       # ... and the layout's gap (min_gap, the ring's, the cluster's) / (2 R_MR)
    "episode": "int64",              # the episode's index, 0 .. episodes-1
    "seed": "int64",                 # env.reset(seed=...) (it also draws a generated scenario)
    "object_count": "int64",         # objects in the episode's scenario
    "smallest_gap": "float64",       # the scenario's smallest gap between objects [m] (inf for one)
    "time_limit": "float64",         # the scenario's time limit [s]
    "outcome": "string",             # "cleared" (terminated) or "timeout" (truncated)
    "removed": "int64",              # objects pushed out at the end
    "removed_fraction": "float64",   # removed / object_count
    "sim_time": "float64",           # simulated time at the end [s]
    "path_length": "float64",        # the robot's travel [m]
    "pushes_attempted": "Int64",     # macro info, or the policy's attributes; else missing
    "pushes_succeeded": "Int64",
    "episode_return": "float64",     # the sum of the rewards
    "steps": "int64",                # env steps (macro actions or control periods)
    "decision_cpu_time": "float64",  # CPU time in policy.act, mean per step [s]
    "wall_time": "float64",          # the episode's wall-clock time, reset included [s]
}

#: Columns that measure the machine, not the episode: they differ from run to run.
TIMING_COLUMNS = ("decision_cpu_time", "wall_time")

_MODES = ("velocity", "macro")

PoliciesLike = Union[str, Iterable[str], Mapping[str, Union[str, registry.PolicySpec, tuple]]]


def _policy(label: str, value: Any) -> PolicyRef:
    if isinstance(value, str):
        try:
            spec = registry.spec(value)
        except ValueError as error:  # an unknown name; the message names the known ones
            raise PolicyError(str(error)) from None
        argument = value.split(":", 1)[1] if ":" in value else None
        try:
            settings = tuple(sorted(spec.env_settings(argument).items()))
        except (OSError, ValueError) as error:  # a missing or broken model file
            raise PolicyError(f"policy {label!r} cannot be made: {error}") from None
        return PolicyRef(
            label=label, action_mode=spec.action_mode, name=value, factory=_SpecFactory(spec, argument),
            env_kwargs=settings,
        )
    if isinstance(value, registry.PolicySpec):
        return PolicyRef(
            label=label, action_mode=value.action_mode, factory=_SpecFactory(value),
            env_kwargs=tuple(sorted(value.env_settings().items())),
        )
    if isinstance(value, tuple) and len(value) == 2 and callable(value[1]):
        mode, factory = value
        if mode not in _MODES:
            raise ValueError(f"policy {label!r}: action mode must be 'velocity' or 'macro', got {mode!r}")
        return PolicyRef(label=label, action_mode=mode, factory=factory)
    raise TypeError(
        f"policy {label!r}: give a registered name, a PolicySpec or (action_mode, factory(env)), got {value!r}"
    )


class PolicyError(ValueError):
    """A policy that cannot be made (an unknown name, a missing model file, ...)."""


class _SpecFactory:
    """factory(env) for a PolicySpec (picklable when its factory is)."""

    def __init__(self, spec: registry.PolicySpec, argument: str | None = None):
        self.spec = spec
        self.argument = argument

    def __call__(self, env):
        return self.spec.factory(env, self.argument)


def _policies(policies: PoliciesLike) -> list[PolicyRef]:
    if isinstance(policies, str):
        policies = [policies]
    if isinstance(policies, Mapping):
        refs = [_policy(str(label), value) for label, value in policies.items()]
    else:
        refs = [_policy(name, name) for name in policies]
    if not refs:
        raise ValueError("policies names no policy")
    require_unique([ref.label for ref in refs], "policy")
    return refs


def _probe(refs: list[PolicyRef], scenario) -> None:
    """Makes each policy once, here, so that a missing model file or a wrong
    action mode fails at once rather than in every worker."""
    for ref in refs:
        env = ref.make_env(scenario)
        try:
            ref.make(env)
        except Exception as error:
            raise PolicyError(f"policy {ref.label!r} cannot be made: {type(error).__name__}: {error}") from error
        finally:
            env.close()


def _picklable(refs: list[PolicyRef], executor: str) -> list[PolicyRef]:
    """The refs as a worker process can take them: a registered policy whose
    factory does not pickle (a lambda) is made there by name instead."""
    if executor != "process":
        return refs  # serial needs no pickling; Ray pickles lambdas and closures (cloudpickle)
    sendable = []
    for ref in refs:
        try:
            pickle.dumps(ref.factory)
        except Exception as error:
            if ref.name is None:
                raise ValueError(
                    f"policy {ref.label!r}: its factory cannot be sent to a worker process ({error}); "
                    "use a module-level function or class, register it by name, or executor='serial'"
                ) from None
            ref = PolicyRef(label=ref.label, action_mode=ref.action_mode, name=ref.name, env_kwargs=ref.env_kwargs)
        sendable.append(ref)
    return sendable


def evaluate(
    policies: PoliciesLike,
    scenarios: ScenariosLike = "kegelring",
    episodes: int = 10,
    seed: int = 0,
    workers: int | None = None,
    executor: str = "process",
    progress: bool = True,
    chunk_size: int | None = None,
) -> pd.DataFrame:
    """Runs every policy on every scenario for ``episodes`` episodes each.

    Args:
        policies: registered names (``"primitive"``, ``"ppo:model.zip"``; see
            ``terraclean.policies.names()``), or a dict label -> a registered
            name, a ``PolicySpec`` or ``(action_mode, factory(env))``. Each
            runs on the env of its action mode.
        scenarios: a sweep name (``terraclean.experiments.sweeps()``), an
            example name or scenario path, a ``terraclean.Scenario``, a dict of
            ``terraclean.generate``'s arguments (without ``seed``),
            ``{"scenario": name_or_path}``, or a list of these.
        episodes: episodes per policy and scenario.
        seed: the study's seed. Episode ``i`` of a scenario has a seed drawn
            from (seed, the scenario, i): every policy meets the same
            episodes, whatever the executor, workers and chunking.
        workers: parallel workers (default: the CPUs this process may use).
        executor: ``"process"`` (a local process pool; one worker runs in
            this process), ``"ray"`` (Ray tasks; ``ray.init(num_cpus=workers)``
            unless Ray is already initialised) or ``"serial"``.
        progress: show a tqdm progress bar.
        chunk_size: episodes per task (default ``DEFAULT_CHUNK_SIZE``).

    Returns:
        One row per episode, columns ``COLUMNS``, ordered by policy, scenario
        (as given) and episode. Equal for equal arguments, but for
        ``TIMING_COLUMNS``.
    """
    if executor not in executors.EXECUTORS:
        raise ValueError(f"executor must be one of {', '.join(executors.EXECUTORS)}, got {executor!r}")
    if isinstance(episodes, bool) or not isinstance(episodes, int) or episodes < 1:
        raise ValueError(f"episodes must be a whole number >= 1, got {episodes!r}")
    if isinstance(seed, bool) or not isinstance(seed, int) or seed < 0:
        raise ValueError(f"seed must be a whole number >= 0, got {seed!r}")
    workers = executors.default_workers() if workers is None else workers
    if isinstance(workers, bool) or not isinstance(workers, int) or workers < 1:
        raise ValueError(f"workers must be a whole number >= 1, got {workers!r}")
    chunk_size = DEFAULT_CHUNK_SIZE if chunk_size is None else chunk_size
    if isinstance(chunk_size, bool) or not isinstance(chunk_size, int) or chunk_size < 1:
        raise ValueError(f"chunk_size must be a whole number >= 1, got {chunk_size!r}")
    refs = _policies(policies)
    specs = resolve(scenarios)
    _probe(refs, specs[0])
    refs = _picklable(refs, executor)
    chunks = [
        Chunk(policy=ref, scenario=spec, seed=seed, episodes=tuple(range(start, min(start + chunk_size, episodes))))
        for ref in refs
        for spec in specs
        for start in range(0, episodes, chunk_size)
    ]
    results = executors.run(chunks, executor, workers, progress)
    return table([row for rows in results for row in rows])


def table(rows: list[dict[str, Any]]) -> pd.DataFrame:
    """The rows as a DataFrame with ``COLUMNS``' order and dtypes."""
    frame = pd.DataFrame(rows, columns=list(COLUMNS))
    return frame.astype(COLUMNS)
