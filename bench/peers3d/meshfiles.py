"""Mesh files in and out: TetGen's .smesh input and the tets of a mesh file (meshio)."""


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



def read_mesh_tets(path):
    import meshio
    import numpy as np
    m = meshio.read(str(path))
    tets = [b.data[:, :4] for b in m.cells if b.type in ("tetra", "tetra10")]
    return m.points, (np.vstack(tets) if tets else np.zeros((0, 4), dtype=np.int64))
