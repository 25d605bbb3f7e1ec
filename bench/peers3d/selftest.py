"""The harness's own checks (`compare_peers_3d.py --self-test`; seconds, no
meshing): the quality code, the .geo reader, the .smesh writer, the join's
markdown reader and combining rules, and that bench/'s modules import each
other without a cycle. Returns the number of failures."""

import math
import shutil
import tempfile
from pathlib import Path

from peers3d import equal
from peers3d.calibrate import TRIES, Cache, calibrate, within
from peers3d.cases import REPO
from peers3d.geo import read_geo
from peers3d.imports import import_cycles
from peers3d.join import combine
from peers3d.meshfiles import write_smesh
from peers3d.quality import tet_stats
from peers3d.runners import run_tetgen
from peers3d.table import markdown, parse_table


def self_test():
    import numpy as np
    bad = []

    def check(what, ok):
        print(("ok   " if ok else "FAIL ") + what)
        if not ok:
            bad.append(what)
    reg = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float)
    s = tet_stats(reg, [[0, 1, 2, 3]])
    check("regular tet: dihedral acos(1/3), radius ratio 1, volume 8/3",
          abs(s["min_dihedral"] - math.degrees(math.acos(1 / 3))) < 1e-9 and abs(s["max_dihedral"] - s["min_dihedral"])
          < 1e-9 and abs(s["radius_ratio_mean"] - 1) < 1e-12 and abs(s["volume"] - 8 / 3) < 1e-12)
    s = tet_stats(reg, [[1, 0, 2, 3]])
    check("orientation does not change the numbers", abs(s["radius_ratio_mean"] - 1) < 1e-12 and s["inverted"] == 0)
    corner = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1]], dtype=float)
    s = tet_stats(corner, [[0, 1, 2, 3]])
    check("corner tet: dihedral angles acos(1/sqrt 3) and 90, volume 1/6",
          abs(s["min_dihedral"] - math.degrees(math.acos(1 / math.sqrt(3)))) < 1e-9
          and abs(s["max_dihedral"] - 90) < 1e-9 and abs(s["volume"] - 1 / 6) < 1e-15)
    flat = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0], [0.3, 0.3, 0.01]], dtype=float)
    s = tet_stats(np.vstack([reg, flat]), [[0, 1, 2, 3], [4, 5, 6, 7]])
    check("sliver counted below 20 degrees (50 %)", abs(s["pct_below_20"] - 50) < 1e-12)
    s = tet_stats(np.vstack([reg, reg]), [[0, 1, 2, 3], [5, 4, 6, 7]])
    check("one tet of two inverted is reported", s["inverted"] == 1)
    for f in sorted((REPO / "examples" / "csg").glob("*.geo")):
        try:
            g = read_geo(f)
            check(f"read_geo {f.name}: {len(g['solids'])} solids, {len(g['tlos'])} tlo", bool(g["tlos"]))
        except Exception as e:
            check(f"read_geo {f.name}: {e}", False)
    g = read_geo(REPO / "examples" / "csg" / "elliptic_cylinder.geo")
    check("arithmetic in numbers (-2*2, 8/2)", "-4.0" in str(g["solids"]) and "4.0" in str(g["solids"]))
    with tempfile.TemporaryDirectory() as tmp:
        sm = Path(tmp) / "t.smesh"
        write_smesh(sm, corner, np.array([[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]]))
        lines = sm.read_text().splitlines()
        check(".smesh: 4 nodes from 1, 4 facets", lines[1] == "4 3 0 0" and lines[2].startswith("1 ")
              and lines[6] == "4 0" and lines[7] == "3 1 3 2")
        if shutil.which("tetgen"):
            r = run_tetgen(sm, 0.5, 60)
            check(f"tetgen on the corner tet's surface: {r.get('tets')} tets, volume {r.get('volume')}",
                  r["status"] == "ok" and abs(r["volume"] - 1 / 6) < 1e-12)
    join_checks(check)
    calibration_checks(check)
    with tempfile.TemporaryDirectory() as tmp:  # the cycle finder finds a lazy and a relative cycle
        for f, text in {"a.py": "import b\n", "b.py": "def f():\n    from a import x\n", "pkg/__init__.py": "",
                        "pkg/c.py": "from . import d\n", "pkg/d.py": "from pkg.c import y\nimport a\n"}.items():
            (Path(tmp) / f).parent.mkdir(exist_ok=True)
            (Path(tmp) / f).write_text(text)
        got = import_cycles(tmp)
        check(f"import cycle finder on a planted graph: {got}",
              got == [["a", "b", "a"], ["pkg.c", "pkg.d", "pkg.c"]])
    cycles = import_cycles(REPO / "bench")
    check("bench/ imports without cycles" + (": " + "; ".join(" -> ".join(c) for c in cycles) if cycles else ""),
          not cycles)
    print(f"{len(bad)} failed" if bad else "all passed")
    return len(bad)


