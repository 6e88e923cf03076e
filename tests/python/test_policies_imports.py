"""The policies depend on no command module: terraclean.policies imports nothing from terraclean.commands."""

from __future__ import annotations

import ast
import subprocess
import sys
from pathlib import Path

import terraclean.policies

POLICIES = Path(terraclean.policies.__file__).resolve().parent


def _imported_modules(path: Path) -> set[str]:
    """Every module a file imports, at the top or inside a function."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
            names.update(f"{node.module}.{alias.name}" for alias in node.names)
    return names


def test_no_policy_module_imports_a_command():
    sources = sorted(POLICIES.glob("*.py"))
    assert POLICIES / "learned.py" in sources and POLICIES / "model_file.py" in sources
    offending = {path.name: sorted(name for name in _imported_modules(path) if name.startswith("terraclean.commands"))
                 for path in sources}
    assert {name: found for name, found in offending.items() if found} == {}


def test_importing_the_policies_imports_no_command():
    code = ("import sys, terraclean.policies, terraclean.policies.learned, terraclean.policies.model_file; "
            "commands = sorted(m for m in sys.modules if m.startswith('terraclean.commands')); "
            "assert not commands, commands")
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)
