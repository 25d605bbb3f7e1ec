#!/usr/bin/python3
"""How Netgen 6.2 and we size a torus (README, "Tori").

    bench/torus_units.py --lone                     mean triangle edge on lone tori, Netgen and ours
    bench/torus_units.py --seed 31 --radii 1,2      a random model scaled so its torus's minor radius
                                                    is 1 and 2 (h scaled alike): tets of both

Netgen 6.2's `Torus::HesseNorm()` is 4 / r^2 (a sphere's is 2 / r), so its
curvature size on a torus is r^2 / (2 curvaturesafety): a length squared, so
the same shape in other units gets another mesh. Ours is r / (2 F safety) in
any units. --lone measures both (Netgen up to its surface mesh; ours with
--stage surface) on the triangles whose corners lie on the torus; --seed
meshes the model of random_csg at several scales (positions and radii scaled,
normals kept) with both and prints the tet counts.
"""

import argparse
import math
import re
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]

NG_SURFACE = r"""
import sys, math
import netgen.csg as csg
from netgen.meshing import MeshingStep
f, h, s, out = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4]
m = csg.CSGeometry(f).GenerateMesh(maxh=h, curvaturesafety=s, perfstepsend=MeshingStep.MESHSURFACE)
m.Save(out)
"""

NG_VOLUME = r"""
import sys
import netgen.csg as csg
m = csg.CSGeometry(sys.argv[1]).GenerateMesh(maxh=float(sys.argv[2]))
print(len(m.Elements3D()))
"""


def read_vol(path):
    """Points and surface triangles of a Netgen .vol file (ours or Netgen's)."""
    lines = Path(path).read_text().split("\n")
    pts, tris, i = [], [], 0
    while i < len(lines):
        key = lines[i].strip()
        if key in ("points", "surfaceelements", "surfaceelementsgi", "surfaceelementsuv"):
            n = int(lines[i + 1])
            for row in lines[i + 2:i + 2 + n]:
                a = row.split()
                if key == "points":
                    pts.append(tuple(float(x) for x in a[:3]))
                else:
                    tris.append([int(x) - 1 for x in a[5:5 + int(a[4])]])
            i += n + 2
        else:
            i += 1
    return pts, tris


def tube_distance(p, R, r):
    """Signed distance to the torus about the z axis through the origin."""
    rho = math.hypot(p[0], p[1])
    return math.hypot(rho - R, p[2]) - r


def mean_torus_edge(path, R, r):
    pts, tris = read_vol(path)
    on = [abs(tube_distance(p, R, r)) < 1e-4 * r for p in pts]
    edges = [math.dist(pts[t[a]], pts[t[(a + 1) % 3]]) for t in tris if all(on[v] for v in t) for a in range(3)]
    return sum(edges) / len(edges), len(edges) // 3


def lone(mesher, cases):
    print("| r | R | maxh | safety | Netgen edge | / r^2 | ours edge | r / ours |")
    print("|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        geo, vol = Path(tmp) / "t.geo", Path(tmp) / "t.vol"
        for r, R, h, s in cases:
            geo.write_text(f"algebraic3d\nsolid t = torus (0, 0, 0; 0, 0, 1; {R}; {r});\ntlo t;\n")
            subprocess.run([sys.executable, "-c", NG_SURFACE, str(geo), str(h), str(s), str(vol)],
                           check=True, capture_output=True)
            ng, _ = mean_torus_edge(vol, R, r)
            subprocess.run([str(mesher), str(geo), "-h", str(h), "--curvature-safety", str(s), "--stage", "surface",
                            "-o", str(vol), "-q"], check=True, capture_output=True)
            ours, _ = mean_torus_edge(vol, R, r)
            print(f"| {r} | {R} | {h} | {s} | {ng:.4f} | {ng / r / r:.3f} | {ours:.4f} | {r / ours:.2f} |", flush=True)


# Which ';'-separated groups of a primitive are positions or lengths (scaled); the others are normals.
SCALED = {"sphere": [1, 1], "cylinder": [1, 1, 1], "plane": [1, 0], "torus": [1, 0, 1, 1], "cone": [1, 1, 1, 1]}


def scale_geo(text, k):
    def fix(m):
        groups = [g.strip() for g in m.group(2).split(";")]
        out = [", ".join("%.9g" % (float(v) * k if s else float(v)) for v in g.split(","))
               for g, s in zip(groups, SCALED[m.group(1)])]
        return f"{m.group(1)} ({'; '.join(out)})"
    unknown = set(re.findall(r"\b([a-z]+)\s*\(", text)) - set(SCALED) - {"and", "or", "not"}
    if unknown:
        raise SystemExit(f"cannot scale primitives {sorted(unknown)}")
    return re.sub(r"\b(sphere|cylinder|plane|torus|cone)\s*\(([^)]*)\)", fix, text)


def scaled_model(build, seed, radii):
    with tempfile.TemporaryDirectory() as tmp:
        geo = Path(tmp) / "m.geo"
        info = subprocess.run([str(build / "random_csg"), "--seed", str(seed), "-o", str(geo), "--info"],
                              check=True, capture_output=True, text=True).stdout
        h = float(re.search(r'"h": ([0-9.]+)', info).group(1))
        text = geo.read_text()
        tori = [float(m.group(1)) for m in re.finditer(r"torus \([^)]*;\s*([0-9.]+)\)", text)]
        if not tori:
            raise SystemExit(f"seed {seed} has no torus")
        r = min(tori)
        print(f"seed {seed}: h {h}, smallest minor radius {r}")
        print("| minor radius | scale | h | Netgen tets | ours tets | ours / Netgen |")
        print("|---|---|---|---|---|---|")
        for target in [r] + radii:
            k = target / r
            sgeo, vol = Path(tmp) / "s.geo", Path(tmp) / "s.vol"
            sgeo.write_text(scale_geo(text, k))
            ng = int(subprocess.run([sys.executable, "-c", NG_VOLUME, str(sgeo), str(h * k)], check=True,
                                    capture_output=True, text=True).stdout.split()[-1])
            rep = Path(tmp) / "r.json"
            subprocess.run([str(build / "mesher"), str(sgeo), "-h", str(h * k), "-o", str(vol), "--report", str(rep),
                            "-q"], check=True, capture_output=True)
            ours = int(re.search(r'"tets": ([0-9]+)', rep.read_text()).group(1))
            print(f"| {target:.3g} | {k:.3g} | {h * k:.4g} | {ng} | {ours} | {ours / ng:.2f}x |", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build", help="build folder with bin/mesher and bin/random_csg [build]")
    ap.add_argument("--lone", action="store_true", help="lone tori: mean triangle edge of both")
    ap.add_argument("--seed", type=int, help="a random model with a torus, scaled")
    ap.add_argument("--radii", default="1,2", help="minor radii to scale --seed's smallest torus to [1,2]")
    args = ap.parse_args()
    build = ROOT / args.build / "bin"
    if args.lone:
        lone(build / "mesher", [(0.28, 0.7, 10, 2), (0.28, 1.4, 10, 2), (0.56, 1.12, 10, 2), (0.56, 4.48, 10, 2),
                                (1.1, 2.2, 10, 2), (1.1, 2.2, 10, 1), (1.1, 2.2, 10, 5), (2.2, 4.4, 10, 2),
                                (4.0, 8.0, 10, 2), (1.1, 2.2, 0.2, 2)])
    if args.seed is not None:
        scaled_model(build, args.seed, [float(x) for x in args.radii.split(",")])
    if not args.lone and args.seed is None:
        ap.print_help()


if __name__ == "__main__":
    main()