def join_checks(check):
    """The markdown reader against the writer: a table written by markdown()
    reads back to the same numbers, with the runs a label states."""
    rows = [{"input": "cube10 (~5M)", "h": 0.115, "tool": "ours", "status": "ok",
             "label": "ours (1 of 3 runs: first over 400 s) (volume front 778 s, improve 89.8 s)",
             "wall_s": 873.2, "cpu_s": 838.4, "peak_rss_mib": 1095.2, "tets": 4916151, "min_dihedral": 24.12,
             "max_dihedral": 154.0, "radius_ratio_mean": 0.8741, "pct_below_20": 0.0, "volume_error": 1e-7},
            {"input": "cube10 (~5M)", "h": 0.115, "tool": "gmsh-hxt", "status": "ok", "label": "Gmsh 4.8 HXT",
             "wall_s": 11.04, "cpu_s": 10.7, "peak_rss_mib": 608, "rss_before_mib": 93, "tets": 2542174,
             "min_dihedral": 13.6, "max_dihedral": 152.5, "radius_ratio_mean": 0.778, "pct_below_20": 0.83,
             "volume_error": -2e-4},
            {"input": "sphere_r10 (~5M)", "h": 0.185, "tool": "netgen", "status": "timeout 2400s",
             "label": "Netgen 6.2"}]
    md = "Measured now. Median of 3 runs per row.\n\n" + markdown(rows) + "\n"
    hd, back = parse_table(md)
    o, g, n = back
    check("markdown source: header, tools and status read back",
          hd == ["Measured now. Median of 3 runs per row."] and [r["tool"] for r in back] ==
          ["ours", "gmsh-hxt", "netgen"] and n["status"] == "timeout 2400s")
    check("markdown source: a row of one run carries it (3 significant digits)",
          o["reps"] == 1 and o["wall_s_all"] == "873.0" and o["cpu_s_all"] == "838.0" and o["front_s"] == 778
          and o["improve_s"] == 89.8 and o["tets"] == 4916151 and abs(o["volume_error"] - 0) < 1e-9
          and not o.get("median_only"))
    check("markdown source: an unlabelled row has the run's repetitions and is a median only",
          g["reps"] == 3 and g.get("median_only") == 1 and g["rss_before_mib"] == 93 and g["wall_s"] == 11.0)
    two = dict(o, wall_s_all="900 910", cpu_s_all="880 890", front_s_all="800 790", improve_s_all="90 91",
               reps=2)
    j = combine(("cube10 (~5M)", "ours"), [o, two])
    check("one run joined with two: median of the three, stages too, label says so",
          j["wall_s"] == 900 and j["cpu_s"] == 880 and j["reps"] == 3 and j["front_s"] == 790
          and j["label"] == "ours (volume front 790 s, improve 90 s) (3 runs, from 2 of the joined runs)")
    three = dict(g, wall_s=13.0, wall_s_all="12 13 14", cpu_s_all="11 12 13", reps=3)
    three.pop("median_only")
    j = combine(("cube10 (~5M)", "gmsh-hxt"), [g, three])
    check("a median only is replaced by three runs", j["wall_s"] == 13 and j["reps"] == 3
          and j["label"].endswith("(replacing an earlier table's median)"))


