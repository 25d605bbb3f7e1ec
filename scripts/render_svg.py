#!/usr/bin/python3
"""Renders a mesh file to SVG (issue 5, pictures; needs only meshio and numpy).

    /usr/bin/python3 scripts/render_svg.py MESH [-o OUT.svg] [--view AZ,EL | --dir X,Y,Z]

* 2D meshes (triangles in one plane, nothing else): seen from above,
  every triangle coloured by its quality 4 sqrt(3) A / (l1^2 + l2^2 + l3^2)
  (1 = equilateral; the same measure as runtime/check/quality.cpp), (red at 0.6 or
  below, green at 1) with a colour bar and the minimum angle in the caption.
* 3D meshes: the triangles of the file (a surface mesh in .vtu, .vol, .msh,
  .mesh, .stl, ...; for a tet-only file its boundary faces) in orthographic
  projection from a view direction. The default, azimuth -60 and elevation
  30 degrees, looks from above at an angle like the paper's figures 10-12.
  Back faces are culled (the surface is first oriented outward: a closed
  surface with negative enclosed volume is flipped as a whole), the rest is
  drawn far to near (painter's algorithm), flat shaded by the normal, faces
  coloured by their face number when the file carries one, edges thin.

The SVG goes to out/pictures/NAME.svg unless -o says otherwise (out/ is not
in git). Very large meshes make very large SVG files (about 150 bytes per
visible triangle).
"""

import argparse
import math
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]

# face colours (pastel, distinguishable), cycled by face number
PALETTE = [(0.55, 0.75, 0.95), (0.95, 0.70, 0.45), (0.60, 0.85, 0.55), (0.90, 0.55, 0.60),
           (0.75, 0.65, 0.90), (0.95, 0.85, 0.45), (0.55, 0.85, 0.85), (0.85, 0.70, 0.80),
           (0.75, 0.80, 0.55), (0.70, 0.70, 0.70)]
FACE_KEYS = ("face", "surface", "faceindex", "surf", "gmsh:geometrical", "gmsh:physical", "medit:ref", "ref",
             "bc", "cell_tags")


def read_triangles(path):
    """(points (n,3), triangles (m,3) int, face number per triangle or None, True if the file had tets)."""
    import meshio
    m = meshio.read(str(path))
    pts = np.asarray(m.points, dtype=float)
    if pts.shape[1] == 2:
        pts = np.hstack([pts, np.zeros((len(pts), 1))])
    tris, faces, tets = [], [], []
    face_key = None
    for key in FACE_KEYS:
        for name in m.cell_data:
            if name.lower() == key or (key in ("face", "surface") and key in name.lower()):
                face_key = name
                break
        if face_key:
            break
    for bi, block in enumerate(m.cells):
        if block.type in ("triangle", "triangle6"):
            tris.append(np.asarray(block.data[:, :3], dtype=np.int64))
            if face_key is not None:
                faces.append(np.asarray(m.cell_data[face_key][bi]).reshape(-1).astype(np.int64))
        elif block.type in ("tetra", "tetra10"):
            tets.append(np.asarray(block.data[:, :4], dtype=np.int64))
    if tris:
        t = np.vstack(tris)
        f = np.concatenate(faces) if face_key is not None and len(faces) == len(tris) else None
        return pts, t, f, bool(tets)
    if not tets:
        sys.exit(f"render_svg: {path} has neither triangles nor tetrahedra")
    return pts, boundary_of_tets(pts, np.vstack(tets)), None, True


def boundary_of_tets(pts, tets):
    """Faces used by one tet only, oriented with the normal out of that tet."""
    faces = np.vstack([tets[:, [1, 2, 3]], tets[:, [0, 3, 2]], tets[:, [0, 1, 3]], tets[:, [0, 2, 1]]])
    key = np.sort(faces, axis=1)
    _, inv, cnt = np.unique(key, axis=0, return_inverse=True, return_counts=True)
    faces = faces[cnt[inv.reshape(-1)] == 1]
    # orient out of the tet: the face's normal must point away from the opposite vertex,
    # which for positively oriented tets the numbering above gives; flip for negative ones
    a, b, c, d = (pts[tets[:, i]] for i in range(4))
    neg = np.einsum("ij,ij->i", b - a, np.cross(c - a, d - a)) < 0
    neg4 = np.concatenate([neg] * 4)[cnt[inv.reshape(-1)] == 1]
    faces[neg4] = faces[neg4][:, [0, 2, 1]]
    return faces


