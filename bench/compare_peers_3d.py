#!/usr/bin/python3
"""Volume meshing side by side (issue 8): our mesher against Netgen 6.2, Gmsh 4.8
(Delaunay and HXT) and TetGen 1.5 on the same CSG inputs, in the same run.

    /usr/bin/python3 bench/compare_peers_3d.py                       # table to stdout and out/bench/
    /usr/bin/python3 bench/compare_peers_3d.py --build --update-readme
    /usr/bin/python3 bench/compare_peers_3d.py --rows cube,p1 --reps 5
    /usr/bin/python3 bench/compare_peers_3d.py --sizes 10k --tool-timeout ours=120,netgen=300 --deadline 20:15
    /usr/bin/python3 bench/compare_peers_3d.py --check-rebuild       # Gmsh rebuild volumes vs closed forms
    /usr/bin/python3 bench/compare_peers_3d.py --self-test           # quality code, .geo reader, .smesh
    /usr/bin/python3 bench/compare_peers_3d.py OUT --join DIR... OLD.md --update-readme   # join runs (bench/join_3d.py)

Rows: every shipped examples/csg/*.geo at the h in CASES, then a cube, a
sphere and the paper's p3 at h giving about 10k and 100k tets (SCALED; 1M
with --large, 5M with --huge: hours for Netgen on 2 cores; --sizes picks
any of 10k,100k,1M,5M, --rows keeps rows whose name has a given substring).

Bounding a run: each single run of a tool is killed after --timeout seconds
(per tool: --tool-timeout ours=120,netgen=300) and its row says "timeout";
a failed or timed-out run is not repeated. With --deadline HH:MM no run
starts after the deadline and none outlives it: the remaining rows say
"not run: deadline", a row cut after some repetitions keeps the median of
those (its label says how many). The markdown and CSV are rewritten after
every row, so a killed run leaves the table of the rows done.

What is timed (wall clock; runs interleaved; median of --reps):
  * ours: the whole `mesher FILE -h H -o OUT.vol --report R.json -q`
    process; peak RSS and CPU from wait4 (what /usr/bin/time -v shows);
  * Netgen: the CSGeometry(FILE).GenerateMesh(maxh=H) call (the paper's
    spelling `plain` is handed over as `plane`);
  * Gmsh: gmsh.model.mesh.generate(3) (1D, 2D, 3D and its default
    optimisation), one thread, Mesh.Algorithm3D 1 (Delaunay) or 10 (HXT),
    Mesh.MeshSizeMax H; the geometry is rebuilt with the OpenCASCADE kernel
    from this script's reading of the .geo (not timed);
  * TetGen: the `tetgen -pq1.414a<H^3/(6 sqrt 2)> -Q` process on our surface
    mesh (`--stage surface`), written as .smesh; while our surface stage
    does not exist, on Netgen's surface mesh instead (the row says so). Its
    time is the volume stage only: the surface is given.
Netgen and Gmsh run in a fresh Python process per run; their peak RSS is
getrusage(RUSAGE_SELF) there (includes Python and the library; "before" is
the resident size just before the call).

Quality, for every tool by the same code (tet_stats below, numpy, from the
written or returned coordinates): minimum and maximum dihedral angle, mean
radius ratio 3 r_in / r_circ (1 for the regular tet), percentage of tets
whose smallest dihedral angle is below 20 degrees, and the volume error
(sum of tet volumes - exact volume) / exact volume, the exact volume being
the closed form where CLOSED_FORM has one, else OpenCASCADE's mass of the
rebuilt solids (p1, p2, p3; --check-rebuild compares the two: equal to
1e-11 for solids built from OCC primitives, off by up to 1e-2 for affinely
mapped ones, whose BSpline surfaces are exact but whose mass OCC
integrates coarsely).
"""

import argparse
import csv
import ast
import datetime
import json
import math
import operator
import os
import re
import shlex
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
from compare_peers import (ensure_peers, machine, peer_versions, rss_now_kib, snapshot_build,  # noqa: E402
                           update_readme_block)

# h per shipped example: a few thousand tets each with Netgen (files' own -maxh apply on top).
CASES = {
    "ball_in_block": 2.0,
    "cone": 2.0,
    "cube": 1.0,
    "cylinder_planes": 1.5,
    "ellipsoid": 2.0,
    "elliptic_cylinder": 1.0,
    "p1_cylsphere": 15.0,
    "p2_tool": 15.0,
    "p3_cubespheres": 8.0,
    "torus": 1.5,
    "torus_cut": 1.5,
    "two_cylinders": 2.0,
}
# Scaling rows: h for about 10k / 100k / 1M tets from Netgen's counts
# (cube of edge 10: ~5500 / h^3 tets; sphere of radius 10: ~21000 / h^3;
# p3: ~0.9e6 / h^3 at small h); the 5M h from our counts at 1M (cube
# 1.35M at 0.177, sphere 1.50M at 0.276, p3 153k at 2.1), so that our
# mesh has about 5M tets (Netgen's 5000 / h^3 for the cube gave ours 7M).
# Other tools give other counts at the same h.
SCALED = {
    "cube10": {"10k": 0.82, "100k": 0.38, "1M": 0.177, "5M": 0.115},
    "sphere_r10": {"10k": 1.28, "100k": 0.595, "1M": 0.276, "5M": 0.185},
    "p3_cubespheres": {"10k": 4.5, "100k": 2.1, "1M": 0.98, "5M": 0.66},
}
GENERATED = {
    "cube10": "# cube of edge 10 without -maxh, generated by bench/compare_peers_3d.py\n"
              "algebraic3d\nsolid c = orthobrick (0, 0, 0; 10, 10, 10);\ntlo c;\n",
    "sphere_r10": "# sphere of radius 10, generated by bench/compare_peers_3d.py\n"
                  "algebraic3d\nsolid s = sphere (0, 0, 0; 10);\ntlo s;\n",
}
# Closed-form volumes, to check the OpenCASCADE rebuild (--check-rebuild).
CLOSED_FORM = {
    "ball_in_block": 8000.0,
    "cone": 624 * math.pi,
    "cube": 1000.0,
    "cube10": 1000.0,
    "cylinder_planes": 500 * math.pi,
    "ellipsoid": 200 * math.pi * (2 - 8 / 75 + 5 - 125 / 75),
    "elliptic_cylinder": 144 * math.pi,
    "sphere_r10": 4000 * math.pi / 3,
    "torus": 180 * math.pi ** 2,
    "torus_cut": 90 * math.pi ** 2,
    "two_cylinders": 16000 / 3,
}
TOOLS = ["ours", "netgen", "gmsh-delaunay", "gmsh-hxt", "tetgen"]
# The columns of a run's CSV (bench/join_3d.py reads them back; "_all": every
# run's value; median_only: a row of a markdown source, its median alone).
CSV_COLS = ["input", "h", "tool", "label", "status", "reps", "wall_s", "cpu_s", "peak_rss_mib",
            "rss_before_mib", "tets", "points", "min_dihedral", "max_dihedral", "radius_ratio_mean",
            "pct_below_20", "volume", "exact_volume", "volume_error", "ratio", "cpu_ratio", "bytes_per_tet",
            "front_s", "improve_s", "inverted", "wall_s_all", "cpu_s_all", "front_s_all", "improve_s_all",
            "median_only"]


# --------------------------------------------------------------------------
# quality: one code for every tool

