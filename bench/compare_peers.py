#!/usr/bin/python3
"""Side-by-side benchmark: our mesher against Netgen 6.2, Gmsh 4.8 (and TetGen
1.5 for 3D) on the same inputs, in the same run (issues 3 and 8).

    /usr/bin/python3 bench/compare_peers.py --build          # the table in bench/README.md
    /usr/bin/python3 bench/compare_peers.py --reps 5 --only lens,square
    /usr/bin/python3 bench/compare_peers.py --mesher build-bench/bin/mesher --no-large

What is measured (wall clock, median of --reps runs, runs interleaved so that
load drifts hit every tool alike):
  * ours: the whole `mesher FILE -h H -o OUT.vol --report R.json -q` process
    (start-up, reading, boundary, front, improvement, check, writing the .vol),
    plus, for fairness, front + improve from the report's timings_s;
  * Netgen: the GenerateMesh(maxh=h) call only (2D: boundary, front and its
    3 optimisation steps; 3D: the whole CSG pipeline), in a fresh Python
    process per run; import and geometry loading are not timed;
  * Gmsh: gmsh.model.mesh.generate(dim) only, one thread, default algorithms
    (2D Frontal-Delaunay), the geometry rebuilt with the OpenCASCADE kernel
    from our own reading of the .in2d file (not timed);
  * TetGen (3D, when our surface mesher exists): the `tetgen -pq1.414a..`
    process on our surface mesh.
Peak memory is ru_maxrss of the run's own process (os.wait4 for ours and
TetGen, getrusage(RUSAGE_SELF) inside the peer's worker process, which
includes the Python interpreter and the peer's library: "rss before" is the
worker's resident size just before the timed call).
Quality is computed here, from the vertex coordinates, with one formula for
every tool: min angle (degrees) and mean of 4 sqrt(3) A / (l1^2+l2^2+l3^2)
for triangles (the same as runtime/check/quality.cpp); min dihedral angle and
mean normalised radius ratio 3 r_in / r_circ for tets. Our own rows use the
report of the mesher, which computes the same quantities.
"""

import argparse
import csv
import datetime
import json
import math
import os
import platform
import re
import resource
import shlex
import shutil
import statistics
import subprocess
import sys
import tarfile
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]

# h per shipped 2D example, chosen so that each has roughly 1k-20k triangles
# (the file's own -maxh values still apply on top).
CASES_2D = {
    "airfoil_bspline": 0.05,
    "channel_cylinder": 0.02,
    "lens": 0.02,
    "lshape_two_materials": 0.03,
    "notched_plate": 0.05,
    "square_hole": 0.02,
    "two_squares_new": 0.02,
}
# The generated unit square for scaling: about 22k and 110k triangles
# (triangles ~ 2.2 / h^2 on the unit square).
LARGE_2D_H = [0.01, 0.0045]

# h per shipped 3D example (a tenth or so of the size; file -maxh applies).
CASES_3D = {
    "ball_in_block": 2.0,
    "cone": 2.0,
    "cube": 1.0,
    "cylinder_planes": 1.5,
    "ellipsoid": 2.0,
    "elliptic_cylinder": 1.0,
    "p1_cylsphere": 15.0,
    "p2_tool": 15.0,
    "p3_cubespheres": 10.0,
    "torus": 1.5,
    "torus_cut": 1.5,
    "two_cylinders": 2.0,
}

COLUMNS = ["input", "dim", "h", "tool", "status", "wall_s", "cpu_s", "elements", "elements_per_s",
           "min_angle", "mean_quality", "ratio_peer_over_ours", "ratio_cpu_peer_over_ours", "ours_front_improve_s",
           "ratio_peer_over_ours_front_improve", "ours_mesh_s", "ratio_rate_ours_over_peer_mesh", "peak_rss_mib",
           "rss_before_mib", "reps",
           "wall_s_all"]


# --------------------------------------------------------------------------
# quality, one formula for every tool

def triangle_quality(pts, tris):
    import numpy as np
    p = np.asarray(pts, dtype=float)[:, :2]
    t = np.asarray(tris, dtype=np.int64)
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    ab, bc, ca = b - a, c - b, a - c
    l2 = [(v * v).sum(axis=1) for v in (ab, bc, ca)]
    area = 0.5 * np.abs(ab[:, 0] * (c - a)[:, 1] - ab[:, 1] * (c - a)[:, 0])
    q = 4 * math.sqrt(3) * area / (l2[0] + l2[1] + l2[2])

    def angle(u, v):  # angle between u and v
        cosv = (u * v).sum(axis=1) / np.sqrt((u * u).sum(axis=1) * (v * v).sum(axis=1))
        return np.degrees(np.arccos(np.clip(cosv, -1, 1)))
    amin = np.minimum(np.minimum(angle(ab, -ca), angle(bc, -ab)), angle(ca, -bc))
    return float(amin.min()), float(q.mean())


