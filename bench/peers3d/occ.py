"""The .geo rebuilt with Gmsh's OpenCASCADE kernel (Gmsh's input, and the
exact volume of solids without a closed form), and Gmsh's size settings."""

import math

from peers3d.geo import arith, numbers_of, read_geo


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