def tet_stats(pts, tets):
    import numpy as np
    p = np.asarray(pts, dtype=float)
    t = np.asarray(tets, dtype=np.int64)
    out = {"tets": int(len(t)), "points": int(len(p))}
    if len(t) == 0:
        return out
    v0, v1, v2, v3 = (p[t[:, i]] for i in range(4))
    a, b, c = v1 - v0, v2 - v0, v3 - v0
    det = np.einsum("ij,ij->i", a, np.cross(b, c))
    sign = np.where(det < 0, -1.0, 1.0)
    # all tets of one tool share one orientation convention; a mixed sign is an inverted tet
    out["inverted"] = int(min((det < 0).sum(), (det > 0).sum()) + (det == 0).sum())
    vol = np.abs(det) / 6
    verts = (v0, v1, v2, v3)
    faces = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]  # face k opposite vertex k
    normals, area_sum = [], np.zeros(len(t))
    for (i, j, k) in faces:
        n = np.cross(verts[j] - verts[i], verts[k] - verts[i]) * sign[:, None]
        ln = np.linalg.norm(n, axis=1)
        area_sum += 0.5 * ln
        normals.append(n / np.maximum(ln, 1e-300)[:, None])
    dmin = np.full(len(t), np.inf)
    dmax = np.full(len(t), -np.inf)
    for k in range(4):
        for l in range(k + 1, 4):
            cosv = np.clip(np.einsum("ij,ij->i", normals[k], normals[l]), -1, 1)
            d = 180 - np.degrees(np.arccos(cosv))  # interior dihedral angle at the shared edge
            dmin = np.minimum(dmin, d)
            dmax = np.maximum(dmax, d)
    r_in = 3 * vol / np.maximum(area_sum, 1e-300)
    num = (np.einsum("ij,ij->i", a, a)[:, None] * np.cross(b, c) + np.einsum("ij,ij->i", b, b)[:, None]
           * np.cross(c, a) + np.einsum("ij,ij->i", c, c)[:, None] * np.cross(a, b))
    r_circ = np.linalg.norm(num, axis=1) / np.maximum(np.abs(2 * det), 1e-300)
    out.update(min_dihedral=float(dmin.min()), max_dihedral=float(dmax.max()),
               radius_ratio_mean=float((3 * r_in / r_circ).mean()),
               pct_below_20=float(100.0 * (dmin < 20).mean()), volume=float(vol.sum()))
    return out


# --------------------------------------------------------------------------
# reading the .geo for the OpenCASCADE rebuild (our own reading of the
# format, runtime/csg/README / examples/csg/README.md: solid, tlo, and/or/not,
# the primitives there, flags -maxh -bc -col -transparent)

_OPS = {ast.Add: operator.add, ast.Sub: operator.sub, ast.Mult: operator.mul, ast.Div: operator.truediv,
        ast.USub: operator.neg, ast.UAdd: operator.pos}


def arith(text):
    def ev(node):
        if isinstance(node, ast.Expression):
            return ev(node.body)
        if isinstance(node, ast.Constant) and isinstance(node.value, (int, float)):
            return float(node.value)
        if isinstance(node, ast.BinOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.left), ev(node.right))
        if isinstance(node, ast.UnaryOp) and type(node.op) in _OPS:
            return _OPS[type(node.op)](ev(node.operand))
        raise ValueError(f"not a number: {text!r}")
    return ev(ast.parse(text.strip(), mode="eval"))


TOKEN = re.compile(r"\s*(?:(#[^\n]*)|([A-Za-z_][A-Za-z_0-9]*|(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)|(-[A-Za-z_]+(?:=\[[^\]]*\]|=[^\s;]+)?)|(\()|(\))|(;)|(=)|(\S))")


def read_geo(path):
    """{'solids': {name: tree}, 'flags': {name: {flag: value}}, 'tlos': [(name, flags)]}.
    tree: ('prim', kind, [numbers]) | ('and'|'or', a, b) | ('not', a) | ('ref', name)."""
    text = Path(path).read_text()
    toks, i = [], 0
    while i < len(text):
        m = TOKEN.match(text, i)
        if not m or m.end() == i:
            break
        i = m.end()
        comment, word, flag, lp, rp, semi, eq, other = m.groups()
        if comment:
            continue
        toks.append(word or flag or lp or rp or semi or eq or other)
    toks = [t for t in toks if t is not None]
    pos = 0
    solids, flags, tlos = {}, {}, []

    def peek():
        return toks[pos] if pos < len(toks) else None

    def take(expect=None):
        nonlocal pos
        t = toks[pos]
        if expect and t != expect:
            raise ValueError(f"{path}: expected {expect!r}, got {t!r}")
        pos += 1
        return t

    def args():
        # raw text between the parentheses: numbers separated by , and ;
        nonlocal pos
        depth, parts = 1, []
        take("(")
        while depth:
            t = take()
            depth += (t == "(") - (t == ")")
            if depth:
                parts.append(t)
        raw = " ".join(parts)
        return [arith(x) for x in re.split(r"[,;]", raw) if x.strip()]

    def factor():
        t = peek()
        if t == "not":
            take()
            return ("not", factor())
        if t == "(":
            take()
            e = expr()
            take(")")
            return e
        name = take()
        if peek() == "(":
            return ("prim", name, args())
        return ("ref", name)

    def term():
        e = factor()
        while peek() == "and":
            take()
            e = ("and", e, factor())
        return e

    def expr():
        e = term()
        while peek() == "or":
            take()
            e = ("or", e, term())
        return e

    def read_flags():
        f = {}
        while peek() and peek().startswith("-") and len(peek()) > 1 and peek()[1].isalpha():
            k, _, v = take()[1:].partition("=")
            f[k] = v
        return f

    if peek() == "algebraic3d":
        take()
    while peek():
        kw = take()
        if kw == "solid":
            name = take()
            take("=")
            solids[name] = expr()
            flags[name] = read_flags()
            take(";")
        elif kw == "tlo":
            name = take()
            tlos.append((name, read_flags()))
            take(";")
        else:
            raise ValueError(f"{path}: unexpected {kw!r}")
    return {"solids": solids, "flags": flags, "tlos": tlos}


def numbers_of(tree, acc):
    if tree[0] == "prim":
        acc.extend(abs(x) for x in tree[2])
    else:
        for sub in tree[1:]:
            if isinstance(sub, tuple):
                numbers_of(sub, acc)
    return acc


