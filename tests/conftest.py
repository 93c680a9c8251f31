"""Shared test fixtures: paths of the repository and of the installed command."""
import shutil
import sys
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


@pytest.fixture(scope="session")
def reentry_sil_exe() -> str:
    """The ``reentry-sil`` console script of the interpreter running the tests (the venv's)."""
    exe = Path(sys.executable).parent / "reentry-sil"
    if not exe.exists():
        found = shutil.which("reentry-sil")
        if found is None:
            pytest.fail("reentry-sil is not installed: run scripts/setup.sh")
        return found
    return str(exe)