def calibration_checks(check):
    """Equal-count mode's search for h against fake tools whose count is known."""
    import random

    def fake(c, p=3.0, amp=0.05, calls=None):
        # tets = c h^-p with a noise fixed per h (a mesher's count jumps with h, it does not drift)
        def count(h):
            if calls is not None:
                calls.append(h)
            return max(1, int(c * h ** -p * (1 + random.Random(repr(h)).uniform(-amp, amp))))
        return count
    worst, bad = 0, []
    for c in (5500, 21000, 0.9e6):
        for target in (1e4, 5e4, 3e5, 1e6):
            for p in (3.0, 2.4):
                for off in (1 / 3, 1, 3):  # first guess 3x too small or too large in h
                    h0 = (c / target) ** (1 / p) * off
                    r = calibrate(fake(c, p), target, h0)
                    worst = max(worst, r["tries"])
                    if not (r["ok"] and within(r["tets"], target)):
                        bad.append((c, target, p, off, r["points"]))
    check(f"calibration: c h^-p with 5 % noise, 72 searches within sqrt(1.15) of the target, at most {worst} "
          f"runs each (bound {TRIES})" + (f"; failed: {bad[:2]}" if bad else ""), not bad and worst <= TRIES)
    calls = []
    r = calibrate(fake(5500, calls=calls), 1e4, 50.0)  # 100x too coarse a first guess
    steps = [calls[k] / calls[k + 1] for k in range(len(calls) - 1)]
    check(f"calibration: no step finer than half the last h (steps {', '.join(f'{x:.2f}' for x in steps)})",
          all(x <= 2 + 1e-9 for x in steps))
    calls = []
    r = calibrate(lambda h: calls.append(h) or 1000, 1e4, 2.0)
    check(f"calibration: a count that does not move stops after {TRIES} runs and says so ({r['why']})",
          not r["ok"] and r["tries"] == TRIES == len(calls) and "not within" in r["why"] and r["tets"] == 1000)
    # Netgen's sphere: 8598 tets at h 1.04, 18943 at 1.025; TetGen's cube: 8856 at 1.278, 11150 at 1.273
    smooth = fake(10000)
    jumpy = lambda h: int(smooth(h) * (2.2 if h < 1 else 1))  # noqa: E731
    r = calibrate(jumpy, 15000, 0.87)
    check(f"calibration: a count that jumps over the band is found out in {r['tries']} runs ({r['why']})",
          not r["ok"] and "jumps" in r["why"] and r["tries"] <= TRIES and r["tets"] in (smooth(r["h"]),
                                                                                      int(2.2 * smooth(r["h"]))))
    r = calibrate(jumpy, 40000, 1.5)
    check(f"calibration: a jump away from the band does not stop the search ({r['tries']} runs, {r['tets']} "
          "tets for 40000)", r["ok"])
    r = calibrate(lambda h: None if h < 0.5 else fake(5500)(h), 1e6, 1.0)
    check(f"calibration: a failed run stops the search ({r['why']})", not r["ok"] and "failed" in r["why"])

    class FakeSession:  # what equal.calibrate_tool uses of runloop.Session
        def __init__(self, count):
            self.count, self.runs = count, 0

        def run_one(self, tool, path, h, smesh=None):
            self.runs += 1
            return {"status": "ok", "tets": self.count(h)}

        def log(self, msg):
            pass
    with tempfile.TemporaryDirectory() as tmp:
        fs = FakeSession(fake(21000))
        a = equal.calibrate_tool(fs, Cache(Path(tmp) / "h.json"), "sphere_r10", None, 20000, "netgen")
        n1 = fs.runs
        b = equal.calibrate_tool(fs, Cache(Path(tmp) / "h.json"), "sphere_r10", None, 20000, "netgen")
        n2 = fs.runs
        c = equal.calibrate_tool(fs, Cache(Path(tmp) / "h.json"), "sphere_r10", None, 20000, "netgen", fresh=True)
        check(f"calibration cache: found in {n1} run(s), read back without a run ({b['from']}), searched again "
              "with --recalibrate", a["ok"] and n1 >= 1 and n2 == n1 and b["from"] == "cached" and b["h"] == a["h"]
              and fs.runs > n2 and c["from"] != "cached")
    rows = [{"case": "cube10", "target": 10000, "target_label": "10k", "tool": t, "label": t, "status": "ok",
             "tets": n, "calib_ok": 1, "calib_from": "2 runs", "calib_why": "", "h": 0.8, "wall_s": 1.0,
             "cpu_s": 1.0, "min_dihedral": 20.0, "radius_ratio_mean": 0.8, "pct_below_20": 0.0,
             "peak_rss_mib": 10.0} for t, n in (("ours", 10000), ("netgen", 11400))]
    yes = equal.agreement(rows)
    rows[1]["tets"] = 11600
    no = equal.agreement(rows)
    check("equal-count table: 10000 and 11400 tets agree within 15 %, 10000 and 11600 do not",
          "**agree within 15 %**" in yes and "**do not agree within 15 %**" in no
          and "(outside)" in equal.markdown(rows))
