"""Studies of policies over many episodes: one row per episode, in a DataFrame.

>>> from terraclean import experiments
>>> experiments.sweeps()                                          # doctest: +SKIP
{'gap': 'object count (4, 8, 10) x minimum gap ...', 'count': ..., 'kegelring': ...}
>>> table = experiments.evaluate(["primitive", "naive"], scenarios="gap", episodes=50)  # doctest: +SKIP
>>> table.groupby(["policy", "gap_fraction"]).outcome.apply(lambda o: (o == "cleared").mean())  # doctest: +SKIP

``python -m terraclean compare`` runs the same from the command line and
writes the table, a summary and a figure. Needs the ``experiments`` extra
(pandas, pyarrow, matplotlib, tqdm); ``executor="ray"`` also the ``ray`` one.
"""

from __future__ import annotations

try:
    import pandas  # noqa: F401
except ImportError as error:  # pragma: no cover - depends on the installation
    raise ImportError(
        'terraclean.experiments needs pandas: pip install "terraclean[experiments]"'
    ) from error

from terraclean.experiments.evaluate import COLUMNS, DEFAULT_CHUNK_SIZE, TIMING_COLUMNS, PolicyError, evaluate
from terraclean.experiments.executors import EXECUTORS
from terraclean.experiments.scenarios import ScenarioSpec, resolve
from terraclean.experiments.seeds import episode_seed
from terraclean.experiments.sweeps import GAP_FRACTIONS, MANEUVER_RADIUS, sweep, sweeps

__all__ = [
    "COLUMNS",
    "DEFAULT_CHUNK_SIZE",
    "EXECUTORS",
    "GAP_FRACTIONS",
    "MANEUVER_RADIUS",
    "PolicyError",
    "ScenarioSpec",
    "TIMING_COLUMNS",
    "episode_seed",
    "evaluate",
    "resolve",
    "sweep",
    "sweeps",
]
