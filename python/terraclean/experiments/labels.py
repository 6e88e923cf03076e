"""Labels of a study's rows: each policy and each scenario must have its own."""

from __future__ import annotations

from typing import Sequence


def require_unique(labels: Sequence[str], what: str) -> None:
    """Raises ValueError naming every label given more than once, as ``"<what> given twice: a, b"``."""
    repeated = sorted({label for label in labels if labels.count(label) > 1})
    if repeated:
        raise ValueError(f"{what} given twice: {', '.join(repeated)}")
