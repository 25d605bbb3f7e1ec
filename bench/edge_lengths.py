#!/usr/bin/python3
"""Edge lengths of a tet mesh by kind, in units of h: surface (both ends on
the surface mesh), mixed (one end on it) and interior (neither), with the
count of interior points. Issue 19: where our tet count is several times
Netgen 6.2's at the same h, this says whose edges are off h, and where.

    bench/edge_lengths.py GEO H              ours (build/bin/mesher) and Netgen at h H
    bench/edge_lengths.py GEO H --args '--chordal-error 0' 
    bench/edge_lengths.py --mesh H F.vol ... meshes already written

Needs Debian's python3-meshio and python3-numpy; Netgen from python3-netgen.
"""

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import meshio
import numpy as np

ROOT = Path(__file__).resolve().parents[1]

NETGEN = r"""
import os, sys
os.dup2(os.open(os.devnull, os.O_WRONLY), 1)
from netgen.csg import CSGeometry
CSGeometry(sys.argv[1]).GenerateMesh(maxh=float(sys.argv[2])).Save(sys.argv[3])
os._exit(0)
"""


def edge_stats(path, h):
    m = meshio.read(path)
    pts = m.points
    tets = m.cells_dict["tetra"]
    tris = m.cells_dict["triangle"]
    surf = np.zeros(len(pts), bool)
    surf[tris.ravel()] = True
    e = np.concatenate([tets[:, [i, j]] for i in range(4) for j in range(i + 1, 4)])
    e.sort(axis=1)
    e = np.unique(e, axis=0)
    length = np.linalg.norm(pts[e[:, 0]] - pts[e[:, 1]], axis=1) / h
    a, b = surf[e[:, 0]], surf[e[:, 1]]
    kinds = {"surface": a & b, "mixed": a ^ b, "interior": ~a & ~b}
    out = {"tets": len(tets), "triangles": len(tris), "interior_points": int((~surf).sum())}
    for name, sel in kinds.items():
        out[name] = (float(length[sel].mean()) if sel.any() else float("nan"), int(sel.sum()))
    return out


def line(label, s):
    parts = [f"{label}: {s['tets']} tets, {s['triangles']} triangles, {s['interior_points']} interior points;"]
    for name in ("surface", "mixed", "interior"):
        mean, n = s[name]
        parts.append(f"{name} edges {mean:.3f} h ({n})")
    return " ".join(parts)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("geo", nargs="?")
    ap.add_argument("h", nargs="?", type=float)
    ap.add_argument("--mesh", nargs="+", metavar="H F.vol", help="h, then mesh files")
    ap.add_argument("--build", default=str(ROOT / "build"))
    ap.add_argument("--args", default="", help="more mesher options, e.g. '--chordal-error 0'")
    a = ap.parse_args()
    if a.mesh:
        h = float(a.mesh[0])
        for f in a.mesh[1:]:
            print(line(f, edge_stats(f, h)))
        return
    if not a.geo or a.h is None:
        ap.error("GEO and H, or --mesh H FILES")
    with tempfile.TemporaryDirectory() as d:
        ours, ng = Path(d) / "ours.vol", Path(d) / "netgen.vol"
        subprocess.run([str(Path(a.build) / "bin" / "mesher"), a.geo, "-h", str(a.h), "-q", "-o", str(ours)] + a.args.split(),
                       check=True)
        subprocess.run(["/usr/bin/python3", "-c", NETGEN, a.geo, str(a.h), str(ng)], check=True)
        print(line("ours", edge_stats(ours, a.h)))
        print(line("Netgen 6.2", edge_stats(ng, a.h)))


if __name__ == "__main__":
    sys.exit(main())