def tet_quality(pts, tets):
    import numpy as np
    p = np.asarray(pts, dtype=float)
    t = np.asarray(tets, dtype=np.int64)
    v = [p[t[:, i]] for i in range(4)]
    a, b, c = v[1] - v[0], v[2] - v[0], v[3] - v[0]
    det = (a * np.cross(b, c)).sum(axis=1)
    vol = np.abs(det) / 6
    # face k is opposite vertex k; outward normals
    faces = [(1, 2, 3), (0, 3, 2), (0, 1, 3), (0, 2, 1)]
    normals, areas = [], []
    sign = np.sign(det)[:, None]
    for (i, j, k) in faces:
        n = np.cross(v[j] - v[i], v[k] - v[i]) * sign
        ln = np.linalg.norm(n, axis=1)
        areas.append(0.5 * ln)
        normals.append(n / ln[:, None])
    dmin = np.full(len(t), np.inf)
    for k in range(4):
        for l in range(k + 1, 4):
            cosv = np.clip((normals[k] * normals[l]).sum(axis=1), -1, 1)
            dmin = np.minimum(dmin, 180 - np.degrees(np.arccos(cosv)))
    r_in = 3 * vol / sum(areas)
    num = ((a * a).sum(axis=1)[:, None] * np.cross(b, c) + (b * b).sum(axis=1)[:, None] * np.cross(c, a)
           + (c * c).sum(axis=1)[:, None] * np.cross(a, b))
    r_circ = np.linalg.norm(num, axis=1) / np.abs(2 * det)
    return float(dmin.min()), float((3 * r_in / r_circ).mean())


