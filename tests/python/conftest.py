"""Shared fixtures for the Python tests. They test the installed package."""

from __future__ import annotations

import shutil
import sys
import sysconfig
from pathlib import Path

import pytest

from terraclean import _core

REPO = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def cli() -> str:
    """Path of the native `terraclean` program installed with the package."""
    scripts = Path(sysconfig.get_path("scripts"))
    candidate = scripts / "terraclean"
    if candidate.exists():
        return str(candidate)
    found = shutil.which("terraclean", path=str(Path(sys.executable).parent))
    assert found, "the terraclean program is not installed next to this Python"
    return found


@pytest.fixture()
def valid_dict() -> dict:
    return {
        "format": "terraclean-scenario",
        "version": 1,
        "name": "fixture",
        "territory": {"circle": {"center": [0, 0], "radius": 0.5}},
        "robot": {"pose": [0.0, 0.0, 0.0], "maneuver_radius": _core.DEFAULT_MANEUVER_RADIUS},
        "objects": [
            {"id": "can1", "position": [0.25, 0.1], "radius": 0.035},
            {"id": "box1", "position": [-0.2, 0.2], "radius": 0.05, "shape": "box", "size": [0.07, 0.07]},
        ],
    }