def occ_build(gmsh, path):
    """Rebuilds every tlo of the .geo as OpenCASCADE solids (fragmented so that
    interfaces are shared) and returns (volume tags per tlo, exact total volume,
    {tlo index: maxh}). Half-spaces and infinite cylinders/cones become large
    boxes/cylinders/cones clipped by a universe box much larger than the numbers
    in the file; a cone is one nappe (from its apex through both circles)."""
    g = read_geo(path)
    occ = gmsh.model.occ
    big = 10 * max([1.0] + numbers_of(("or",) + tuple(g["solids"].values()), [])) + 1
    L = 4 * big

    def universe():
        return [(3, occ.addBox(-big, -big, -big, 2 * big, 2 * big, 2 * big))]

    def to_axis(dimtags, n, origin):
        # rotate the z axis onto n, then move the origin to `origin`
        n = [x / math.sqrt(sum(y * y for y in n)) for x in n]
        ax = (-n[1], n[0], 0.0)  # z x n
        s = math.sqrt(ax[0] ** 2 + ax[1] ** 2)
        ang = math.atan2(s, n[2])
        if s > 1e-14:
            occ.rotate(dimtags, 0, 0, 0, ax[0], ax[1], ax[2], ang)
        elif n[2] < 0:
            occ.rotate(dimtags, 0, 0, 0, 1, 0, 0, math.pi)
        occ.translate(dimtags, *origin)
        return dimtags

    def prim(kind, v):
        if kind in ("plane", "plain"):
            p, n = v[0:3], v[3:6]
            return to_axis([(3, occ.addBox(-L, -L, -2 * L, 2 * L, 2 * L, 2 * L))], n, p)
        if kind == "sphere":
            return [(3, occ.addSphere(v[0], v[1], v[2], v[3]))]
        if kind == "orthobrick":
            return [(3, occ.addBox(v[0], v[1], v[2], v[3] - v[0], v[4] - v[1], v[5] - v[2]))]
        if kind == "cylinder":
            a, b, r = v[0:3], v[3:6], v[6]
            d = [b[i] - a[i] for i in range(3)]
            ln = math.sqrt(sum(x * x for x in d))
            u = [x / ln for x in d]
            s = [a[i] - L * u[i] for i in range(3)]
            return [(3, occ.addCylinder(*s, *(2 * L * x for x in u), r))]
        if kind == "cone":
            a, ra, b, rb = v[0:3], v[3], v[4:7], v[7]
            d = [b[i] - a[i] for i in range(3)]
            ln = math.sqrt(sum(x * x for x in d))
            u = [x / ln for x in d]
            if abs(ra - rb) < 1e-12 * max(ra, rb):
                return prim("cylinder", list(a) + list(b) + [ra])
            slope = (rb - ra) / ln  # radius per unit length along u
            t_apex = -ra / slope
            apex = [a[i] + t_apex * u[i] for i in range(3)]
            w = [x if slope > 0 else -x for x in u]  # from the apex toward growing radius
            length = L
            return [(3, occ.addCone(*apex, *(length * x for x in w), 0.0, abs(slope) * length))]
        if kind == "ellipsoid":
            c, e1, e2, e3 = v[0:3], v[3:6], v[6:9], v[9:12]
            dt = [(3, occ.addSphere(0, 0, 0, 1))]
            occ.affineTransform(dt, [e1[0], e2[0], e3[0], c[0], e1[1], e2[1], e3[1], c[1],
                                     e1[2], e2[2], e3[2], c[2]])
            return dt
        if kind == "ellipticcylinder":
            a, e1, e2 = v[0:3], v[3:6], v[6:9]
            ax = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]]
            ln = math.sqrt(sum(x * x for x in ax))
            ax = [x / ln for x in ax]
            dt = [(3, occ.addCylinder(0, 0, -L, 0, 0, 2 * L, 1))]
            occ.affineTransform(dt, [e1[0], e2[0], ax[0], a[0], e1[1], e2[1], ax[1], a[1],
                                     e1[2], e2[2], ax[2], a[2]])
            return dt
        if kind == "torus":
            c, n, R, r = v[0:3], v[3:6], v[6], v[7]
            return to_axis([(3, occ.addTorus(0, 0, 0, R, r))], n, c)
        raise ValueError(f"{path}: primitive {kind!r} is not rebuilt for Gmsh")

    def build(tree):
        op = tree[0]
        if op == "prim":
            return prim(tree[1], tree[2])
        if op == "ref":
            return build(g["solids"][tree[1]])  # a fresh copy per use: OCC booleans consume their inputs
        if op == "not":
            return occ.cut(universe(), build(tree[1]))[0]
        x, y = build(tree[1]), build(tree[2])
        if op == "and":
            return occ.intersect(x, y)[0]
        return occ.fuse(x, y)[0]

    vols, maxh = [], {}
    for k, (name, _) in enumerate(g["tlos"]):
        dt = occ.intersect(build(("ref", name)), universe())[0]
        vols.append(dt)
        mh = g["flags"].get(name, {}).get("maxh")
        if mh:
            maxh[k] = arith(mh)
    occ.synchronize()
    exact = sum(occ.getMass(d, t) for dt in vols for (d, t) in dt)
    if len(vols) > 1:
        flat = [x for dt in vols for x in dt]
        _, child = occ.fragment(flat, [])
        occ.synchronize()
        it = iter(child)
        vols = [[c for _ in dt for c in next(it)] for dt in vols]
        # a volume shared by two tlos' fragments would count twice: keep each once, first tlo wins
        seen = set()
        vols = [[c for c in dt if not (c in seen or seen.add(c))] for dt in vols]
    else:
        occ.synchronize()
    return vols, exact, maxh


def gmsh_sizes(gmsh, vols, maxh, h):
    gmsh.option.setNumber("Mesh.MeshSizeMax", h)
    fields = []
    for k, mh in maxh.items():
        if mh >= h:
            continue
        f = gmsh.model.mesh.field.add("MathEval")
        gmsh.model.mesh.field.setString(f, "F", repr(float(mh)))
        r = gmsh.model.mesh.field.add("Restrict")
        gmsh.model.mesh.field.setNumber(r, "IField", f)
        surf = gmsh.model.getBoundary(vols[k], combined=False, oriented=False)
        curves = gmsh.model.getBoundary(surf, combined=False, oriented=False)
        for key, ents in (("RegionsList", vols[k]), ("FacesList", surf), ("EdgesList", curves)):
            gmsh.model.mesh.field.setNumbers(r, key, sorted({abs(t) for (_, t) in ents}))
        fields.append(r)
    if fields:
        m = gmsh.model.mesh.field.add("Min")
        gmsh.model.mesh.field.setNumbers(m, "FieldsList", fields)
        gmsh.model.mesh.field.setAsBackgroundMesh(m)


# --------------------------------------------------------------------------
# workers (fresh process per run)

def netgen_file(path, tmp):
    """The file as Netgen 6.2 reads it: the paper's `plain` spelled `plane`, and
    arithmetic in primitive arguments (`-2*2`, which Netgen's parser rejects
    with "token ';' expected") replaced by its value. Nothing else changes."""
    text = Path(path).read_text()

    def evaluate(m):
        parts = re.split(r"([,;])", m.group(1))
        return "(" + "".join(p if p in ",;" else f" {arith(p):.17g}" for p in parts) + ")"
    fixed_text = re.sub(r"\bplain\b", "plane", text)
    fixed_text = re.sub(r"\(([-+*/.\deE\s,;]*[*/][-+*/.\deE\s,;()]*)\)", evaluate, fixed_text)
    if fixed_text == text:
        return str(path)
    fixed = Path(tmp) / ("netgen_" + Path(path).name)
    fixed.write_text(fixed_text)
    return str(fixed)