def rss_now_kib():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * (os.sysconf("SC_PAGE_SIZE") // 1024)


# --------------------------------------------------------------------------
# .in2d reading for the Gmsh rebuild (our own reading of the format: see
# runtime/geom2d/README.md "Format facts"; only what the Gmsh rebuild needs)

NUM = re.compile(r"^[+-]?(\d+\.?\d*|\.\d+)([eE][+-]?\d+)?$")


def in2d_tokens(path):
    toks = []
    for ln, line in enumerate(Path(path).read_text(encoding="utf-8-sig").splitlines(), 1):
        for tok in line.split("#", 1)[0].split():
            toks.append((tok, ln))
    return toks


def parse_flags(tok):
    m = re.match(r"^-(\w+)(?:=(.*))?$", tok)
    return (m.group(1), m.group(2)) if m else None


def read_in2d(path):
    """{'points': {id: (x, y, maxh)}, 'segs': [dict], 'mats': {dom: maxh}}"""
    toks = in2d_tokens(path)
    i = 0
    header = toks[0][0]
    i = 2  # header, grading
    pts, segs, mats = {}, [], {}

    def isflag(k):
        return k < len(toks) and toks[k][0].startswith("-") and not NUM.match(toks[k][0])

    def take_flags(k, item, line):
        # flags may follow on the next lines; a bare number on the same line
        # as the item is an old-style refinement factor
        while k < len(toks):
            if isflag(k):
                name, val = parse_flags(toks[k][0])
                item[name] = val
                line = toks[k][1]
                k += 1
            elif toks[k][1] == line and NUM.match(toks[k][0]):
                k += 1
            else:
                break
        return k

    def read_point(k):
        pid, x, y = int(toks[k][0]), float(toks[k + 1][0]), float(toks[k + 2][0])
        item = {}
        k = take_flags(k + 3, item, toks[k][1])
        pts[pid] = (x, y, float(item["maxh"]) if "maxh" in item else None)
        return k

    def read_seg(k):
        line = toks[k][1]
        s = {"left": int(toks[k][0]), "right": int(toks[k + 1][0]), "type": toks[k + 2][0]}
        k += 3
        if s["type"] in ("2", "3", "4"):
            n = int(s["type"]) if s["type"] != "4" else 3
            s["pids"] = [int(toks[k + j][0]) for j in range(n)]
            line = toks[k + n - 1][1]
            k += n
        elif s["type"] == "bsplinepoints":
            n, order = int(toks[k][0]), int(toks[k + 1][0])
            s["order"] = order
            s["coords"] = [(float(toks[k + 2 + 2 * j][0]), float(toks[k + 3 + 2 * j][0])) for j in range(n)]
            line = toks[k + 1 + 2 * n][1]
            k += 2 + 2 * n
        else:
            raise ValueError(f"segment type {s['type']} not translated")
        k = take_flags(k, s, line)
        segs.append(s)
        return k

    def read_mat(k):
        dom = int(toks[k][0])
        item = {}
        k = take_flags(k + 2, item, toks[k][1])
        mats[dom] = float(item["maxh"]) if "maxh" in item else None
        return k

    if header == "splinecurves2dv2":
        section = None
        while i < len(toks):
            t = toks[i][0]
            if t in ("points", "segments", "materials"):
                section = t
                i += 1
            elif section == "points":
                i = read_point(i)
            elif section == "segments":
                i = read_seg(i)
            elif section == "materials":
                i = read_mat(i)
            else:
                raise ValueError(f"unexpected {t}")
    elif header == "splinecurves2dnew":
        for reader in (read_point, read_seg, read_mat):
            n = int(toks[i][0])
            i += 1
            for _ in range(n):
                i = reader(i)
    else:
        raise ValueError(f"header {header} not translated")
    return {"points": pts, "segs": segs, "mats": mats}


def spline3_weight(p1, p2, p3):
    d = lambda u, v: math.hypot(u[0] - v[0], u[1] - v[1])
    legs = math.sqrt(0.5 * (d(p1, p2) ** 2 + d(p2, p3) ** 2))
    return 0.5 * d(p1, p3) / legs if legs > 0 else 1.0


def gmsh_build_in2d(gmsh, path, h):
    """Rebuilds the .in2d geometry with the OCC kernel; returns nothing, the
    model is current. Sizes: the global h as MeshSizeMax, point maxh as the
    point's size, curve and domain maxh as constant fields restricted to
    their curves / surfaces (and the surfaces' boundary curves)."""
    g = read_in2d(path)
    occ = gmsh.model.occ
    ptag, coords = {}, {}
    for pid, (x, y, mh) in g["points"].items():
        coords[pid] = (x, y)
    used = set()
    for s in g["segs"]:
        used.update(s.get("pids", []))

    def point_tag(pid):
        if pid not in ptag:
            x, y = coords[pid]
            mh = g["points"].get(pid, (0, 0, None))[2]
            ptag[pid] = occ.addPoint(x, y, 0, min(h, mh) if mh else 0)
        return ptag[pid]

    def pid_at(xy):
        for pid, c in coords.items():
            if abs(c[0] - xy[0]) <= 1e-12 * (1 + abs(xy[0])) and abs(c[1] - xy[1]) <= 1e-12 * (1 + abs(xy[1])):
                return pid
        pid = -(len(coords) + 1)
        coords[pid] = xy
        return pid

    curves = []  # (tag, start pid, end pid, left, right, maxh, polygon)
    for s in g["segs"]:
        if s["type"] == "2":
            a, b = s["pids"]
            tag = occ.addLine(point_tag(a), point_tag(b))
            poly = [coords[a], coords[b]]
        elif s["type"] == "3":
            a, c, b = s["pids"]
            w = spline3_weight(coords[a], coords[c], coords[b])
            tag = occ.addBSpline([point_tag(a), point_tag(c), point_tag(b)], degree=2, weights=[1, w, 1])
            poly = [coords[a], coords[c], coords[b]]
        elif s["type"] == "4":
            a, c, b = s["pids"]
            tag = occ.addCircleArc(point_tag(a), point_tag(c), point_tag(b))
            poly = [coords[a], coords[b]]
        else:  # bsplinepoints: clamped uniform B-spline of the given order
            xy = s["coords"]
            a, b = pid_at(xy[0]), pid_at(xy[-1])
            inner = [occ.addPoint(x, y, 0) for (x, y) in xy[1:-1]]
            tag = occ.addBSpline([point_tag(a)] + inner + [point_tag(b)], degree=s["order"] - 1)
            poly = list(xy)
        mh = float(s["maxh"]) if s.get("maxh") else None
        curves.append((tag, a, b, s["left"], s["right"], mh, poly))

    def loops_of(dom):
        # oriented edges with the domain on the left
        edges = []
        for (tag, a, b, left, right, _, poly) in curves:
            if left == dom:
                edges.append((tag, a, b, poly))
            if right == dom:
                edges.append((-tag, b, a, poly[::-1]))
        unused = list(edges)
        loops = []
        while unused:
            first = unused.pop(0)
            loop = [first]
            while loop[-1][2] != first[1]:
                nxt = next(e for e in unused if e[1] == loop[-1][2])
                unused.remove(nxt)
                loop.append(nxt)
            loops.append(loop)
        return loops

    def area(loop):
        pts = [p for e in loop for p in e[3][:-1]]
        return 0.5 * sum(pts[i][0] * pts[i - 1][1] - pts[i - 1][0] * pts[i][1] for i in range(len(pts)))

    domains = sorted({d for c in curves for d in (c[3], c[4]) if d > 0})
    surf_of = {}
    for dom in domains:
        loops = sorted(loops_of(dom), key=lambda lp: -abs(area(lp)))
        tags = [occ.addCurveLoop([e[0] for e in lp]) for lp in loops]
        surf_of[dom] = occ.addPlaneSurface(tags)
    occ.synchronize()

    gmsh.option.setNumber("Mesh.MeshSizeMax", h)
    fields = []

    def constant(value, curves_list, surfaces_list):
        f = gmsh.model.mesh.field.add("MathEval")
        gmsh.model.mesh.field.setString(f, "F", repr(float(value)))
        r = gmsh.model.mesh.field.add("Restrict")
        gmsh.model.mesh.field.setNumber(r, "IField", f)
        if curves_list:
            gmsh.model.mesh.field.setNumbers(r, "EdgesList", curves_list)
        if surfaces_list:
            gmsh.model.mesh.field.setNumbers(r, "FacesList", surfaces_list)
        fields.append(r)

    for (tag, a, b, left, right, mh, _) in curves:
        if mh and mh < h:
            constant(mh, [tag], [])
    for dom, mh in g["mats"].items():
        if mh and mh < h and dom in surf_of:
            bnd = [c[0] for c in curves if dom in (c[3], c[4])]
            constant(mh, bnd, [surf_of[dom]])
    if fields:
        m = gmsh.model.mesh.field.add("Min")
        gmsh.model.mesh.field.setNumbers(m, "FieldsList", fields)
        gmsh.model.mesh.field.setAsBackgroundMesh(m)


# --------------------------------------------------------------------------
# workers: one fresh process per peer run (its own getrusage)

def worker(tool, path, h, out):
    # The peers print progress on stdout; keep our own stdout clean.
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    res = {}
    dim = 3 if path.endswith(".geo") else 2
    if tool == "netgen":
        if dim == 2:
            from netgen.geom2d import SplineGeometry
            geo = SplineGeometry(path)
        else:
            from netgen.csg import CSGeometry
            text = Path(path).read_text()
            if re.search(r"\bplain\b", text):
                # the paper's spelling; Netgen 6.2 only knows "plane"
                fixed = Path(out).with_suffix(".geo")
                fixed.write_text(re.sub(r"\bplain\b", "plane", text))
                path = str(fixed)
            geo = CSGeometry(path)
        rss0 = rss_now_kib()
        c0, t0 = time.process_time(), time.perf_counter()
        mesh = geo.GenerateMesh(maxh=h)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        pts = [p.p for p in mesh.Points()]
        if dim == 2:
            els = [[v.nr - 1 for v in e.vertices] for e in mesh.Elements2D()]
        else:
            els = [[v.nr - 1 for v in e.vertices] for e in mesh.Elements3D()]
    elif tool == "gmsh":
        import gmsh
        gmsh.initialize(["gmsh", "-nopopup"])
        gmsh.option.setNumber("General.Terminal", 0)
        gmsh.option.setNumber("General.NumThreads", 1)
        if dim == 2:
            gmsh_build_in2d(gmsh, path, h)
        else:
            raise NotImplementedError("the CSG geometry is not rebuilt for Gmsh yet")
        rss0 = rss_now_kib()
        c0, t0 = time.process_time(), time.perf_counter()
        gmsh.model.mesh.generate(dim)
        wall, cpu = time.perf_counter() - t0, time.process_time() - c0
        tags, xyz, _ = gmsh.model.mesh.getNodes()
        import numpy as np
        index = np.zeros(int(tags.max()) + 1, dtype=np.int64)
        index[tags.astype(np.int64)] = np.arange(len(tags))
        pts = xyz.reshape(-1, 3)
        etype = 2 if dim == 2 else 4
        _, enodes = gmsh.model.mesh.getElementsByType(etype)
        els = index[enodes.astype(np.int64)].reshape(-1, dim + 1)
        gmsh.finalize()
    else:
        raise ValueError(tool)
    peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    qmin, qmean = (triangle_quality if dim == 2 else tet_quality)(pts, els)
    res = {"wall_s": wall, "cpu_s": cpu, "elements": len(els), "min_angle": qmin, "mean_quality": qmean,
           "peak_rss_kib": peak, "rss_before_kib": rss0}
    Path(out).write_text(json.dumps(res))


# --------------------------------------------------------------------------
# running the tools

def run_peer(tool, path, h, tmp, timeout):
    out = Path(tmp) / f"{tool}.json"
    if out.exists():
        out.unlink()
    cmd = ["/usr/bin/python3", str(Path(__file__).resolve()), "--worker", tool, str(path), repr(h), str(out)]
    try:
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"status": f"timeout {timeout}s"}
    if p.returncode != 0 or not out.exists():
        lines = [ln for ln in p.stderr.strip().splitlines() if ln.strip()]
        return {"status": "n/a: " + (lines[-1][:80] if lines else f"exit {p.returncode}")}
    r = json.loads(out.read_text())
    r["status"] = "ok"
    return r


