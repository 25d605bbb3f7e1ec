"""The README's Python section runs as printed: its session is a doctest
(every output line compared), its tqdm example runs with tqdm (or, where
python3-tqdm is not installed, a stand-in with tqdm's few calls it uses)."""
import doctest
import os
import re
import sys
import types

import pytest

from conftest import SOURCE


def section(name):
    text = (SOURCE / "README.md").read_text()
    m = re.search(rf"<!-- {name}:begin -->\n```[a-z]*\n(.*?)```\n<!-- {name}:end -->", text, re.S)
    assert m, f"README.md has no {name} block"
    return m.group(1)


def test_readme_session(tmp_path, monkeypatch):
    pytest.importorskip("meshio")  # the session converts with it
    monkeypatch.chdir(tmp_path)
    test = doctest.DocTestParser().get_doctest(section("python-session"), {}, "README python-session",
                                               "README.md", 0)
    assert len(test.examples) >= 8
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test, out=sys.stdout.write)
    assert runner.failures == 0
    for f in ("block.vol", "block.msh", "block.vtk"):
        assert (tmp_path / f).stat().st_size > 0


class FakeBar:
    bars = []

    def __init__(self, desc=None, unit=None, total=None, **kw):
        self.desc, self.unit, self.n, self.closed = desc, unit, 0, False
        FakeBar.bars.append(self)

    def update(self, k):
        assert k >= 0
        self.n += k

    def close(self):
        self.closed = True


def test_readme_tqdm_example(tmp_path, monkeypatch):
    code = section("python-tqdm")
    try:
        import tqdm  # noqa: F401
    except ImportError:
        monkeypatch.setitem(sys.modules, "tqdm", types.SimpleNamespace(tqdm=FakeBar))
        FakeBar.bars = []
    monkeypatch.chdir(SOURCE)
    ns = {}
    exec(compile(code, "README python-tqdm", "exec"), ns)
    mesh = ns["mesh"]
    assert len(mesh.tets) > 0
    if "tqdm" in sys.modules and sys.modules["tqdm"].tqdm is FakeBar:
        stages = [b.desc for b in FakeBar.bars]
        assert "volume front" in stages and all(b.closed for b in FakeBar.bars)
        front = FakeBar.bars[stages.index("volume front")]
        assert front.n > 0.9 * len(mesh.tets)