def orient_outward(pts, tris):
    """Boolean mask of the triangles to flip so that every connected piece of
    the surface is consistently oriented (neighbours across an edge shared by
    exactly two triangles traverse it in opposite directions) with positive
    enclosed volume. Files orient faces in their own way (Netgen: per face
    descriptor), so this is needed before back faces can be culled."""
    m = len(tris)
    e = np.vstack([tris[:, [0, 1]], tris[:, [1, 2]], tris[:, [2, 0]]])
    owner = np.tile(np.arange(m), 3)
    key = np.sort(e, axis=1)
    order = np.lexsort((key[:, 1], key[:, 0]))
    ks = key[order]
    same_as_next = np.all(ks[1:] == ks[:-1], axis=1)
    # runs of equal keys; keep edges used exactly twice
    start = np.concatenate([[True], ~same_as_next])
    run_id = np.cumsum(start) - 1
    counts = np.bincount(run_id)
    two = counts[run_id] == 2
    pos = np.nonzero(start & two)[0]
    first, second = order[pos], order[pos + 1]
    t1, t2 = owner[first], owner[second]
    # the same direction in both triangles means one of them must flip
    parity = e[first, 0] == e[second, 0]
    adj = [[] for _ in range(m)]
    for a, b, p in zip(t1.tolist(), t2.tolist(), parity.tolist()):
        adj[a].append((b, p))
        adj[b].append((a, p))
    flip = np.zeros(m, dtype=bool)
    seen = np.zeros(m, dtype=bool)
    c = pts.mean(axis=0)
    for s in range(m):
        if seen[s]:
            continue
        seen[s] = True
        comp, stack = [s], [s]
        while stack:
            t = stack.pop()
            for u, p in adj[t]:
                if not seen[u]:
                    seen[u] = True
                    flip[u] = flip[t] ^ p
                    comp.append(u)
                    stack.append(u)
        comp = np.array(comp)
        tc = tris[comp].copy()
        tc[flip[comp]] = tc[flip[comp]][:, [0, 2, 1]]
        a, b, d = pts[tc[:, 0]] - c, pts[tc[:, 1]] - c, pts[tc[:, 2]] - c
        if np.einsum("ij,ij->i", a, np.cross(b, d)).sum() < 0:
            flip[comp] = ~flip[comp]
    return flip


def view_basis(az_deg, el_deg, direction=None):
    """Unit vectors (right, up, toward the eye)."""
    if direction is not None:
        d = np.asarray(direction, dtype=float)
    else:
        az, el = math.radians(az_deg), math.radians(el_deg)
        d = np.array([math.cos(el) * math.cos(az), math.cos(el) * math.sin(az), math.sin(el)])
    d /= np.linalg.norm(d)
    up0 = np.array([0.0, 0.0, 1.0]) if abs(d[2]) < 0.99 else np.array([0.0, 1.0, 0.0])
    right = np.cross(up0, d)
    right /= np.linalg.norm(right)
    up = np.cross(d, right)
    return right, up, d


def colour_hex(rgb):
    r, g, b = (max(0, min(255, int(round(255 * c)))) for c in rgb)
    return f"#{r:02x}{g:02x}{b:02x}"


def quality_colour(q):
    """Red (q <= 0.6) through yellow to green (q = 1)."""
    s = np.clip((q - 0.6) / 0.4, 0, 1)
    r = np.where(s < 0.5, 0.9, 0.9 - 1.3 * (s - 0.5))
    g = np.where(s < 0.5, 0.25 + 1.3 * s, 0.9)
    return np.stack([r, g, np.full_like(s, 0.25)], axis=1)


def triangle_quality(p, t):
    a, b, c = p[t[:, 0]], p[t[:, 1]], p[t[:, 2]]
    ab, bc, ca = b - a, c - b, a - c
    area = 0.5 * np.linalg.norm(np.cross(ab, c - a), axis=1)
    l2 = (ab * ab).sum(1) + (bc * bc).sum(1) + (ca * ca).sum(1)
    q = 4 * math.sqrt(3) * area / l2

    def ang(u, v):
        cosv = (u * v).sum(1) / np.sqrt((u * u).sum(1) * (v * v).sum(1))
        return np.degrees(np.arccos(np.clip(cosv, -1, 1)))
    amin = np.minimum(np.minimum(ang(ab, -ca), ang(bc, -ab)), ang(ca, -bc))
    return q, amin


