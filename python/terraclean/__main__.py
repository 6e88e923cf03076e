"""``python -m terraclean``: the Python commands (``compare``, ``train``), and
every other command of the native ``terraclean`` program installed beside it."""

from __future__ import annotations

import importlib
import os
import shutil
import subprocess
import sys
import sysconfig

# Commands written in Python, each a module with main(argv) -> exit status.
PYTHON_COMMANDS = {
    "compare": "terraclean.commands.compare",
    "train": "terraclean.commands.train",
}


def _native_program() -> str:
    scripts = sysconfig.get_path("scripts")
    candidate = os.path.join(scripts, "terraclean")
    if os.path.exists(candidate):
        return candidate
    found = shutil.which("terraclean")
    if found is None:
        raise SystemExit("terraclean: the native program is not installed; reinstall with `pip install .`")
    return found


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv and argv[0] in PYTHON_COMMANDS:
        return importlib.import_module(PYTHON_COMMANDS[argv[0]]).main(argv[1:])
    return subprocess.call([_native_program(), *argv])


if __name__ == "__main__":
    raise SystemExit(main())
