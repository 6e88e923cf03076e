"""Summaries and figures of an ``evaluate`` table (``python -m terraclean compare``)."""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Iterable

import numpy as np
import pandas as pd

from terraclean._atomic_write import atomic_write

__all__ = ["wilson_interval", "x_axis", "summary", "summary_by", "paired_episodes", "paired_times", "format_summary", "plot",
           "SUMMARY_COLUMNS"]

_Z95 = 1.959963984540054

#: Candidate x axes of the figure, first that varies wins: the gap sweep's
#: fraction, then the object count.
_AXES = {"gap_fraction": "minimum gap / 2 R_MR", "objects": "objects"}


def wilson_interval(successes: int, trials: int, z: float = _Z95) -> tuple[float, float]:
    """The Wilson score interval of a binomial proportion (95 % by default)."""
    if trials <= 0:
        return (math.nan, math.nan)
    p = successes / trials
    denominator = 1.0 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denominator
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denominator
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == trials else min(1.0, centre + half)  # exact where rounding would miss
    return (low, high)


def x_axis(table: pd.DataFrame) -> str | None:
    """The column the figure plots against, or None (one point per policy)."""
    for column in _AXES:
        if column in table and table[column].notna().any() and table[column].nunique(dropna=True) > 1:
            return column
    return None


def _group(frame: pd.DataFrame) -> dict[str, float]:
    cleared = frame["outcome"] == "cleared"
    n = len(frame)
    k = int(cleared.sum())
    low, high = wilson_interval(k, n)
    times = frame.loc[cleared, "sim_time"]
    pushes = pd.to_numeric(frame["pushes_attempted"], errors="coerce")
    return {
        "episodes": n,
        "cleared": k,
        "success_rate": k / n if n else math.nan,
        "success_low": low,
        "success_high": high,
        "mean_time_to_clear": float(times.mean()) if k else math.nan,
        "median_time_to_clear": float(times.median()) if k else math.nan,
        "time_q25": float(times.quantile(0.25)) if k else math.nan,
        "time_q75": float(times.quantile(0.75)) if k else math.nan,
        "removed_fraction": float(frame["removed_fraction"].mean()),
        "pushes": float(pushes.mean()) if pushes.notna().any() else math.nan,
        "decision_ms_per_step": 1e3 * float(frame["decision_cpu_time"].mean()),
        "decision_ms_median": 1e3 * float(frame["decision_cpu_time"].median()),
    }


def summary_by(table: pd.DataFrame, columns: Iterable[str]) -> pd.DataFrame:
    """Success rate (with its 95 % Wilson interval) and time to clear (median
    and quartiles, cleared episodes only) per group of ``columns``."""
    columns = list(columns)
    rows = []
    for key, frame in table.groupby(columns, sort=False, dropna=False):
        key = key if isinstance(key, tuple) else (key,)
        rows.append({**dict(zip(columns, key)), **_group(frame)})
    result = pd.DataFrame(rows)
    return result.sort_values(columns[1:], kind="stable").reset_index(drop=True) if len(columns) > 1 else result


def summary(table: pd.DataFrame) -> pd.DataFrame:
    """``summary_by`` per policy, in the table's order."""
    return summary_by(table, ["policy"])


def paired_episodes(table: pd.DataFrame) -> pd.DataFrame:
    """The rows of the episodes (scenario, seed) that every policy of
    ``table`` cleared."""
    cleared = table[table["outcome"] == "cleared"]
    counts = cleared.groupby(["scenario", "seed"])["policy"].nunique()
    common = counts[counts == table["policy"].nunique()].index
    return cleared.set_index(["scenario", "seed"]).loc[common].reset_index() if len(common) else cleared.iloc[:0]


def paired_times(table: pd.DataFrame, reference: str | None = None) -> pd.DataFrame:
    """Per policy, the mean time to clear over the episodes that every policy
    of ``table`` cleared (``paired_episodes``), and with ``reference`` its
    ratio to that policy's: the fair comparison of speed, since a policy that
    clears more layouts also clears harder ones."""
    rows = paired_episodes(table)
    means = rows.groupby("policy", sort=False)["sim_time"].mean()
    episodes = rows.groupby(["scenario", "seed"]).ngroups
    result = pd.DataFrame({"paired_episodes": episodes, "paired_mean_time": means})
    if reference is not None and reference in result.index:
        result["ratio_to_" + reference] = result["paired_mean_time"] / result.loc[reference, "paired_mean_time"]
    return result.reset_index()


#: The per-policy summary's columns, as format_summary prints them.
SUMMARY_COLUMNS = ("policy", "episodes", "success_rate", "success_low", "success_high", "mean_time_to_clear",
                   "median_time_to_clear", "pushes", "removed_fraction", "decision_ms_median")