def worker(tool, path, h, out, tmp):
    os.dup2(os.open(os.devnull, os.O_WRONLY), 1)  # the peers' chatter
    import resource
    import numpy as np
    res = {}
    if tool in ("netgen", "netgen-surface"):
        from netgen.csg import CSGeometry
        from netgen.meshing import MeshingStep
        geo = CSGeometry(netgen_file(path, tmp))
        rss0 = rss_now_kib()
        c0, t0 = time.process_time(), time.perf_counter()
        if tool == "netgen":
            mesh = geo.GenerateMesh(maxh=h)
        else:
            mesh = geo.GenerateMesh(maxh=h, perfstepsend=MeshingStep.MESHSURFACE)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        pts = np.array([p.p for p in mesh.Points()])
        if tool == "netgen-surface":  # TetGen's input while ours does not exist
            els = mesh.Elements2D()
            write_smesh(out, pts, np.array([[v.nr - 1 for v in e.vertices] for e in els]),
                        np.array([e.index for e in els]))
            return
        tets = np.array([[v.nr - 1 for v in e.vertices] for e in mesh.Elements3D()])
    elif tool == "volume":
        import gmsh
        gmsh.initialize(["gmsh", "-nopopup"])
        gmsh.option.setNumber("General.Terminal", 0)
        _, exact, _ = occ_build(gmsh, path)
        gmsh.finalize()
        Path(out).write_text(json.dumps({"exact_volume": exact}))
        return
    elif tool.startswith("gmsh"):
        import gmsh
        gmsh.initialize(["gmsh", "-nopopup"])
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        gmsh.option.setNumber("Mesh.Algorithm3D", 1 if tool == "gmsh-delaunay" else 10)
        vols, exact, maxh = occ_build(gmsh, path)
        gmsh_sizes(gmsh, vols, maxh, h)
        rss0 = rss_now_kib()
        c0, t0 = time.process_time(), time.perf_counter()
        gmsh.model.mesh.generate(3)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        index = np.zeros(int(tags.max()) + 1, dtype=np.int64)
        index[tags.astype(np.int64)] = np.arange(len(tags))
        pts = xyz.reshape(-1, 3)
        _, enodes = gmsh.model.mesh.getElementsByType(4)
        tets = index[enodes.astype(np.int64)].reshape(-1, 4)
        gmsh.finalize()
    else:
        raise ValueError(tool)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    res = {"wall_s": wall, "cpu_s": cpu, "peak_rss_kib": peak, "rss_before_kib": rss0}
    res.update(tet_stats(pts, tets))
    Path(out).write_text(json.dumps(res))


def write_smesh(path, pts, tris, marks=None):
    """TetGen's .smesh: nodes numbered from 1, one triangle facet per line."""
    with open(path, "w") as f:
        f.write(f"# surface for TetGen, written by bench/compare_peers_3d.py\n{len(pts)} 3 0 0\n")
        for i, p in enumerate(pts, 1):
            f.write(f"{i} {p[0]!r} {p[1]!r} {p[2]!r}\n")
        f.write(f"{len(tris)} {1 if marks is not None else 0}\n")
        for k, t in enumerate(tris):
            f.write(f"3 {t[0] + 1} {t[1] + 1} {t[2] + 1}" + (f" {int(marks[k])}" if marks is not None else "") + "\n")
        f.write("0\n0\n")


TIME = "/usr/bin/time"


def run_measured(cmd, timeout):
    """Runs cmd; returns (wall s, exit code or "timeout", peak RSS KiB, CPU s, stderr).

    The peak comes from GNU time's %M, not from our own wait4: on Linux a child
    inherits its parent's resident size as its ru_maxrss high-water mark (fork
    copies the address space, exec keeps the maximum), so a child of this
    Python process (tens to hundreds of MiB after reading big meshes) would
    report at least that. /usr/bin/time is a small C process: its child starts
    from its size (~1 MiB). CPU time is wait4's (includes time's child)."""
    use_time = os.path.exists(TIME)
    full = ([TIME, "-f", "@@peak_kib %M"] if use_time else []) + [str(c) for c in cmd]
    errf = tempfile.TemporaryFile()
    t0 = time.perf_counter()
    p = subprocess.Popen(full, stdout=subprocess.DEVNULL, stderr=errf, start_new_session=True)
    deadline = t0 + timeout
    while True:
        pid, status, ru = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() > deadline:
            os.killpg(p.pid, 9)  # time and its child
            os.wait4(p.pid, 0)
            return None, "timeout", None, None, ""
        time.sleep(0.002)
    wall = time.perf_counter() - t0
    rc = os.waitstatus_to_exitcode(status)
    errf.seek(0)
    err = errf.read().decode(errors="replace")
    peak = ru.ru_maxrss
    if use_time:
        m = re.search(r"@@peak_kib (\d+)\s*$", err)
        peak = int(m.group(1)) if m else None
        err = err[:m.start()] if m else err
        sig = re.search(r"Command terminated by signal (\d+)", err)
        if sig:
            rc = -int(sig.group(1))
        err = "\n".join(ln for ln in err.splitlines() if not ln.startswith(("Command exited with non-zero status",
                                                                         "Command terminated by signal")))
    return wall, rc, peak, ru.ru_utime + ru.ru_stime, err


def run_worker(tool, path, h, tmp, timeout):
    out = Path(tmp) / f"{tool}.json"
    if out.exists():
        out.unlink()
    cmd = ["/usr/bin/python3", str(Path(__file__).resolve()), "--worker", tool, str(path), repr(h), str(out), tmp]
    _, rc, _, _, err = run_measured(cmd, timeout)  # the worker measures its own call and peak
    if rc == "timeout":
        return {"status": f"timeout {timeout:g}s"}
    if rc < 0:
        return {"status": f"n/a: killed by signal {-rc}"}
    if rc != 0 or not out.exists():
        lines = [ln for ln in err.splitlines() if ln.strip()]
        return {"status": "n/a: " + (lines[-1][:100] if lines else f"exit {rc}")}
    r = json.loads(out.read_text())
    r["status"] = "ok"
    return r


def read_mesh_tets(path):
    import meshio
    import numpy as np
    m = meshio.read(str(path))
    tets = [b.data[:, :4] for b in m.cells if b.type in ("tetra", "tetra10")]
    return m.points, (np.vstack(tets) if tets else np.zeros((0, 4), dtype=np.int64))


def run_ours(mesher, path, h, tmp, timeout):
    rep, vol = Path(tmp) / "ours.json", Path(tmp) / "ours.vol"
    for f in (rep, vol):
        if f.exists():
            f.unlink()
    cmd = [str(mesher), str(path), "-h", repr(h), "-o", str(vol), "--report", str(rep), "-q"]
    wall, rc, peak, cpu, err = run_measured(cmd, timeout)
    if rc == "timeout":
        return {"status": f"timeout {timeout:g}s"}
    if rc != 0 or not vol.exists():
        msg = err.strip().splitlines()[-1] if err.strip() else f"exit {rc}"
        return {"status": f"n/a: {msg[:100]}"}
    r = {"status": "ok", "wall_s": wall, "cpu_s": cpu, "peak_rss_kib": peak}
    try:
        pts, tets = read_mesh_tets(vol)
        r.update(tet_stats(pts, tets))
    except Exception as e:  # our .vol unreadable here: take the report's numbers and say so
        rv = json.loads(rep.read_text()).get("volume", {}) if rep.exists() else {}
        r.update(tets=rv.get("tets"), min_dihedral=rv.get("min_dihedral"), max_dihedral=rv.get("max_dihedral"),
                 radius_ratio_mean=rv.get("radius_ratio_mean"), pct_below_20=rv.get("pct_min_dihedral_below_20"),
                 volume=rv.get("volume"), note=f"quality from our report ({type(e).__name__} reading the .vol)")
    if rep.exists():
        t = json.loads(rep.read_text()).get("timings_s", {})
        r["timings"] = t
    return r


