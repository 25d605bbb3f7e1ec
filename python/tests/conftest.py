"""Shared fixtures of the Python module's tests (run by ctest through
run_pytest.py, which sets PYTHONPATH to build/python and MESHER_BIN)."""
import os
import subprocess
from pathlib import Path

import pytest

SOURCE = Path(os.environ.get("MESHER_SOURCE_DIR", Path(__file__).resolve().parents[2]))
BINARY = Path(os.environ.get("MESHER_BINARY_DIR", SOURCE / "build"))
MESHER_BIN = Path(os.environ.get("MESHER_BIN", BINARY / "bin" / "mesher"))
EXAMPLES = SOURCE / "examples"


def run_cli(*args, check=True):
    """The program, quietly: (returncode, stdout, stderr)."""
    p = subprocess.run([str(MESHER_BIN), *map(str, args)], capture_output=True, text=True,
                       env={**os.environ, "MESHER_PROGRESS": "off"})
    if check and p.returncode != 0:
        raise AssertionError(f"mesher {' '.join(map(str, args))} failed ({p.returncode}): {p.stderr}")
    return p.returncode, p.stdout, p.stderr


@pytest.fixture
def cli():
    return run_cli
