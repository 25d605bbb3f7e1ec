"""The CSG builder's words of the whole algebraic3d language (issue 20):
each builds a model that is meshed, and its volume is checked against the
closed form (exact where every face is plane)."""
import math

import numpy as np
import pytest

import mesher
from mesher import csg


def _box(lo, hi):
    return csg.orthobrick(lo, hi)


def test_brick_either_handedness():
    sheared = csg.brick((0, 0, 0), (2, 0, 0), (0.5, 1, 0), (0.3, 0.2, 1))
    left = csg.brick((3, 0, 0), (3, 1, 0), (4, 0, 0), (3, 0, 1))
    geo = csg.CSGeometry().add(sheared).add(left)
    assert "brick (0.0, 0.0, 0.0; 2.0, 0.0, 0.0; 0.5, 1.0, 0.0; 0.3, 0.2, 1.0)" in geo.to_geo()
    mesh = geo.generate(maxh=0.4, quiet=True)
    assert mesh.volume == pytest.approx(3.0, abs=1e-9)
    vols = mesh.tet_volumes()
    doms = mesh.tet_domains
    assert vols[doms == 1].sum() == pytest.approx(2.0, abs=1e-9)
    assert vols[doms == 2].sum() == pytest.approx(1.0, abs=1e-9)
    with pytest.raises(mesher.GeometryError, match="lie in one plane"):
        csg.CSGeometry().add(csg.brick((0, 0, 0), (1, 0, 0), (0, 1, 0), (1, 1, 0))).geometry()


def test_ellipticcone_frustum():
    cone = (csg.ellipticcone((0, 0, 0), (2, 0, 0), (0, 1, 0), 3, 0.5)
            & csg.plane((0, 0, 0), (0, 0, -1)) & csg.plane((0, 0, 3), (0, 0, 1)))
    mesh = csg.CSGeometry().add(cone).generate(maxh=0.3, quiet=True)
    exact = 3.5 * math.pi   # pi a b h (1 + r + r^2) / 3 with a b = 2, h = 3, r = 0.5
    assert exact * 0.99 <= mesh.volume <= exact


def test_polyhedron_zero_based_triangles():
    tet = csg.polyhedron([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)],
                         [(0, 2, 1), (0, 3, 2), (0, 1, 3), (1, 2, 3)])
    geo = csg.CSGeometry().add(tet)
    assert ";; 1, 3, 2; 1, 4, 3; 1, 2, 4; 2, 3, 4)" in geo.to_geo()
    mesh = geo.generate(maxh=0.3, quiet=True)
    assert mesh.volume == pytest.approx(1 / 6, abs=1e-12)
    with pytest.raises(ValueError, match="does not exist"):
        csg.polyhedron([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], [(0, 2, 4), (0, 3, 2), (0, 1, 3), (1, 2, 3)])


def test_revolution_of_a_curve2d_ring():
    # A rectangle 1 <= r <= 2, 0 <= z <= 1 turned about z: pi (4 - 1).
    rect = csg.Curve2d([(0, 1), (1, 1), (1, 2), (0, 2)], [(0, 1), (1, 2), (2, 3), (3, 0)])
    ring = csg.revolution((0, 0, 0), (0, 0, 1), rect)
    geo = csg.CSGeometry().add(ring)
    text = geo.to_geo()
    assert text.splitlines()[1].startswith("curve2d c1 = (4; 0.0, 1.0;")
    mesh = geo.generate(maxh=0.3, quiet=True)
    exact = 3 * math.pi
    assert exact * 0.98 <= mesh.volume <= exact


def _stadium():
    # Lines of length 3 along y = -+2, half circles of radius 2 (two quarter splines each).
    pts = [(-1.5, -2, 0), (1.5, -2, 0), (3.5, -2, 0), (3.5, 0, 0), (3.5, 2, 0), (1.5, 2, 0),
           (-1.5, 2, 0), (-3.5, 2, 0), (-3.5, 0, 0), (-3.5, -2, 0)]
    return csg.Curve3d(pts, [(0, 1), (1, 2, 3), (3, 4, 5), (5, 6), (6, 7, 8), (8, 9, 0)])


