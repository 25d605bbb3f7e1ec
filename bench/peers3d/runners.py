"""The runs of each tool, from the parent process: ours and TetGen as
measured processes, Netgen and Gmsh through a fresh worker process
(peers3d.worker). Each returns {"status": "ok", "wall_s", "cpu_s",
"peak_rss_kib", quality...} or {"status": "timeout ..."|"n/a: ..."}."""

import json
import math
import subprocess
from pathlib import Path

from peers3d.meshfiles import read_mesh_tets, write_smesh
from peers3d.measure import run_measured
from peers3d.quality import tet_stats

# the command line that starts a worker (its hidden --worker flag)
ENTRY = Path(__file__).resolve().parents[1] / "compare_peers_3d.py"


def run_worker(tool, path, h, tmp, timeout):
    out = Path(tmp) / f"{tool}.json"
    if out.exists():
        out.unlink()
    cmd = ["/usr/bin/python3", str(ENTRY), "--worker", tool, str(path), repr(h), str(out), tmp]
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
    cmd = ["/usr/bin/python3", str(ENTRY), "--worker", "netgen-surface", str(path), repr(h),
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