def run_child(cmd, timeout):
    """Runs cmd, returns (wall_s, exit status, peak RSS KiB, CPU s, stderr text)."""
    t0 = time.perf_counter()
    errf = tempfile.TemporaryFile()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=errf)
    deadline = t0 + timeout
    while True:
        pid, status, ru = os.wait4(p.pid, os.WNOHANG)
        if pid:
            break
        if time.perf_counter() > deadline:
            p.kill()
            os.wait4(p.pid, 0)
            return None, "timeout", None, None, ""
        time.sleep(0.002)
    wall = time.perf_counter() - t0
    p.returncode = os.waitstatus_to_exitcode(status)
    errf.seek(0)
    return wall, p.returncode, ru.ru_maxrss, ru.ru_utime + ru.ru_stime, errf.read().decode(errors="replace")


def run_ours(mesher, path, h, tmp, timeout):
    rep = Path(tmp) / "ours.json"
    if rep.exists():
        rep.unlink()
    cmd = [str(mesher), str(path), "-h", repr(h), "-o", str(Path(tmp) / "ours.vol"), "--report", str(rep), "-q"]
    wall, rc, peak, cpu, err = run_child(cmd, timeout)
    if rc == "timeout":
        return {"status": f"timeout {timeout}s"}
    if rc != 0:
        msg = err.strip().splitlines()[-1] if err.strip() else f"exit {rc}"
        return {"status": f"n/a: {msg[:80]}"}
    r = json.loads(rep.read_text())
    q = r.get("quality", {})
    t = r.get("timings_s", {})
    if path.suffix == ".geo":
        els, qmin, qmean = q.get("tets"), q.get("min_dihedral"), q.get("radius_ratio_mean")
    else:
        els, qmin, qmean = q.get("triangles", r.get("triangles")), q.get("min_angle"), q.get("quality_mean")
    return {"status": "ok", "wall_s": wall, "cpu_s": cpu, "elements": els, "min_angle": qmin,
            "mean_quality": qmean, "peak_rss_kib": peak, "front_improve_s": t.get("front", 0) + t.get("improve", 0)
            + t.get("surface", 0) + t.get("volume", 0),
            # The span Netgen's GenerateMesh covers: every stage but reading
            # the file, our own validity check and writing the files.
            "mesh_s": sum(v for k, v in t.items() if k not in ("read", "check", "write")),
            "surface_mesh": str(Path(tmp) / "ours.vol")}