def render(path, out, az=-60.0, el=30.0, direction=None, width=900, cull=True, mode="auto", title=None,
           edge_width=None):
    pts, tris, faces, had_tets = read_triangles(path)
    flat = np.ptp(pts[:, 2]) <= 1e-12 * max(1.0, np.ptp(pts[:, :2]))
    two_d = flat and not had_tets and direction is None and mode != "3d"
    if two_d:
        right, up, d = np.array([1.0, 0, 0]), np.array([0, 1.0, 0]), np.array([0, 0, 1.0])
    else:
        right, up, d = view_basis(az, el, direction)
    p0 = pts[tris[:, 0]]
    n = np.cross(pts[tris[:, 1]] - p0, pts[tris[:, 2]] - p0)
    nlen = np.linalg.norm(n, axis=1)
    nlen[nlen == 0] = 1
    n /= nlen[:, None]
    q, amin = triangle_quality(pts, tris)
    caption = f"{Path(path).name}: {len(tris)} triangles, {len(pts)} points"
    if two_d:
        keep = np.ones(len(tris), dtype=bool)
        fill = quality_colour(q)
        caption += f", min angle {amin.min():.1f} deg, mean quality {q.mean():.3f}"
    else:
        flip = orient_outward(pts, tris)
        n[flip] = -n[flip]
        facing = n @ d
        keep = facing > 0 if cull else np.ones(len(tris), dtype=bool)
        light = d + 0.6 * up - 0.3 * right
        light /= np.linalg.norm(light)
        shade = 0.45 + 0.55 * np.abs(n @ light)
        if faces is not None and mode != "quality":
            base = np.array([PALETTE[int(f) % len(PALETTE)] for f in faces])
        elif mode == "quality":
            base = quality_colour(q)
        else:
            base = np.tile(np.array(PALETTE[0]), (len(tris), 1))
        fill = base * shade[:, None]
        caption += f", min angle {amin.min():.1f} deg"
    sx = pts @ right
    sy = pts @ up
    depth = (pts @ d)[tris].mean(axis=1)
    x0, x1, y0, y1 = sx.min(), sx.max(), sy.min(), sy.max()
    span = max(x1 - x0, y1 - y0, 1e-300)
    margin = 20
    scale = (width - 2 * margin) / span
    height = int(math.ceil((y1 - y0) * scale + 2 * margin)) + (60 if two_d else 30)
    X = (sx - x0) * scale + margin
    Y = (y1 - sy) * scale + margin
    order = np.argsort(depth[keep], kind="stable")
    idx = np.nonzero(keep)[0][order]
    if edge_width is None:
        # thin, but visible on coarse meshes and not black on fine ones
        edge_width = max(0.15, min(0.6, 0.5 * width / math.sqrt(max(len(idx), 1)) / 10))
    out = Path(out)
    out.parent.mkdir(parents=True, exist_ok=True)
    with open(out, "w") as f:
        f.write(f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
                f'viewBox="0 0 {width} {height}">\n<rect width="100%" height="100%" fill="white"/>\n')
        f.write(f'<g stroke="#303030" stroke-width="{edge_width:.2f}" stroke-linejoin="round">\n')
        for i in idx:
            a, b, c = tris[i]
            f.write(f'<polygon points="{X[a]:.1f},{Y[a]:.1f} {X[b]:.1f},{Y[b]:.1f} {X[c]:.1f},{Y[c]:.1f}" '
                    f'fill="{colour_hex(fill[i])}"/>\n')
        f.write("</g>\n")
        ty = height - (45 if two_d else 10)
        if two_d:
            for k in range(11):  # colour bar 0.6 .. 1
                qq = 0.6 + 0.04 * k
                f.write(f'<rect x="{margin + 30 * k}" y="{height - 30}" width="30" height="12" '
                        f'fill="{colour_hex(quality_colour(np.array([qq]))[0])}"/>\n')
            f.write(f'<text x="{margin}" y="{height - 5}" font-family="sans-serif" font-size="11">'
                    f'quality 0.6 (red) .. 1 (green)</text>\n')
        text = title or caption
        f.write(f'<text x="{margin}" y="{ty}" font-family="sans-serif" font-size="13">{escape(text)}</text>\n')
        f.write("</svg>\n")
    return out, len(idx), len(tris)


def escape(s):
    return s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter, epilog=__doc__)
    ap.add_argument("mesh")
    ap.add_argument("-o", "--out", help="SVG file [out/pictures/NAME.svg]")
    ap.add_argument("--view", default="-60,30", help="azimuth,elevation in degrees [-60,30]")
    ap.add_argument("--dir", help="view direction X,Y,Z (from the object toward the eye); overrides --view")
    ap.add_argument("--width", type=int, default=900, help="picture width in pixels [900]")
    ap.add_argument("--no-cull", action="store_true", help="draw back faces too")
    ap.add_argument("--colour", choices=["auto", "quality", "3d"], default="auto",
                    help="auto: 2D by quality, 3D by face number; quality: 3D by triangle quality; "
                         "3d: treat a flat mesh as 3D")
    ap.add_argument("--title", help="caption instead of the default (file, counts, min angle)")
    a = ap.parse_args()
    az, el = (float(v) for v in a.view.split(","))
    direction = [float(v) for v in a.dir.split(",")] if a.dir else None
    out = a.out or REPO / "out" / "pictures" / (Path(a.mesh).stem + ".svg")
    path, shown, total = render(a.mesh, out, az, el, direction, a.width, not a.no_cull, a.colour, a.title)
    print(f"wrote {path} ({shown} of {total} triangles drawn)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
