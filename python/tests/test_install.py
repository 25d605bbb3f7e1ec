"""cmake --install puts an importable package under the prefix."""
import os
import subprocess
import sys

import pytest

from conftest import BINARY


def test_cmake_install(tmp_path):
    prefix = tmp_path / "prefix"
    r = subprocess.run(["cmake", "--install", str(BINARY), "--component", "python", "--prefix", str(prefix)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    site = prefix / os.environ.get("MESHER_PYTHON_INSTALL_DIR", "lib/python3/dist-packages")
    assert (site / "mesher" / "__init__.py").is_file() and (site / "mesher" / "csg.py").is_file()
    code = ("import mesher; from mesher import csg; print(mesher.__file__); "
            "m = csg.CSGeometry().add(csg.orthobrick((0,0,0),(1,1,1))).generate(maxh=0.5, quiet=True); "
            "print(len(m.tets) > 0)")
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(site)
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.split()
    assert lines[0].startswith(str(site)) and lines[1] == "True"
