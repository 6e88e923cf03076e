"""Writing a file whole or not at all, durably: ``atomic_write``."""

from __future__ import annotations

import contextlib
import os
import secrets
from pathlib import Path
from typing import Iterator

__all__ = ["atomic_write"]


@contextlib.contextmanager
def atomic_write(target: str | os.PathLike) -> Iterator[Path]:
    """A temporary file beside ``target`` to write, that replaces ``target`` when the block ends.

        with atomic_write("results.csv") as temporary:
            table.to_csv(temporary, index=False)

    The temporary file is made empty in ``target``'s directory (with the
    usual permissions, from the umask) and its path is given to the block,
    which writes it whole. Then the file's data is flushed to the disk
    (fsync), it is renamed over ``target`` (``os.replace``, atomic on one file
    system) and the directory is flushed, so that the rename itself survives a
    crash. Readers see the old file or the new one, never a part. If the block
    or any step fails, the temporary file is removed, ``target`` is as it was,
    and the error propagates.
    """
    target = Path(target)
    directory = target.absolute().parent
    temporary = directory / f".{target.name}.{os.getpid()}.{secrets.token_hex(4)}.tmp"
    with open(temporary, "xb"):  # a fresh name, unlike mkstemp's 0600 the umask's permissions
        pass
    try:
        yield temporary
        _fsync(temporary, os.O_RDWR)
        os.replace(temporary, target)
        if os.name == "posix":  # a directory can be opened, and flushed, on POSIX systems only
            _fsync(directory, os.O_RDONLY)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


def _fsync(path: Path, flags: int) -> None:
    descriptor = os.open(path, flags)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)