def tetgen_input(mesher, path, h, tmp, timeout):
    """(smesh path, label) from our --stage surface, else from Netgen's surface stage."""
    surf = Path(tmp) / "ours_surface.vtu"
    smesh = Path(tmp) / "surface.smesh"
    for f in Path(tmp).glob("surface*"):
        f.unlink()
    if surf.exists():
        surf.unlink()
    p = subprocess.run([str(mesher), str(path), "-h", repr(h), "--stage", "surface", "-o", str(surf), "-q"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=timeout)
    if p.returncode == 0 and surf.exists():
        import meshio
        import numpy as np
        m = meshio.read(str(surf))
        tris = np.vstack([b.data[:, :3] for b in m.cells if b.type in ("triangle", "triangle6")])
        write_smesh(smesh, m.points, tris)
        return smesh, "tetgen (our surface)"
    cmd = ["/usr/bin/python3", str(Path(__file__).resolve()), "--worker", "netgen-surface", str(path), repr(h),
           str(smesh), tmp]
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=timeout)
    if p.returncode == 0 and smesh.exists():
        return smesh, "tetgen (Netgen's surface)"
    lines = [ln for ln in p.stderr.splitlines() if ln.strip()]
    return None, "n/a: no surface mesh (" + (lines[-1][:80] if lines else f"exit {p.returncode}") + ")"


def run_tetgen(smesh, h, timeout):
    import numpy as np
    base = smesh.with_suffix("")
    for f in smesh.parent.glob(base.name + ".1.*"):
        f.unlink()
    vol = h ** 3 / (6 * math.sqrt(2))  # the regular tet of edge h
    wall, rc, peak, cpu, err = run_measured(["tetgen", f"-pq1.414a{vol:.6g}", "-Q", str(smesh)], timeout)
    if rc == "timeout":
        return {"status": f"timeout {timeout:g}s"}
    if rc != 0:
        return {"status": f"n/a: tetgen exit {rc}"}

    def table(fname, ncols):
        rows = [ln.split("#", 1)[0].split() for ln in Path(fname).read_text().splitlines()]
        rows = [r for r in rows if r]
        return rows[0], np.array([r[:ncols] for r in rows[1:]], dtype=float)
    _, node = table(str(base) + ".1.node", 4)
    _, ele = table(str(base) + ".1.ele", 5)
    first = int(node[0, 0])
    r = {"status": "ok", "wall_s": wall, "cpu_s": cpu, "peak_rss_kib": peak}
    r.update(tet_stats(node[:, 1:4], ele[:, 1:5].astype(np.int64) - first))
    return r


# --------------------------------------------------------------------------
# table

def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_COLS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)


def fmt_t(v):
    return "—" if v is None else (f"{v:.3g}" if v < 100 else f"{v:.0f}")


def fmt_rate(n, t):
    if not n or not t:
        return "—"
    v = n / t
    return f"{v / 1e6:.2f} M" if v >= 1e6 else (f"{v / 1e3:.1f} k" if v >= 1e3 else f"{v:.0f}")


def markdown(rows):
    head = ["input", "h", "tool", "wall s (median)", "CPU s", "peak RSS MiB", "tets", "tets/s", "min dihedral",
            "max dihedral", "mean radius ratio", "% tets < 20°", "volume error", "peer / our wall",
            "peer / our CPU"]
    out = ["| " + " | ".join(head) + " |", "| --- | ---: | --- | " + " | ".join(["---:"] * (len(head) - 3)) + " |"]
    for r in rows:
        if r["status"] != "ok":
            out.append(f"| {r['input']} | {r['h']:g} | {r['label']} | {r['status']} |" + " |" * (len(head) - 4))
            continue
        mem = f"{r['peak_rss_mib']:.0f}" + (f" ({r['rss_before_mib']:.0f} before)" if r.get("rss_before_mib") else "")
        verr = r.get("volume_error")
        cells = [r["input"], f"{r['h']:g}", r["label"], fmt_t(r["wall_s"]), fmt_t(r.get("cpu_s")), mem,
                 str(r["tets"]),
                 fmt_rate(r["tets"], r["wall_s"]), f"{r['min_dihedral']:.1f}", f"{r['max_dihedral']:.1f}",
                 f"{r['radius_ratio_mean']:.3f}", f"{r['pct_below_20']:.2f}",
                 "—" if verr is None else f"{100 * verr:+.3f} %",
                 "1" if r["tool"] == "ours" else (f"{r['ratio']:.2f}x" if r.get("ratio") else "—"),
                 "1" if r["tool"] == "ours" else (f"{r['cpu_ratio']:.2f}x" if r.get("cpu_ratio") else "—")]
        out.append("| " + " | ".join(cells) + " |")
    return "\n".join(out)