def format_summary(table: pd.DataFrame) -> str:
    """The summary as text: per sweep (where the table has a ``sweep``
    column), per policy, and per value of the x axis."""
    if "sweep" in table and table["sweep"].nunique() > 1:
        return "\n\n".join(
            f"== sweep {name} ==\n" + format_summary(frame.drop(columns="sweep"))
            for name, frame in table.groupby("sweep", sort=False)
        )
    lines = []
    per_policy = summary(table)
    shown = per_policy[list(SUMMARY_COLUMNS)]
    lines.append(
        "per policy (success: cleared episodes, 95 % Wilson interval; time: sim time of cleared ones [s]; "
        "pushes: mean per episode; decision: median CPU per step [ms])"
    )
    lines.append(_text(shown))
    axis = x_axis(table)
    if axis is not None:
        per_x = summary_by(table, ["policy", axis])
        for value, title in (("success_rate", "success rate"), ("median_time_to_clear", "median time to clear [s]")):
            pivot = per_x.pivot(index=axis, columns="policy", values=value)
            pivot = pivot[[p for p in per_policy["policy"] if p in pivot.columns]]
            lines.append("")
            lines.append(f"{title} per {_AXES[axis]}")
            lines.append(_text(pivot.reset_index()))
    return "\n".join(lines)


def _text(frame: pd.DataFrame) -> str:
    return frame.to_string(index=False, float_format=lambda v: f"{v:.3f}", na_rep="-")


def plot(table: pd.DataFrame, path: str | os.PathLike, title: str | None = None) -> None:
    """Two panels: success rate (95 % Wilson intervals) and time to clear
    (median, interquartile bars) against the gap fraction (or the object
    count, or per policy), one line per policy; a row of them per sweep
    where the table has a ``sweep`` column. Written atomically."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    if "sweep" in table and table["sweep"].nunique() > 1:
        parts = [(name, frame.drop(columns="sweep")) for name, frame in table.groupby("sweep", sort=False)]
    else:
        parts = [(None, table)]
    figure = Figure(figsize=(11, 4.4 * len(parts)), layout="constrained")
    FigureCanvasAgg(figure)
    rows = figure.subplots(len(parts), 2, squeeze=False)
    for (name, part), (success_axes, time_axes) in zip(parts, rows):
        _plot_row(part, success_axes, time_axes)
        if name is not None:
            success_axes.set_title(f"sweep {name}", loc="left")
    episodes = table.groupby(["policy", "scenario"]).size()
    figure.suptitle(title or f"{len(table)} episodes, {int(episodes.median())} per policy and scenario")
    with atomic_write(path) as temporary:
        figure.savefig(temporary, format=Path(path).suffix.lstrip(".").lower() or "png", dpi=120)


def _plot_row(table: pd.DataFrame, success_axes, time_axes) -> None:
    """One sweep's two panels."""
    axis = x_axis(table)
    policies = list(dict.fromkeys(table["policy"]))
    if axis is None:
        per_x = summary(table).assign(_x=range(len(policies)))
        xs = per_x["_x"].to_numpy(dtype=float)
        offsets = {p: 0.0 for p in policies}
    else:
        per_x = summary_by(table, ["policy", axis])
        values = np.sort(per_x[axis].dropna().unique().astype(float))
        step = np.min(np.diff(values)) if len(values) > 1 else 1.0
        width = 0.3 * step
        offsets = {p: (i - (len(policies) - 1) / 2) * width / max(1, len(policies) - 1) for i, p in enumerate(policies)}
    for index, policy in enumerate(policies):
        rows = per_x[per_x["policy"] == policy]
        x = (rows["_x"] if axis is None else rows[axis]).to_numpy(dtype=float) + offsets[policy]
        colour = f"C{index % 10}"
        rate = rows["success_rate"].to_numpy(dtype=float)
        success_axes.errorbar(
            x, rate,
            yerr=[rate - rows["success_low"].to_numpy(dtype=float), rows["success_high"].to_numpy(dtype=float) - rate],
            marker="o", capsize=3, color=colour, label=policy, linestyle="-" if axis else "none",
        )
        median = rows["median_time_to_clear"].to_numpy(dtype=float)
        time_axes.errorbar(
            x, median,
            yerr=[median - rows["time_q25"].to_numpy(dtype=float), rows["time_q75"].to_numpy(dtype=float) - median],
            marker="s", capsize=3, color=colour, label=policy, linestyle="-" if axis else "none",
        )
    success_axes.set_ylim(-0.03, 1.03)
    success_axes.set_ylabel("success rate (cleared), 95 % Wilson interval")
    time_axes.set_ylabel("time to clear [s] (median, interquartile range)")
    for axes in (success_axes, time_axes):
        axes.grid(True, alpha=0.3)
        if axis is None:
            axes.set_xticks(range(len(policies)), policies, rotation=20)
        else:
            axes.set_xlabel(_AXES[axis])
            if axis == "gap_fraction":
                axes.axvline(1.0, color="grey", linestyle=":", linewidth=1)
    success_axes.legend(loc="lower right", fontsize="small")