def run_tetgen(mesher, path, h, tmp, timeout):
    """TetGen on our surface mesh (needs --stage surface and .mesh output)."""
    surf = Path(tmp) / "surf.mesh"
    p = subprocess.run([str(mesher), str(path), "-h", repr(h), "--stage", "surface", "-o", str(surf), "-q"],
                       stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, timeout=timeout)
    if p.returncode != 0:
        return {"status": "n/a: no surface mesh of ours"}
    vol = h ** 3 / (6 * math.sqrt(2))  # the regular tet of edge h
    wall, rc, peak, cpu, err = run_child(["tetgen", f"-pq1.414a{vol:.6g}", "-Q", str(surf)], timeout)
    if rc != 0:
        return {"status": f"n/a: tetgen exit {rc}"}
    base = surf.with_suffix("")
    node = Path(str(base) + ".1.node").read_text().split("\n")
    ele = Path(str(base) + ".1.ele").read_text().split("\n")
    pts = [list(map(float, ln.split()[1:4])) for ln in node[1:] if ln.strip() and not ln.startswith("#")]
    first = int(node[1].split()[0]) if len(node) > 1 else 0
    els = [[int(x) - first for x in ln.split()[1:5]] for ln in ele[1:] if ln.strip() and not ln.startswith("#")]
    qmin, qmean = tet_quality(pts, els)
    return {"status": "ok", "wall_s": wall, "cpu_s": cpu, "elements": len(els), "min_angle": qmin,
            "mean_quality": qmean, "peak_rss_kib": peak}


# --------------------------------------------------------------------------
# build of the committed tree

def snapshot_build(build_root, jobs):
    """Exports HEAD (git archive: committed files only, never the working
    tree's edits) into BUILD_ROOT/src, rewriting only files whose content
    changed so that ninja rebuilds only what changed, and builds mesher."""
    src = build_root / "src"
    src.mkdir(parents=True, exist_ok=True)
    head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True, text=True,
                          check=True).stdout.strip()
    arch = subprocess.run(["git", "-C", str(REPO), "archive", "--format=tar", head], capture_output=True,
                          check=True).stdout
    with tempfile.TemporaryFile() as f:
        f.write(arch)
        f.seek(0)
        with tarfile.open(fileobj=f) as tar:
            names = set()
            for m in tar.getmembers():
                if not m.isfile():
                    continue
                names.add(m.name)
                data = tar.extractfile(m).read()
                dst = src / m.name
                if dst.exists() and dst.read_bytes() == data:
                    continue
                dst.parent.mkdir(parents=True, exist_ok=True)
                dst.write_bytes(data)
                os.chmod(dst, m.mode)
    for f in src.rglob("*"):  # files deleted in HEAD
        if f.is_file() and str(f.relative_to(src)) not in names:
            f.unlink()
    bdir = build_root / "head"
    subprocess.run(["cmake", "-S", str(src), "-B", str(bdir), "-G", "Ninja", "-DCMAKE_BUILD_TYPE=Release",
                    "-DMESHER_BUILD_TESTS=OFF", "-DMESHER_BUILD_BENCH=OFF"], check=True, stdout=subprocess.DEVNULL)
    subprocess.run(["cmake", "--build", str(bdir), f"-j{jobs}", "--target", "mesher"], check=True,
                   stdout=subprocess.DEVNULL)
    return bdir / "bin" / "mesher", head


def ensure_peers():
    probe = "import numpy, netgen.geom2d, netgen.csg, gmsh"
    ok = subprocess.run(["/usr/bin/python3", "-c", probe], capture_output=True).returncode == 0
    if not ok or not shutil.which("tetgen"):
        subprocess.run([str(REPO / "scripts" / "deps.sh"), "--tools"])
        ok = subprocess.run(["/usr/bin/python3", "-c", probe], capture_output=True).returncode == 0
    return ok


def peer_versions():
    v = {}
    for pkg in ("python3-netgen", "gmsh", "tetgen"):
        p = subprocess.run(["dpkg-query", "-W", "-f=${Version}", pkg], capture_output=True, text=True)
        v[pkg] = p.stdout.strip() if p.returncode == 0 else "missing"
    return v


def update_readme_block(name, md, tool):
    """Replaces the text between <!-- NAME:begin --> and <!-- NAME:end --> in
    bench/README.md by md (the --update-readme of every bench script); says
    so, or that the block is missing, on stderr. True if it was replaced."""
    readme = REPO / "bench" / "README.md"
    begin, end = f"<!-- {name}:begin -->", f"<!-- {name}:end -->"
    text = readme.read_text()
    if begin not in text or end not in text:
        print(f"{tool}: no {begin} ... {end} block in {readme}", file=sys.stderr)
        return False
    pre, rest = text.split(begin, 1)
    readme.write_text(pre + begin + "\n" + md + end + rest.split(end, 1)[1])
    print(f"updated {readme}", file=sys.stderr)
    return True


def machine():
    model, mem = "?", "?"
    try:
        for ln in open("/proc/cpuinfo"):
            if ln.startswith("model name"):
                model = ln.split(":", 1)[1].strip()
                break
        for ln in open("/proc/meminfo"):
            if ln.startswith("MemTotal"):
                mem = f"{int(ln.split()[1]) / 2**20:.1f} GiB"
    except OSError:
        pass
    return f"{os.cpu_count()} cores, {mem}, {model}, {platform.system()} {platform.release()}"


