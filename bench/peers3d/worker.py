"""The peers that run inside Python (Netgen, Gmsh), in a fresh process per run
(`compare_peers_3d.py --worker TOOL FILE H OUT TMP`, started by
peers3d.runners.run_worker): only the meshing call is timed; the result
(times, peak RSS, quality) goes to OUT as JSON."""

import json
import os
import time
from pathlib import Path

from compare_peers import rss_now_kib
from peers3d.geo import netgen_file
from peers3d.meshfiles import write_smesh
from peers3d.occ import gmsh_sizes, occ_build
from peers3d.quality import tet_stats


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
