"""The learned policy's model file: the algorithm's own .zip with terraclean's record in it.

``python -m terraclean train`` saves a model with ``save``; ``terraclean.policies.load``
reads its record back with ``read_metadata``. The file is what Stable-Baselines3's
``model.save`` writes, plus one entry, ``METADATA_ENTRY`` (``terraclean.json``):
a JSON object whose ``format`` is ``METADATA_FORMAT``, with the algorithm, the
env settings, the spaces, the training distribution and settings. SB3 ignores
the extra entry, so ``MaskablePPO.load("model.zip")`` still works.

Importing this module imports neither torch nor Stable-Baselines3.
"""

from __future__ import annotations

import io
import json
import zipfile
from pathlib import Path
from typing import Any

from terraclean._atomic_write import atomic_write

__all__ = ["METADATA_ENTRY", "METADATA_FORMAT", "METADATA_VERSION", "read_metadata", "save"]

#: The entry of the model .zip that holds terraclean's record of the model.
METADATA_ENTRY = "terraclean.json"
#: The record's ``format`` field.
METADATA_FORMAT = "terraclean-learned-policy"
#: The record's ``version`` field.
METADATA_VERSION = 1


def read_metadata(path: str | Path) -> dict[str, Any]:
    """The ``terraclean.json`` record of a model file, without loading the model."""
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"no model file {str(path)!r}")
    try:
        with zipfile.ZipFile(path) as archive:
            record = json.loads(archive.read(METADATA_ENTRY))
    except zipfile.BadZipFile:
        raise ValueError(f"{str(path)!r} is not a model .zip") from None
    except KeyError:
        raise ValueError(
            f"{str(path)!r} has no {METADATA_ENTRY}: it was not saved by `python -m terraclean train`"
        ) from None
    if record.get("format") != METADATA_FORMAT:
        raise ValueError(f"{str(path)!r}: {METADATA_ENTRY} is not a {METADATA_FORMAT} record")
    return record


def save(model: Any, record: dict[str, Any], path: str | Path) -> None:
    """Writes ``model`` (an SB3 algorithm, by its ``save``) with ``record`` as its
    ``terraclean.json`` to ``path``, whole or not at all: an interrupted save
    leaves the file that was there before, and no temporary file."""
    buffer = io.BytesIO()
    model.save(buffer)
    with zipfile.ZipFile(buffer, "a", compression=zipfile.ZIP_DEFLATED) as archive:
        archive.writestr(METADATA_ENTRY, json.dumps(record, indent=2, sort_keys=True) + "\n")
    with atomic_write(path) as temporary:
        temporary.write_bytes(buffer.getvalue())