# --------------------------------------------------------------------------
# table

def fmt(v, kind):
    if v is None or v == "":
        return "n/a"
    if kind == "t":
        return f"{v:.3g}" if v < 100 else f"{v:.0f}"
    if kind == "i":
        return f"{int(v)}"
    if kind == "r":
        return f"{v / 1e3:.1f} k" if v >= 1e3 else f"{v:.0f}"
    if kind == "a":
        return f"{v:.1f}"
    if kind == "q":
        return f"{v:.3f}"
    if kind == "x":
        return f"{v:.2f}x"
    if kind == "m":
        return f"{v:.0f}"
    return str(v)


def markdown(rows):
    head = ["input", "h", "tool", "wall s (median)", "CPU s", "elements", "elements/s", "min angle",
            "mean quality", "peer / our wall", "peer / our CPU", "our / peer elements/s, same span", "peak RSS MiB"]
    out = ["| " + " | ".join(head) + " |", "| " + " | ".join(["---"] * 3 + ["---:"] * (len(head) - 3)) + " |"]
    # rows of ours that fail alike (today: every 3D input) become one row
    same = {}
    for r in rows:
        if r["tool"] == "ours" and r["status"] != "ok":
            same.setdefault(r["status"], []).append(r)
    done = set()
    for r in rows:
        if r["status"].startswith("not run") or r["status"] == "n/a: no surface mesh of ours":
            continue  # listed below the table
        if r["tool"] == "ours" and len(same.get(r["status"], [])) > 1:
            if r["status"] in done:
                continue
            done.add(r["status"])
            group = same[r["status"]]
            names = ", ".join(f"{g['input']} ({g['h']:g})" for g in group)
            cells = [names, "see input", "ours", r["status"]] + [""] * (len(head) - 4)
        elif r["status"] != "ok":
            cells = [r["input"], f"{r['h']:g}", r["tool"], r["status"]] + [""] * (len(head) - 4)
        else:
            tool = r["tool"]
            if tool == "ours" and r.get("ours_mesh_s") is not None:
                tool = f"ours (mesh {fmt(r['ours_mesh_s'], 't')} s)"
            mem = fmt(r.get("peak_rss_mib"), "m")
            if r.get("rss_before_mib"):
                mem += f" ({fmt(r['rss_before_mib'], 'm')} before)"
            cells = [r["input"], f"{r['h']:g}", tool, fmt(r["wall_s"], "t"), fmt(r["cpu_s"], "t"),
                     fmt(r["elements"], "i"),
                     fmt(r["elements_per_s"], "r"), fmt(r["min_angle"], "a"), fmt(r["mean_quality"], "q"),
                     fmt(r.get("ratio_peer_over_ours"), "x") if r["tool"] != "ours" else "1",
                     fmt(r.get("ratio_cpu_peer_over_ours"), "x") if r["tool"] != "ours" else "1",
                     fmt(r.get("ratio_rate_ours_over_peer_mesh"), "x") if r["tool"] != "ours" else "",
                     mem]
        out.append("| " + " | ".join(cells) + " |")
    hidden = sorted({f"{r['tool']} ({r['status']})" for r in rows
                     if r["status"].startswith("not run") or r["status"] == "n/a: no surface mesh of ours"})
    if hidden:
        out.append("\nNot in the table: " + "; ".join(hidden) + ".")
    return "\n".join(out)


def goals(rows):
    """Plain statements of the goals of issues 3 and 8, computed from the rows."""
    by = {}
    for r in rows:
        by.setdefault((r["input"], r["h"]), {})[r["tool"]] = r
    out = []
    for dim, name in ((2, "2D"), (3, "3D")):
        pairs = [(c["ours"], c["netgen"]) for c in by.values() if "ours" in c and "netgen" in c
                 and c["ours"]["dim"] == dim]
        ok = [(o, n) for o, n in pairs if o["status"] == "ok" and n["status"] == "ok"]
        if not pairs:
            continue
        if not ok:
            out.append(f"* {name}: no row has both our mesh and Netgen's yet, so the goals are not measured.")
            continue
        ratios = [n["wall_s"] / o["wall_s"] for o, n in ok]
        fast = sum(x >= 10 for x in ratios)
        angle = sum(o["min_angle"] >= n["min_angle"] for o, n in ok)
        quality = sum(o["mean_quality"] >= n["mean_quality"] for o, n in ok)
        word = "angle" if dim == 2 else "dihedral angle"
        out.append(f"* {name}, at least 10x Netgen's time: met on {fast} of {len(ok)} rows (wall-time ratios "
                   f"{min(ratios):.1f}x to {max(ratios):.1f}x, our whole process against Netgen's GenerateMesh "
                   f"call); minimum {word} no worse than Netgen's: "
                   f"{angle} of {len(ok)} rows; mean quality no worse: {quality} of {len(ok)}.")
        same = [n["ratio_rate_ours_over_peer_mesh"] for o, n in ok if n.get("ratio_rate_ours_over_peer_mesh")]
        if same:
            out.append(f"* {name}, like for like (elements per second over the same stages: Netgen's "
                       f"GenerateMesh against our boundary to improvement, no start-up, reading, check or "
                       f"writing on either side): at least 10x on {sum(x >= 10 for x in same)} of {len(same)} "
                       f"rows ({min(same):.1f}x to {max(same):.1f}x).")
        gm = [(c["ours"], c["gmsh"]) for c in by.values() if "ours" in c and "gmsh" in c
              and c["ours"]["dim"] == dim and c["ours"]["status"] == "ok" and c["gmsh"]["status"] == "ok"]
        if gm:
            gr = [g["wall_s"] / o["wall_s"] for o, g in gm]
            ga = sum(o["min_angle"] >= g["min_angle"] for o, g in gm)
            out.append(f"* {name}, faster than Gmsh: {sum(x > 1 for x in gr)} of {len(gm)} rows (ratios "
                       f"{min(gr):.1f}x to {max(gr):.1f}x); minimum {word} no worse than Gmsh's: {ga} of {len(gm)}.")
        # time per element over the scaling rows (the generated square)
        sq = sorted((o for o, n in ok if o["input"].startswith("unit_square")), key=lambda o: o["elements"])
        if len(sq) >= 2:
            per = [o["cpu_s"] / o["elements"] * 1e6 for o in sq]
            out.append(f"* {name}, our CPU time per element from {sq[0]['elements']} to {sq[-1]['elements']} "
                       f"elements: {' -> '.join(f'{p:.1f}' for p in per)} us "
                       f"({max(per) / min(per):.2f}x spread; goal: within 1.5x).")
    return "\n".join(out)