def goals(rows, scaled_names):
    """Issue 8's goals, judged plainly from the rows: a row where our mesher
    failed, timed out or was not run counts as not met."""
    by = {}
    for r in rows:
        by.setdefault((r["input"], r["h"]), {})[r["tool"]] = r
    ok = lambda c, t: t in c and c[t]["status"] == "ok"  # noqa: E731
    verdict = lambda yes: "**met**" if yes else "**not met**"  # noqa: E731
    out = []
    ours_all = [c for c in by.values() if "ours" in c]
    ours_bad = [c["ours"] for c in ours_all if not ok(c, "ours")]
    if ours_bad:
        kinds = {}
        for r in ours_bad:
            st = r["status"]
            k = ("timeout" if st.startswith("timeout") else "not run (deadline)" if st.startswith("not run")
                 else "error")
            kinds[k] = kinds.get(k, 0) + 1
        out.append(f"* Our mesher gave no mesh on {len(ours_bad)} of {len(ours_all)} rows ("
                   + ", ".join(f"{v} {k}" for k, v in sorted(kinds.items())) + "); those rows meet no goal.")
    ng = [(c["ours"], c["netgen"]) for c in by.values() if ok(c, "ours") and ok(c, "netgen")]
    ng_rows = [c for c in by.values() if "netgen" in c and "ours" in c]
    peers_ng = [c["netgen"] for c in by.values() if ok(c, "netgen")]
    if not ng:
        out.append("* At least 10x Netgen 6.2's end-to-end time on every 3D row, at equal or better minimum dihedral "
                   "angle and mean radius ratio: **not met** (no row has both our mesh and Netgen's).")
    else:
        ratios = [n["wall_s"] / o["wall_s"] for o, n in ng]
        cpu = [n["cpu_s"] / o["cpu_s"] for o, n in ng if n.get("cpu_s") and o.get("cpu_s")]
        both = sum(n["wall_s"] >= 10 * o["wall_s"] and o["min_dihedral"] >= n["min_dihedral"]
                   and o["radius_ratio_mean"] >= n["radius_ratio_mean"] for o, n in ng)
        dih = sum(o["min_dihedral"] >= n["min_dihedral"] for o, n in ng)
        rr = sum(o["radius_ratio_mean"] >= n["radius_ratio_mean"] for o, n in ng)
        out.append(f"* At least 10x Netgen 6.2's end-to-end time on every 3D row at equal or better minimum dihedral "
                   f"and mean radius ratio: {verdict(both == len(ng_rows))}: speed and quality together on {both} of "
                   f"{len(ng_rows)} rows. Netgen's time / ours: {min(ratios):.2f}x to {max(ratios):.2f}x wall"
                   + (f", {min(cpu):.2f}x to {max(cpu):.2f}x CPU" if cpu else "") +
                   f" on the {len(ng)} rows where both meshed ({sum(x >= 10 for x in ratios)} at 10x or more); "
                   f"minimum dihedral no worse than Netgen's on {dih}, mean radius ratio no worse on {rr} of them.")
    if peers_ng:
        out.append(f"* Netgen 6.2 on these rows: minimum dihedral {min(n['min_dihedral'] for n in peers_ng):.1f} to "
                   f"{max(n['min_dihedral'] for n in peers_ng):.1f} degrees, mean radius ratio "
                   f"{min(n['radius_ratio_mean'] for n in peers_ng):.3f} to "
                   f"{max(n['radius_ratio_mean'] for n in peers_ng):.3f} (the bar to meet).")
    big = [c for (name, h), c in by.items() if any(name.startswith(s) and ("100k" in name or "1M" in name)
                                                   for s in scaled_names)]
    gm = [(c["ours"], c["gmsh-delaunay"]) for c in big if ok(c, "ours") and ok(c, "gmsh-delaunay")]
    has_1m = any("1M" in name and ok(c, "ours") for (name, h), c in by.items())
    if not big:
        out.append("* Faster than Gmsh 4.8's Delaunay end to end on the 100k and 1M rows with a better minimum "
                   "dihedral angle: **not measured** (no such rows in this run).")
    else:
        won = sum(g["wall_s"] > o["wall_s"] and o["min_dihedral"] > g["min_dihedral"] for o, g in gm)
        out.append(f"* Faster than Gmsh 4.8's Delaunay end to end on the 100k and 1M rows with a better minimum "
                   f"dihedral angle: {verdict(won == len(big) and has_1m)}: both on {won} of {len(big)} rows"
                   + (f" (faster on {sum(g['wall_s'] > o['wall_s'] for o, g in gm)}, better minimum dihedral on "
                      f"{sum(o['min_dihedral'] > g['min_dihedral'] for o, g in gm)} of the {len(gm)} with both meshes)"
                      if gm else " (no such row has both meshes)")
                   + ("" if has_1m else "; the 1M rows have no mesh of ours in this run") + ".")
    flat_any = False
    for s in scaled_names:
        series = sorted((c["ours"] for (name, h), c in by.items() if name.startswith(s + " (") and ok(c, "ours")),
                        key=lambda o: o["tets"])
        if len(series) >= 2:
            flat_any = True
            per = [o["wall_s"] / o["tets"] * 1e6 for o in series]
            pcpu = [o["cpu_s"] / o["tets"] * 1e6 for o in series]
            mem = series[-1]["peak_rss_mib"] * 2 ** 20 / series[-1]["tets"]
            out.append(f"* {s}: our time per tet {' -> '.join(f'{p:.1f}' for p in per)} us wall, "
                       f"{' -> '.join(f'{p:.1f}' for p in pcpu)} us CPU, from {series[0]['tets']} to "
                       f"{series[-1]['tets']} tets ({max(pcpu) / min(pcpu):.2f}x spread in CPU; goal within 1.5x "
                       f"from 10k to 5M); peak memory {mem:.0f} bytes per tet at {series[-1]['tets']} tets "
                       f"(goal: at most 300 at 5M).")
    # Judged on the series that reach 5M: CPU per tet of the whole process,
    # smallest to largest row, and peak RSS per tet at the 5M row.
    spreads, mems, missing = [], [], []
    for s in scaled_names:
        series = sorted((c["ours"] for (name, h), c in by.items() if name.startswith(s + " (") and ok(c, "ours")),
                        key=lambda o: o["tets"])
        five = [c["ours"] for (name, h), c in by.items() if name == f"{s} (~5M)" and ok(c, "ours")]
        if not five or len(series) < 2:
            missing.append(s)
            continue
        pcpu = [o["cpu_s"] / o["tets"] for o in series]
        spreads.append((s, max(pcpu) / min(pcpu)))
        mems.append((s, five[0]["peak_rss_mib"] * 2 ** 20 / five[0]["tets"], five[0]["tets"]))
    if not spreads:
        out.append("* Time per tet flat within 1.5x from 10k to 5M tets and at most 300 bytes per tet at 5M: "
                   "**not met** (not measured to 5M: no 5M row has a mesh of ours in this run"
                   + ("" if flat_any else "; no scaling series of ours either") + ").")
    else:
        flat = all(x <= 1.5 for _, x in spreads) and not missing
        small = all(b <= 300 for _, b, _ in mems) and not missing
        out.append("* Time per tet flat within 1.5x from 10k to 5M tets: " + verdict(flat) + ": CPU per tet spread "
                   + ", ".join(f"{s} {x:.2f}x" for s, x in spreads)
                   + (f"; no 5M row of ours for {', '.join(missing)}" if missing else "") + ".")
        out.append("* At most 300 bytes per tet at 5M tets: " + verdict(small) + ": "
                   + ", ".join(f"{s} {b:.0f} bytes per tet at {n} tets" for s, b, n in mems)
                   + (f"; no 5M row of ours for {', '.join(missing)}" if missing else "") + ".")
    return "\n".join(out)


# --------------------------------------------------------------------------

def self_test():
    """Checks of this script's own pieces (seconds; no meshing): the quality
    code on tets with known angles, the .geo reading of every shipped example,
    the .smesh writer. Returns the number of failures."""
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
    import join_3d
    join_3d.self_test(check)
    print(f"{len(bad)} failed" if bad else "all passed")
    return len(bad)


