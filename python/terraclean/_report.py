"""Run reports from Python: ``terraclean.report(RUN)`` makes the same
self-contained HTML file as ``terraclean report RUN -o FILE`` and, as the last
expression of a Jupyter cell, shows it inline."""

from __future__ import annotations

import html
import json
import os
import subprocess
import tempfile
from pathlib import Path
from typing import Any, Optional, Union

PathLike = Union[str, "os.PathLike[str]"]


class RunReport:
    """One run's report: the HTML text, shown inline by Jupyter."""

    def __init__(self, text: str) -> None:
        self.html = text

    def save(self, path: PathLike) -> Path:
        """Writes the HTML file; returns its path."""
        target = Path(path)
        target.write_text(self.html, encoding="utf-8")
        return target

    def _repr_html_(self) -> str:
        # In a frame of its own, so that the notebook's page and the report's scripts and styles stay apart.
        return ('<iframe style="width: 100%; height: 860px; border: 1px solid #ccc" sandbox="allow-scripts" '
                f'srcdoc="{html.escape(self.html, quote=True)}"></iframe>')


def report(run: Union[PathLike, dict[str, Any]], scenario: Optional[PathLike] = None, seed: Optional[int] = None,
           sample_rate: float = 10.0) -> RunReport:
    """The report of `run`: a ``control --log`` file, a ``simulate --json`` run file, or a run
    document as a dict (``json.load`` of one). A run file is replayed from `scenario` (a file or an
    example name) with its policy and the conditions it records (seed, perception, camera), and
    must match; `seed` is only for run files that do not record theirs (default 0). Raises
    ValueError with the program's message for bad input."""
    from terraclean.__main__ import _native_program

    with tempfile.TemporaryDirectory(prefix="terraclean-report-") as work:
        source = Path(work) / "run.json"
        if isinstance(run, dict):
            source.write_text(json.dumps(run), encoding="utf-8")
        else:
            source = Path(run)
        output = Path(work) / "report.html"
        command = [_native_program(), "report", str(source), "-o", str(output), "-q",
                   "--sample-rate", str(sample_rate)]
        if seed is not None:
            command += ["--seed", str(seed)]
        if scenario is not None:
            command += ["--scenario", str(scenario)]
        finished = subprocess.run(command, capture_output=True, text=True)
        if finished.returncode != 0:
            raise ValueError(finished.stderr.strip() or f"terraclean report exited {finished.returncode}")
        return RunReport(output.read_text(encoding="utf-8"))
