"""``python -m terraclean`` runs the native ``terraclean`` program installed beside it."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import sysconfig


def _native_program() -> str:
    scripts = sysconfig.get_path("scripts")
    candidate = os.path.join(scripts, "terraclean")
    if os.path.exists(candidate):
        return candidate
    found = shutil.which("terraclean")
    if found is None:
        raise SystemExit("terraclean: the native program is not installed; reinstall with `pip install .`")
    return found


def main() -> int:
    return subprocess.call([_native_program(), *sys.argv[1:]])


if __name__ == "__main__":
    raise SystemExit(main())
