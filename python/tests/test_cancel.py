"""Stopping a run: Ctrl-C (SIGINT -> KeyboardInterrupt) and an exception
from the progress callback stop the pipeline within a fraction of a second,
in every stage that reports progress, and the module stays usable."""
import os
import signal
import threading
import time

import pytest

import mesher
from mesher import csg

# About 300k tets: tens of seconds to the end, so a stop that works is
# seen as a run that ends early.
BIG = csg.CSGeometry().add(csg.sphere((0, 0, 0), 1))
BIG_H = 0.05


class Stop(Exception):
    pass


@pytest.mark.parametrize("threads", [1, 2])
def test_ctrl_c_stops_the_volume_front(threads):
    g = BIG.geometry()
    state = {}

    def progress(e):
        if e.stage == "volume front" and "sent" not in state:
            state["sent"] = time.perf_counter()
            threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT)).start()
        state["last"] = e

    with pytest.raises(KeyboardInterrupt):
        g.generate(maxh=BIG_H, threads=threads, quiet=True, progress=progress)
    waited = time.perf_counter() - state["sent"]
    assert state["last"].stage == "volume front" and not state["last"].finished
    assert waited < 3.0, f"the run went on {waited:.1f} s after Ctrl-C"
    # still usable afterwards
    assert len(csg.CSGeometry().add(csg.sphere((0, 0, 0), 1)).generate(maxh=0.5, quiet=True).tets) > 0


def test_ctrl_c_without_a_callback():
    g = BIG.geometry()
    timer = threading.Timer(1.0, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        g.generate(maxh=BIG_H, quiet=True)
    assert time.perf_counter() - start < 5.0


@pytest.mark.parametrize("stage", ["surface", "volume front"])
def test_exception_from_the_callback_stops_the_run(stage):
    g = BIG.geometry()
    seen = []

    def progress(e):
        seen.append(e)
        if e.stage == stage and not e.finished:
            raise Stop(e.stage)

    start = time.perf_counter()
    with pytest.raises(Stop, match=stage):
        g.generate(maxh=BIG_H, quiet=True, progress=progress)
    assert time.perf_counter() - start < 20
    # the callback is not called again once it raised
    assert seen[-1].stage == stage and not seen[-1].finished


def test_plane_front_stops():
    square = ("splinecurves2dv2\n5\npoints\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n"
              "segments\n1 0 2 1 2 -bc=1\n1 0 2 2 3 -bc=1\n1 0 2 3 4 -bc=1\n1 0 2 4 1 -bc=1\n"
              "materials\n1 domain1 -maxh=0.002\n")
    g = mesher.parse(square, name="square.in2d")

    def progress(e):
        if e.stage == "front" and not e.finished:
            raise Stop("front")

    with pytest.raises(Stop):
        g.generate(quiet=True, progress=progress)


# regions 2 and 3: the improvement in parts, the parts on worker threads
# (the improvement's callback still runs on the calling thread only; the
# volume front's comes from its worker threads, one call at a time).
@pytest.mark.parametrize("regions,threads", [(0, 1), (2, 2), (3, 2)])
def test_exception_in_the_improvement_stops_before_the_checks(regions, threads):
    g = csg.CSGeometry().add(csg.sphere((0, 0, 0), 1)).geometry()
    caller = threading.get_ident()
    elsewhere = []
    seen = []

    def progress(e):
        seen.append(e)
        if e.stage == "volume improve" and threading.get_ident() != caller:
            elsewhere.append(e)
        # the second report: from inside the improvement (not its start)
        if e.stage == "volume improve" and sum(s.stage == e.stage for s in seen) == 2:
            raise Stop(e.stage)

    with pytest.raises(Stop):
        # (the reports are spaced in time: at 0.12, and at 0.1 and 0.07 since
        # the improvement got faster, it is done in one report and sends none
        # from inside)
        g.generate(maxh=0.05, regions=regions, threads=threads, quiet=True, progress=progress)
    assert seen[-1].stage == "volume improve" and not seen[-1].finished and not elsewhere
    assert "volume check" not in {e.stage for e in seen}
