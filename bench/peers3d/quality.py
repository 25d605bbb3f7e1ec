"""Mesh quality, one code for every tool (numpy, from the vertex coordinates)."""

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