def test_extrusion_along_a_stadium():
    # The trapezoid of examples/csg/language/extrusion_stadium.geo: the same text, the same mesh.
    trapezoid = csg.Curve2d([(-0.25, 0), (0, 1), (0.5, 1), (0.75, 0)], [(0, 1), (1, 2), (2, 3), (3, 0)])
    track = csg.extrusion(_stadium(), trapezoid, (0, 0, 1))
    geo = csg.CSGeometry().add(track)
    text = geo.to_geo()
    assert "curve3d c" in text and "extrusion (c" in text
    mesh = geo.generate(maxh=0.25, quiet=True)
    exact = 0.75 * (6 + 4 * math.pi) + 2 * math.pi * 0.75 * 0.25   # Pappus
    assert exact * 0.995 <= mesh.volume <= exact * 1.001
    with pytest.raises(TypeError, match="Curve3d"):
        csg.extrusion(trapezoid, trapezoid, (0, 0, 1))


def test_surface_tlo_sheet():
    # The plane x = 0.3 through a 1 x 1 x 2 box: a sheet inside domain 1 (area 2).
    box = _box((0, 0, 0), (1, 1, 2))
    cut = csg.plane((0.3, 0, 0), (1, 0, 0))
    geo = csg.CSGeometry().add(box).add_surface(box, cut, bc=7)
    text = geo.to_geo()
    assert any(line.startswith("tlo ") and line.endswith(" -bc=7;") and len(line.split()) == 4
               for line in text.splitlines()), text
    mesh = geo.generate(maxh=0.3, quiet=True)
    assert mesh.volume == pytest.approx(2.0, abs=1e-9)
    tri = mesh.triangles
    on_sheet = np.all(np.abs(mesh.points[tri][:, :, 0] - 0.3) < 1e-12, axis=1)
    assert on_sheet.sum() > 20
    a, b, c = (mesh.points[tri[on_sheet]][:, k] for k in range(3))
    assert 0.5 * np.linalg.norm(np.cross(b - a, c - a), axis=1).sum() == pytest.approx(2.0, abs=1e-9)


def test_moves_translate_rotate_multi():
    cube = _box((0, 0, 0), (1, 1, 1))
    row = csg.multitranslate((2, 0, 0), 2, cube)                       # 3 cubes
    turned = csg.rotate((0.5, 0.5, 0), (0, 0, math.pi / 4), csg.translate((0, 3, 0), cube))
    star = csg.multirotate((0, 0, 0), (0, 0, math.pi / 2), 4, _box((3, -0.5, 5), (4, 0.5, 6)))
    geo = csg.CSGeometry().add(row).add(turned).add(star)
    assert "multitranslate (2.0, 0.0, 0.0; 2; orthobrick" in geo.to_geo()
    mesh = geo.generate(maxh=0.5, quiet=True)
    vols, doms = mesh.tet_volumes(), mesh.tet_domains
    assert vols[doms == 1].sum() == pytest.approx(3.0, abs=1e-9)
    assert vols[doms == 2].sum() == pytest.approx(1.0, abs=1e-9)
    assert vols[doms == 3].sum() == pytest.approx(4.0, abs=1e-9)
    # The star's four copies about z: one in each quadrant's axis direction.
    pts = mesh.points[np.unique(mesh.tets[doms == 3])]
    assert pts[:, 0].max() == pytest.approx(4) and pts[:, 0].min() == pytest.approx(-4)
    assert pts[:, 1].max() == pytest.approx(4) and pts[:, 1].min() == pytest.approx(-4)


def test_point_is_a_vertex():
    geo = csg.CSGeometry().add(_box((0, 0, 0), (1, 1, 1))).point((0.3, 0.4, 0.55))
    mesh = geo.generate(maxh=0.5, quiet=True)
    assert mesh.volume == pytest.approx(1.0, abs=1e-9)
    assert np.min(np.linalg.norm(mesh.points - [0.3, 0.4, 0.55], axis=1)) == 0


def _lshape():
    big = _box((0, 0, 0), (2, 2, 1))
    notch = _box((1, 1, -1), (3, 3, 2))
    return big - notch


