#!/usr/bin/python3
"""Special points + edges, side by side with Netgen 6.2's edge stage (issue 4).

For each paper example at its paper h, in one run, interleaved, repeated:
  ours:   build/bin/mesher FILE --stage edges -h H -o x.vtu --report r.json
          (timed: the report's special_points + edges stage times, and the
          whole process)
  Netgen: netgen.csg.CSGeometry(FILE).GenerateMesh(maxh=H,
          perfstepsend=MeshingStep.MESHEDGES) (timed: the call alone)
Prints a markdown table of medians.  Usage: bench/edges_vs_netgen.py [REPEATS]
"""
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MESHER = os.path.join(ROOT, "build", "bin", "mesher")
CASES = [("p1_cylsphere.geo", 25), ("p2_tool.geo", 20), ("p3_cubespheres.geo", 8)]


def netgen_edges(path, h, tmp):
    # Netgen 6.2 does not know the paper's spelling "plain"; give it "plane".
    fixed = os.path.join(tmp, "netgen_" + os.path.basename(path))
    with open(path) as src, open(fixed, "w") as dst:
        dst.write(src.read().replace("plain", "plane"))
    code = (
        "import sys, time\n"
        "from netgen.csg import CSGeometry\n"
        "from netgen.meshing import MeshingStep\n"
        "g = CSGeometry(sys.argv[1])\n"
        "t = time.perf_counter()\n"
        "m = g.GenerateMesh(maxh=float(sys.argv[2]), perfstepsend=MeshingStep.MESHEDGES)\n"
        "print(time.perf_counter() - t, len(m.Elements1D()))\n"
    )
    out = subprocess.run(["/usr/bin/python3", "-c", code, fixed, str(h)], capture_output=True,
                         text=True, check=True).stdout.strip().splitlines()[-1].split()
    return float(out[0]), int(out[1])  # Netgen's own chatter comes before


def ours(path, h, tmp):
    rep = os.path.join(tmp, "r.json")
    t = time.perf_counter()
    subprocess.run([MESHER, path, "--stage", "edges", "-h", str(h), "-q", "-o",
                    os.path.join(tmp, "x.vtu"), "--report", rep], check=True)
    wall = time.perf_counter() - t
    r = json.load(open(rep))
    stage = r["timings_s"].get("special_points", 0) + r["timings_s"].get("edges", 0)
    return stage, wall, r.get("edge_segments", 0), r.get("edges", 0)


def main():
    repeats = int(sys.argv[1]) if len(sys.argv) > 1 else 5
    print("| example | h | ours: points+edges (s) | ours: whole process (s) | Netgen edge stage (s) | Netgen / ours (stage) | our edges / segments | Netgen segments |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|")
    with tempfile.TemporaryDirectory() as tmp:
        for name, h in CASES:
            path = os.path.join(ROOT, "examples", "csg", name)
            o_stage, o_wall, n_time = [], [], []
            for _ in range(repeats):
                s, w, segs, edges = ours(path, h, tmp)
                o_stage.append(s)
                o_wall.append(w)
                t, nseg = netgen_edges(path, h, tmp)
                n_time.append(t)
            ms, mw, mn = (statistics.median(v) for v in (o_stage, o_wall, n_time))
            print(f"| {name} | {h} | {ms:.4f} | {mw:.4f} | {mn:.4f} | {mn / ms:.1f}x | {edges} / {segs} | {nseg} |")


if __name__ == "__main__":
    main()