def update_readme(md):
    update_readme_block("compare_peers_3d", md, "compare_peers_3d")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("out", nargs="?", default=str(REPO / "out" / "bench"), help="output directory [out/bench]")
    ap.add_argument("--reps", type=int, default=3, help="runs per tool and row, median reported [3]")
    ap.add_argument("--mesher", help="our mesher [build-bench3d/snapshot/head/bin/mesher with --build, else build-bench3d/bin/mesher]")
    ap.add_argument("--build", action="store_true", help="build the committed HEAD (git archive into build-bench3d/snapshot/src, build in .../head)")
    ap.add_argument("--rows", "--only", dest="rows",
                    help="comma-separated substrings of row names to keep (e.g. cone,cube10)")
    ap.add_argument("--sizes", help="scaling sizes to run, comma-separated from 10k,100k,1M,5M [10k,100k]; "
                    "'none' for no scaling rows")
    ap.add_argument("--tools", default=",".join(TOOLS), help=f"tools to run [{','.join(TOOLS)}]")
    ap.add_argument("--no-examples", action="store_true", help="leave out the shipped examples")
    ap.add_argument("--no-scaled", action="store_true", help="leave out the scaling rows")
    ap.add_argument("--large", action="store_true", help="add the ~1M-tet scaling rows (same as --sizes 10k,100k,1M)")
    ap.add_argument("--huge", action="store_true", help="add the ~5M-tet scaling rows")
    ap.add_argument("--timeout", type=float, default=600,
                    help="seconds per single run of any tool; a run over it is killed and its row says "
                         "'timeout' (no further repetitions of that tool on that row) [600]")
    ap.add_argument("--tool-timeout", default="",
                    help="per-tool timeouts overriding --timeout, e.g. ours=120,netgen=300")
    ap.add_argument("--deadline", help="HH:MM (today, local time) or seconds from now: no run starts after it "
                    "and no run outlives it; rows not finished say 'not run: deadline'; the table is written anyway")
    ap.add_argument("--single-above", type=float, default=0,
                    help="a tool whose first run on a row took longer than this many seconds (wall) is not "
                         "repeated on that row (its label says so); 0: always --reps runs [0]")
    ap.add_argument("--peers-once-without-ours", action="store_true",
                    help="on a row where our mesher gave no mesh, run each peer once (no ratio can be formed)")
    ap.add_argument("--note", action="append", default=[],
                    help="a line to add under the table's header (e.g. why the 1M rows were not run); repeatable")
    ap.add_argument("--check-rebuild", action="store_true",
                    help="only compare the Gmsh (OpenCASCADE) rebuild's volume with the closed forms")
    ap.add_argument("--join", nargs="+", metavar="DIR[:TOOLS][@ROWS]",
                    help="mesh nothing: join the tables of earlier runs (each DIR's compare_peers_3d.csv and the "
                         "header of its .md, or a markdown FILE with a table of this script, whose rows are "
                         "medians; runs made at the same time, e.g. the 5M rows beside the others) into "
                         "one table and one judgement of the goals, written to OUT; DIR:netgen,tetgen takes only "
                         "those tools' rows from DIR, DIR@1M only the rows whose name contains 1M")
    ap.add_argument("--update-readme", action="store_true", help="replace the generated block in bench/README.md")
    ap.add_argument("--self-test", action="store_true", help="check the quality code, .geo reading and .smesh writer")
    ap.add_argument("--worker", nargs=5, metavar=("TOOL", "FILE", "H", "OUT", "TMP"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        worker(a.worker[0], a.worker[1], float(a.worker[2]), a.worker[3], a.worker[4])
        return 0
    if a.self_test:
        try:
            import numpy  # noqa: F401
        except ImportError:
            print("compare_peers_3d: --self-test needs numpy (python3-numpy): skipped")
            return 77  # ctest's SKIP_RETURN_CODE
        return 1 if self_test() else 0

    outdir = Path(a.out)
    if a.join:
        from join_3d import join_runs
        md = join_runs(a.join, outdir, sys.argv[1:])
        if a.update_readme:
            update_readme(md)
        print(md)
        return 0
    outdir.mkdir(parents=True, exist_ok=True)
    files = {n: REPO / "examples" / "csg" / f"{n}.geo" for n in CASES}
    for n, text in GENERATED.items():
        files[n] = outdir / f"{n}.geo"
        files[n].write_text(text)

    if a.check_rebuild:
        bad = 0
        with tempfile.TemporaryDirectory(prefix="compare_peers_3d_") as tmp:
            for n in sorted(set(CASES) | set(GENERATED)):
                r = run_worker("volume", files[n], 1.0, tmp, a.timeout)
                exact = r.get("exact_volume")
                cf = CLOSED_FORM.get(n)
                rel = (exact - cf) / cf if exact is not None and cf else None
                bad += rel is not None and abs(rel) > 1e-6 or exact is None
                print(f"{n:20s} OCC volume {exact if exact is None else f'{exact:.6f}'}  closed form "
                      f"{'—' if cf is None else f'{cf:.6f}'}  rel. diff {'—' if rel is None else f'{rel:.1e}'}"
                      + ("" if exact is not None else f"  {r['status']}"))
        return 1 if bad else 0

    commit = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    if a.build:
        try:
            mesher, full = snapshot_build(REPO / "build-bench3d" / "snapshot", 2)
        except subprocess.CalledProcessError as e:
            sys.exit(f"compare_peers_3d: building the committed HEAD failed ({' '.join(map(str, e.cmd[:3]))} ...)")
        built = f"commit {full[:10]} (git archive of HEAD, build-bench3d/snapshot/head)"
    else:
        mesher = Path(a.mesher) if a.mesher else REPO / "build-bench3d" / "bin" / "mesher"
        dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--", "runtime", "rules", "rulec",
                                "generated", "grammar"], capture_output=True, text=True).stdout.strip()
        shown = mesher.relative_to(REPO) if mesher.is_absolute() and mesher.is_relative_to(REPO) else mesher
        stamp = datetime.datetime.fromtimestamp(mesher.stat().st_mtime).strftime("%H:%M") if mesher.exists() else "?"
        built = f"{shown} (built {stamp}; working tree at {commit} when run" + \
                (", with uncommitted changes)" if dirty else ")")
    have_mesher = Path(mesher).exists()
    peers_ok = ensure_peers()
    tools = [t for t in a.tools.split(",") if t in TOOLS]

    rows_in = []  # (row name, file, h)
    if not a.no_examples:
        rows_in += [(n, files[n], h) for n, h in CASES.items()]
    all_sizes = ["10k", "100k", "1M", "5M"]
    if a.sizes:
        sizes = [] if a.sizes == "none" else [x.strip() for x in a.sizes.split(",") if x.strip()]
        bad = [x for x in sizes if x not in all_sizes]
        if bad:
            sys.exit(f"compare_peers_3d: unknown size(s) {','.join(bad)} (choose from {','.join(all_sizes)})")
    else:
        sizes = ["10k", "100k"] + (["1M"] if a.large or a.huge else []) + (["5M"] if a.huge else [])
    if a.no_scaled:
        sizes = []
    for n, hs in SCALED.items():
        rows_in += [(f"{n} (~{s})", files[n], hs[s]) for s in all_sizes if s in sizes]
    if a.rows:
        rows_in = [r for r in rows_in if any(k in r[0] for k in a.rows.split(","))]
    not_selected = [s for s in all_sizes if s not in sizes]
    tool_timeout = {t: a.timeout for t in TOOLS}
    for item in filter(None, a.tool_timeout.split(",")):
        t, _, v = item.partition("=")
        if t not in TOOLS:
            sys.exit(f"compare_peers_3d: --tool-timeout: unknown tool {t!r}")
        tool_timeout[t] = float(v)
    deadline = None  # time.time() value
    if a.deadline:
        if ":" in a.deadline:
            hh, mm = (int(x) for x in a.deadline.split(":"))
            now = datetime.datetime.now()
            deadline = now.replace(hour=hh, minute=mm, second=0, microsecond=0).timestamp()
        else:
            deadline = time.time() + float(a.deadline)

    started, stamp, load0 = time.time(), datetime.datetime.now().strftime("%Y-%m-%d %H:%M"), os.getloadavg()[0]
    loads = [load0]
    rows, exact_cache = [], {}
    cut = []  # (row, tool) stopped by the deadline

    def budget(tool):
        """(timeout for the next run of tool, True if the deadline shortened it); None: past the deadline."""
        t = tool_timeout.get(tool, a.timeout)
        if deadline is None:
            return t, False
        left = deadline - time.time()
        if left <= 1:
            return None
        return (left, True) if left < t else (t, False)

    def timed_out(r, by_deadline):
        if by_deadline and r["status"].startswith("timeout"):
            r["status"] = "not run: deadline (cut while running)"
        return r

    def write_tables(final):
        v = peer_versions()
        cmdline = "/usr/bin/python3 bench/compare_peers_3d.py " + " ".join(shlex.quote(x) for x in sys.argv[1:])
        skipped = [f"{n} (~{s})" for n in SCALED for s in not_selected]
        lines = [
            f"Measured {stamp} on {machine()}; load average {load0:.1f} at the start, {os.getloadavg()[0]:.1f} "
            f"at the end, {max(loads):.1f} at most between rows (the machine is shared with other engineers' "
            "builds and tests: compare the ratios measured in one run, not absolute times).",
            f"Ours: {built}, one thread. Netgen {v['python3-netgen']}, Gmsh {v['gmsh']}, TetGen {v['tetgen']} "
            "(Debian packages).",
            f"Median of {a.reps} runs per row, runs interleaved; the run took {time.time() - started:.0f} s"
            + ("" if final else " so far (partial table: the run was still going)") +
            f". Timeout per single run: {', '.join(f'{t} {tool_timeout[t]:g} s' for t in tools)}"
            + (f"; deadline {datetime.datetime.fromtimestamp(deadline).strftime('%H:%M')}" if deadline else "")
            + f". Reproduce with `{cmdline.strip()}`."]
        if skipped:
            lines.append(f"Not run (not selected, `--sizes`): {', '.join(skipped)}.")
        if a.single_above:
            lines.append(f"A tool whose first run on a row took over {a.single_above:g} s wall was not repeated "
                         "there (to bound the run; its label says so).")
        if a.peers_once_without_ours:
            lines.append("On a row where our mesher gave no mesh, each peer ran once (no ratio to form).")
        lines += a.note
        md = "\n".join(lines + ["", markdown(rows), "", "Goals of issue 8, computed from the rows above:", "",
                                goals(rows, list(SCALED)), ""])
        (outdir / "compare_peers_3d.md").write_text(md)
        write_csv(outdir / "compare_peers_3d.csv", rows)
        return md

    with tempfile.TemporaryDirectory(prefix="compare_peers_3d_") as tmp:
        for name, path, h in rows_in:
            if budget("ours") is None:
                for tool in tools:
                    rows.append({"input": name, "h": h, "tool": tool, "label": tool if tool == "ours" else
                                 {"netgen": "Netgen 6.2", "gmsh-delaunay": "Gmsh 4.8 Delaunay",
                                  "gmsh-hxt": "Gmsh 4.8 HXT"}.get(tool, tool), "status": "not run: deadline"})
                continue
            if path not in exact_cache:
                # closed form first: OCC's mass of affinely mapped solids (ellipsoid, elliptic
                # cylinder: BSpline surfaces, exact to 1e-15) is integrated only to ~1e-3
                r = run_worker("volume", path, h, tmp, a.timeout) if peers_ok and path.stem not in CLOSED_FORM \
                    else {}
                exact_cache[path] = CLOSED_FORM.get(path.stem) or r.get("exact_volume")
            exact = exact_cache[path]
            runs = {t: [] for t in tools}
            failed, labels, fewer = {}, {t: t for t in tools}, {}
            labels["ours"] = "ours"
            labels["netgen"], labels["gmsh-delaunay"], labels["gmsh-hxt"] = "Netgen 6.2", "Gmsh 4.8 Delaunay", \
                "Gmsh 4.8 HXT"
            smesh = None
            if "tetgen" in tools:
                if not shutil.which("tetgen"):
                    failed["tetgen"] = {"status": "n/a: tetgen not installed"}
                elif have_mesher or peers_ok:
                    try:
                        smesh, lab = tetgen_input(mesher if have_mesher else "false", path, h, tmp,
                                                  (budget("tetgen") or (1, 0))[0])
                    except subprocess.TimeoutExpired:
                        smesh, lab = None, "n/a: no surface mesh (timeout)"
                    if smesh is None:
                        failed["tetgen"] = {"status": lab}
                    else:
                        labels["tetgen"] = lab
            for rep in range(a.reps):
                for tool in tools:
                    if tool in failed:
                        continue
                    b = budget(tool)
                    if b is None:
                        r = {"status": "not run: deadline"}
                    elif tool == "ours":
                        r = timed_out(run_ours(mesher, path, h, tmp, b[0]), b[1]) if have_mesher else \
                            {"status": f"n/a: {mesher} not built"}
                    elif tool == "tetgen":
                        r = timed_out(run_tetgen(smesh, h, b[0]), b[1])
                    elif not peers_ok:
                        r = {"status": "n/a: peer not installed"}
                    else:
                        r = timed_out(run_worker(tool, path, h, tmp, b[0]), b[1])
                    if r["status"].startswith("not run: deadline") and runs[tool]:
                        failed[tool], fewer[tool] = None, "deadline"  # the finished runs stay: median of fewer
                        print(f"[{time.time() - started:7.1f}s] {name} h={h:g} {tool} rep {rep + 1}: deadline",
                              file=sys.stderr, flush=True)
                        continue
                    if r["status"] != "ok":
                        failed[tool] = r  # a failure repeats: do not spend the time again
                    runs[tool].append(r)
                    if r["status"] == "ok" and rep == 0 and a.reps > 1 and 0 < a.single_above < r["wall_s"]:
                        failed[tool], fewer[tool] = None, f"first over {a.single_above:g} s"
                    if r["status"] == "ok" and rep == 0 and a.reps > 1 and a.peers_once_without_ours and \
                            tool != "ours" and failed.get("ours"):
                        failed[tool], fewer[tool] = None, "no mesh of ours on this row"
                    print(f"[{time.time() - started:7.1f}s] {name} h={h:g} {tool} rep {rep + 1}: {r['status']}"
                          + (f" {r['wall_s']:.3f}s {r['tets']} tets" if r["status"] == "ok" else ""),
                          file=sys.stderr, flush=True)
            ours = None
            for tool in tools:
                row = {"input": name, "h": h, "tool": tool, "label": labels[tool]}
                if failed.get(tool):
                    row["status"] = failed[tool]["status"]
                    rows.append(row)
                    continue
                rr = runs[tool]
                if len(rr) < a.reps:
                    row["label"] += f" ({len(rr)} of {a.reps} runs: {fewer.get(tool, 'deadline')})"
                last = rr[-1]
                row.update({k: last.get(k) for k in ("tets", "points", "min_dihedral", "max_dihedral",
                                                      "radius_ratio_mean", "pct_below_20", "volume", "inverted")})
                row.update(status="ok", reps=len(rr), wall_s=statistics.median(r["wall_s"] for r in rr),
                           cpu_s=statistics.median(r["cpu_s"] for r in rr),
                           peak_rss_mib=max(r["peak_rss_kib"] for r in rr) / 1024,
                           rss_before_mib=(last["rss_before_kib"] / 1024) if last.get("rss_before_kib") else None,
                           wall_s_all=" ".join(f"{r['wall_s']:.4f}" for r in rr),
                           cpu_s_all=" ".join(f"{r['cpu_s']:.4f}" for r in rr), exact_volume=exact,
                           volume_error=(row["volume"] - exact) / exact if exact and row.get("volume") else None)
                if row.get("tets"):
                    row["bytes_per_tet"] = row["peak_rss_mib"] * 2 ** 20 / row["tets"]
                if tool == "ours":
                    ours = row
                    tm = [r.get("timings") or {} for r in rr]
                    if all("volume front" in t for t in tm):
                        row["front_s"] = statistics.median(t["volume front"] for t in tm)
                        row["improve_s"] = statistics.median(t.get("volume improve", 0) for t in tm)
                        row["front_s_all"] = " ".join(f"{t['volume front']:.4f}" for t in tm)
                        row["improve_s_all"] = " ".join(f"{t.get('volume improve', 0):.4f}" for t in tm)
                        row["label"] += f" (volume front {fmt_t(row['front_s'])} s, improve {fmt_t(row['improve_s'])} s)"
                elif ours:
                    row["ratio"] = row["wall_s"] / ours["wall_s"]
                    if ours.get("cpu_s") and row.get("cpu_s"):
                        row["cpu_ratio"] = row["cpu_s"] / ours["cpu_s"]
                if row.get("inverted"):
                    row["label"] += f" ({row['inverted']} inverted tets)"
                rows.append(row)
            loads.append(os.getloadavg()[0])
            write_tables(final=False)  # a partial table survives a killed run

    md = write_tables(final=True)
    if a.update_readme:
        update_readme(md)
    print(md)
    return 0


if __name__ == "__main__":
    sys.exit(main())