def test_singular_edge_face_point_refine():
    px = csg.plane((1, 1, 0), (1, 0, 0))
    py = csg.plane((1, 1, 0), (0, 1, 0))
    pz = csg.plane((0, 0, 0), (0, 0, -1))
    plain = csg.CSGeometry().add(_lshape()).generate(maxh=0.4, quiet=True)
    counts = {}
    for kind in ("edge", "face", "point"):
        geo = csg.CSGeometry().add(_lshape())
        if kind == "edge":
            geo.singular_edge(px, py, factor=0.5, tlo=1)
        elif kind == "face":
            geo.singular_face(px, factor=0.5)
        else:
            geo.singular_point(px, py, pz, factor=0.5)
        assert f"singular {kind} " in geo.to_geo()
        mesh = geo.generate(maxh=0.4, quiet=True)
        assert mesh.volume == pytest.approx(3.0, abs=1e-9)
        counts[kind] = len(mesh.tets)
    assert "-tlo=1" in csg.CSGeometry().add(_lshape()).singular_edge(px, py, tlo=1).to_geo()
    # An edge or a face refines more of the domain than one point does.
    for kind, n in counts.items():
        assert n > (1.25 if kind == "point" else 1.5) * len(plain.tets), (kind, n, len(plain.tets))


def test_identify_periodic_and_closesurfaces():
    left = csg.plane((0, 0, 0), (-1, 0, 0))
    right = csg.plane((2, 0, 0), (1, 0, 0))
    box = left & right & _box((-1, 0, 0), (3, 1, 1))
    mesh = csg.CSGeometry().add(box).identify_periodic(left, right).generate(maxh=0.4, quiet=True)
    assert mesh.volume == pytest.approx(2.0, abs=1e-9)
    pts = mesh.points
    lx = {tuple(np.round(p[1:], 12)) for p in pts if abs(p[0]) < 1e-12}
    rx = {tuple(np.round(p[1:], 12)) for p in pts if abs(p[0] - 2) < 1e-12}
    assert lx and lx == rx

    bottom = csg.plane((0, 0, 0), (0, 0, -1))
    top = csg.plane((0, 0, 0.05), (0, 0, 1))
    slab = _box((0, 0, -1), (1, 1, 1)) & bottom & top
    mesh = csg.CSGeometry().add(slab).identify_closesurfaces(bottom, top).generate(maxh=0.5, quiet=True)
    assert mesh.volume == pytest.approx(0.05, abs=1e-12)
    # A prism layer (3 tets a prism in Python): every tet spans the gap, so
    # its points lie on the two planes only, the top ones the bottom ones
    # shifted by the gap.
    z = mesh.points[np.unique(mesh.tets)][:, 2]
    assert np.all((np.abs(z) < 1e-12) | (np.abs(z - 0.05) < 1e-12))
    lo = {tuple(np.round(p[:2], 12)) for p in mesh.points if abs(p[2]) < 1e-12}
    hi = {tuple(np.round(p[:2], 12)) for p in mesh.points if abs(p[2] - 0.05) < 1e-12}
    assert lo and lo == hi
    assert len(mesh.tets) % 3 == 0


def test_identify_closeedges_strip():
    top = csg.plane((0, 0, 1), (0, 0, 1))
    left = csg.plane((0, 0, 0), (-1, 0, 0))
    slant = csg.plane((0.1, 0, 1), (1, -0.1, 1))
    wedge = (top & left & slant & csg.plane((0, 0, 0), (0, 0, -1)) & csg.plane((0, 0, 0), (0, -1, 0))
             & csg.plane((0, 2, 0), (0, 1, 0)))
    geo = csg.CSGeometry().add(wedge).identify_closeedges(top, left, slant)
    mesh = geo.generate(maxh=0.3, quiet=True)
    assert mesh.volume == pytest.approx(1.4, abs=1e-9)
    pts = mesh.points
    on_top = np.abs(pts[:, 2] - 1) < 1e-9
    on_left = on_top & (np.abs(pts[:, 0]) < 1e-9)
    on_slant = on_top & (np.abs(pts[:, 0] - 0.1 - 0.1 * pts[:, 1]) < 1e-9)
    assert on_left.sum() >= 8 and on_left.sum() == on_slant.sum()
    assert not (on_top & ~on_left & ~on_slant).any()    # no point inside the strip


def test_boundingbox_turned_brick():
    turned = csg.rotate((0, 0, 0), (0, 0, math.pi / 6), _box((-1, -1, -0.5), (1, 1, 0.5)))
    geo = csg.CSGeometry().add(turned).boundingbox((-2, -2, -1), (2, 2, 1))
    assert "boundingbox (-2.0, -2.0, -1.0; 2.0, 2.0, 1.0);" in geo.to_geo()
    mesh = geo.generate(maxh=0.4, quiet=True)
    assert mesh.volume == pytest.approx(4.0, abs=1e-9)
    with pytest.raises(mesher.GeometryError, match="boundingbox"):
        csg.CSGeometry().add(turned).boundingbox((-1, -1, -1), (1, 1, 1)).geometry()