def write_square(path):
    path.write_text("# Unit square, generated by bench/compare_peers.py for the scaling rows.\n"
                    "splinecurves2dv2\n2\n\npoints\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n\nsegments\n"
                    "1 0 2 1 2 -bc=1\n1 0 2 2 3 -bc=1\n1 0 2 3 4 -bc=1\n1 0 2 4 1 -bc=1\n\n"
                    "materials\n1 square\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("out", nargs="?", default=str(REPO / "out" / "bench"),
                    help="directory for compare_peers.csv and .md [out/bench]")
    ap.add_argument("--reps", type=int, default=3, help="runs per tool and input; the median is reported [3]")
    ap.add_argument("--mesher", help="our mesher [build-bench/head/bin/mesher after --build, else "
                                     "build-bench/bin/mesher]")
    ap.add_argument("--build", action="store_true",
                    help="build the committed HEAD (git archive to build-bench/src, build in build-bench/head)")
    ap.add_argument("--jobs", type=int, default=2, help="build parallelism [2]")
    ap.add_argument("--only", help="comma-separated substrings of input names to keep")
    ap.add_argument("--no-large", action="store_true", help="skip the generated large square rows")
    ap.add_argument("--large-h", default=",".join(map(str, LARGE_2D_H)),
                    help=f"h values of the unit square rows [{','.join(map(str, LARGE_2D_H))}]")
    ap.add_argument("--dims", default="2,3", help="which dimensions to run [2,3]")
    ap.add_argument("--3d-peers", dest="peers3d", action="store_true",
                    help="run the 3D peers even where our mesher gives no 3D mesh yet")
    ap.add_argument("--timeout", type=float, default=300, help="seconds per single run [300]")
    ap.add_argument("--update-readme", action="store_true",
                    help="replace the generated block of bench/README.md with the new table")
    ap.add_argument("--worker", nargs=4, metavar=("TOOL", "FILE", "H", "OUT"), help=argparse.SUPPRESS)
    a = ap.parse_args()
    if a.worker:
        worker(a.worker[0], a.worker[1], float(a.worker[2]), a.worker[3])
        return 0

    outdir = Path(a.out)
    outdir.mkdir(parents=True, exist_ok=True)
    commit = subprocess.run(["git", "-C", str(REPO), "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    if a.build:
        try:
            mesher, full = snapshot_build(REPO / "build-bench", a.jobs)
        except subprocess.CalledProcessError as e:
            sys.exit(f"compare_peers: building the committed HEAD failed ({' '.join(map(str, e.cmd[:3]))} ...); "
                     "rerun the command in build-bench/head to see why, or pass --mesher PATH")
        built_from = f"commit {full[:10]} (git archive of HEAD, build-bench/head)"
    else:
        mesher = Path(a.mesher) if a.mesher else REPO / "build-bench" / "bin" / "mesher"
        dirty = subprocess.run(["git", "-C", str(REPO), "status", "--porcelain", "--", "runtime", "rules",
                                "rulec", "generated", "grammar"], capture_output=True, text=True).stdout.strip()
        built_from = f"{mesher} (working tree at {commit}" + (", with uncommitted changes)" if dirty else ")")
    if not Path(mesher).exists():
        sys.exit(f"compare_peers: {mesher} not found; build it or pass --build")
    peers_ok = ensure_peers()
    started = time.time()  # the build above is not part of the run's time
    start_stamp = datetime.datetime.now().strftime('%Y-%m-%d %H:%M')
    load_start = os.getloadavg()[0]

    cases = []
    dims = {int(d) for d in a.dims.split(",")}
    if 2 in dims:
        for name, h in CASES_2D.items():
            cases.append((REPO / "examples" / "in2d" / f"{name}.in2d", h))
        if not a.no_large:
            sq = outdir / "unit_square.in2d"
            write_square(sq)
            for h in a.large_h.split(","):
                cases.append((sq, float(h)))
    if 3 in dims:
        for name, h in CASES_3D.items():
            cases.append((REPO / "examples" / "csg" / f"{name}.geo", h))
    if a.only:
        keep = a.only.split(",")
        cases = [c for c in cases if any(k in c[0].stem for k in keep)]

    rows = []
    with tempfile.TemporaryDirectory(prefix="compare_peers_") as tmp:
        for path, h in cases:
            dim = 3 if path.suffix == ".geo" else 2
            tools = ["ours", "netgen", "gmsh"] + (["tetgen"] if dim == 3 else [])
            runs = {t: [] for t in tools}
            skip = {}
            for rep in range(a.reps):
                for tool in tools:
                    if tool in skip:
                        continue
                    if tool == "ours":
                        r = run_ours(mesher, path, h, tmp, a.timeout)
                    elif not peers_ok and tool != "tetgen":
                        r = {"status": "n/a: peer not installed"}
                    elif dim == 3 and tool != "tetgen" and runs["ours"] and runs["ours"][0]["status"] != "ok" \
                            and not a.peers3d:
                        r = {"status": "not run (no 3D mesh of ours yet; --3d-peers runs it)"}
                    elif tool == "tetgen":
                        r = run_tetgen(mesher, path, h, tmp, a.timeout) if shutil.which("tetgen") \
                            else {"status": "n/a: tetgen not installed"}
                    else:
                        r = run_peer(tool, path, h, tmp, a.timeout)
                    if r["status"] != "ok":
                        skip[tool] = r  # a failure repeats; do not spend the time again
                    runs[tool].append(r)
                    print(f"[{time.time() - started:6.1f}s] {path.name} h={h:g} {tool} rep {rep + 1}: "
                          f"{r['status']}" + (f" {r['wall_s']:.3f}s {r['elements']} el" if r['status'] == "ok"
                                              else ""), file=sys.stderr, flush=True)
            ours_wall = ours_fi = ours_cpu = ours_rate = None
            for tool in tools:
                ok = [r for r in runs[tool] if r["status"] == "ok"]
                row = {"input": path.name, "dim": dim, "h": h, "tool": tool, "reps": len(ok)}
                if len(ok) < len(runs[tool]) or not ok:
                    bad = skip.get(tool) or runs[tool][-1]
                    row.update(status=bad["status"])
                    rows.append(row)
                    continue
                walls = [r["wall_s"] for r in ok]
                med = statistics.median(walls)
                last = ok[-1]
                row.update(status="ok", wall_s=med, cpu_s=statistics.median(r["cpu_s"] for r in ok),
                           elements=last["elements"],
                           elements_per_s=last["elements"] / med if med > 0 else None,
                           min_angle=last["min_angle"], mean_quality=last["mean_quality"],
                           peak_rss_mib=max(r["peak_rss_kib"] for r in ok) / 1024 if last.get("peak_rss_kib")
                           else None,
                           rss_before_mib=last["rss_before_kib"] / 1024 if last.get("rss_before_kib") else None,
                           wall_s_all=" ".join(f"{w:.4f}" for w in walls))
                if tool == "ours":
                    ours_wall, ours_cpu = med, row["cpu_s"]
                    ours_fi = statistics.median(r["front_improve_s"] for r in ok)
                    row["ours_front_improve_s"] = ours_fi
                    ours_mesh = statistics.median(r["mesh_s"] for r in ok)
                    row["ours_mesh_s"] = ours_mesh
                    ours_rate = row["elements"] / ours_mesh if ours_mesh and row["elements"] else None
                else:
                    if ours_wall:
                        row["ratio_peer_over_ours"] = med / ours_wall
                        row["ratio_cpu_peer_over_ours"] = row["cpu_s"] / ours_cpu if ours_cpu else None
                    if ours_fi:
                        row["ratio_peer_over_ours_front_improve"] = med / ours_fi
                    if ours_rate and row["elements_per_s"]:
                        # Like for like: the peer's timed call against our
                        # same stages, per element (the counts differ a little).
                        row["ratio_rate_ours_over_peer_mesh"] = ours_rate / row["elements_per_s"]
                rows.append(row)

    versions = peer_versions()
    cmdline = "/usr/bin/python3 bench/compare_peers.py " + " ".join(shlex.quote(x) for x in sys.argv[1:])
    header = [
        f"Measured {start_stamp} on {machine()};",
        f"load average {load_start:.1f} at the start, {os.getloadavg()[0]:.1f} at the end "
        "(the machine is shared: compare ratios, not absolute times).",
        f"Ours: {built_from}, one thread. Netgen {versions['python3-netgen']}, "
        f"Gmsh {versions['gmsh']}, TetGen {versions['tetgen']} (Debian packages).",
        f"Median of {a.reps} runs per row, runs interleaved; the whole run took "
        f"{time.time() - started:.0f} s. Reproduce with `{cmdline.strip()}`.",
    ]
    md = "\n".join(header) + "\n\n" + markdown(rows) + "\n\nGoals, computed from the rows above:\n\n" + goals(rows) + "\n"
    (outdir / "compare_peers.md").write_text(md)
    with open(outdir / "compare_peers.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS, extrasaction="ignore")
        w.writeheader()
        for r in rows:
            w.writerow(r)
    if a.update_readme:
        update_readme_block("compare_peers", md, "compare_peers")
    print(md)
    print(f"wrote {outdir / 'compare_peers.md'} and {outdir / 'compare_peers.csv'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
