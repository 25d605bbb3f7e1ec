"""Our meshes in a finite-element solver (issue 21): DOLFINx 0.5
(python3-dolfinx; skipped without it) solves Poisson problems on them.

- The node order handed to DOLFINx is DOLFINx's own: mesher.dolfinx_order
  against dolfinx.cpp.io.perm_vtk and basix's edges, and every P2 node of
  the DOLFINx mesh at our node.
- The ball (python/examples/poisson_convergence.py) at three sizes: L2
  rates about 2 for P1, about 3 for P2 on the curved (order 2) meshes, and
  P2 stalling near 2 on the straight meshes of the same ball; the curved
  mesh's volume, integrated by DOLFINx, far nearer 4/3 pi; det J positive
  at DOLFINx's quadrature points of every curved cell.
- Two materials and named boundaries: the names arrive in the Mesh, mark
  DOLFINx's cells and facets (meshtags), and the solve with a coefficient
  per material, Dirichlet on one named boundary and Neumann on another
  matches the exact piecewise solution (which ignoring the materials does
  not) and balances its flux through the named interface.
"""
import math
import sys

import numpy as np
import pytest

from conftest import SOURCE

dolfinx = pytest.importorskip("dolfinx")
ufl = pytest.importorskip("ufl")
basix = pytest.importorskip("basix")
from dolfinx import fem  # noqa: E402
from dolfinx.fem.petsc import LinearProblem  # noqa: E402
from mpi4py import MPI  # noqa: E402

import mesher  # noqa: E402
from mesher import csg  # noqa: E402

sys.path.insert(0, str(SOURCE / "python" / "examples"))
import poisson_convergence as pc  # noqa: E402


def test_dolfinx_order_is_basix_and_dolfinx_own():
    from dolfinx.mesh import CellType
    ours = {10: [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)], 6: [(0, 1), (1, 2), (0, 2)]}
    for n, cell, bcell in ((10, CellType.tetrahedron, basix.CellType.tetrahedron),
                           (6, CellType.triangle, basix.CellType.triangle)):
        rows = np.arange(n)[None, :]
        perm = mesher.dolfinx_order(rows)[0].tolist()
        assert perm == list(dolfinx.cpp.io.perm_vtk(cell, n))
        corners = 4 if n == 10 else 3
        # Node corners + i of DOLFINx's row is the node of basix's edge i.
        edges = basix.topology(bcell)[1]
        assert [tuple(sorted(ours[n][perm[corners + i] - corners])) for i in range(len(edges))] == \
            [tuple(e) for e in edges]
    assert mesher.dolfinx_order(np.zeros((2, 4), dtype=np.int32)).shape == (2, 4)


def test_second_order_arrays_and_the_dolfinx_geometry():
    m = pc.ball_mesh(0.45)
    assert m.order == 2
    n, k = len(m.points), len(m.mid_nodes)
    assert m.nodes.shape == (n + k, 3) and m.tets10.shape == (len(m.tets), 10)
    assert m.triangles6.shape == (len(m.triangles), 6)
    # Every mid node is on its edge's curve or midpoint: near the midpoint,
    # and the surface ones exactly on the sphere.
    ends = m.mid_node_ends
    mid = (m.points[ends[:, 0]] + m.points[ends[:, 1]]) / 2
    length = np.linalg.norm(m.points[ends[:, 0]] - m.points[ends[:, 1]], axis=1)
    assert np.all(np.linalg.norm(m.mid_nodes - mid, axis=1) < 0.2 * length)
    on = np.unique(m.triangle_edge_nodes) - n
    assert np.allclose(np.linalg.norm(m.mid_nodes[on], axis=1), 1, atol=1e-10)
    assert np.all(np.linalg.norm(mid[on], axis=1) < 1 - 1e-4)  # chords are inside
    # tets10's column 4 + e is the node of edge e (01 12 02 03 13 23)
    t10 = m.tets10
    for e, (a, b) in enumerate(((0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3))):
        got = np.sort(ends[t10[:, 4 + e] - n], axis=1)
        assert np.array_equal(got, np.sort(t10[:, [a, b]], axis=1))
    # An order-1 mesh has none, and says so.
    m1 = csg.CSGeometry().add(csg.sphere((0, 0, 0), 1)).generate(maxh=0.6, quiet=True)
    assert m1.order == 1 and len(m1.mid_nodes) == 0 and m1.nodes is not None
    with pytest.raises(ValueError, match="order=2"):
        m1.tets10
    # The DOLFINx mesh of degree 2: each cell's 10 geometry nodes are ours.
    dm = m.to_dolfinx()
    g = dm.mesh.geometry
    assert len(g.dofmap.links(0)) == 10
    x = g.x[g.dofmap.array.reshape(-1, 10)]
    ours = m.nodes[mesher.dolfinx_order(m.tets10)]
    key = lambda c: np.lexsort(np.round(c[:, :4].reshape(len(c), -1), 9).T)  # noqa: E731
    assert len(x) == len(ours)
    assert np.allclose(x[key(x)], ours[key(ours)], atol=1e-12)


def test_plane_mesh_to_dolfinx():
    # square_hole.in2d: the unit square minus a disc of radius 1/4.
    m = mesher.generate(SOURCE / "examples" / "in2d" / "square_hole.in2d", order=2, quiet=True)
    exact = 1 - math.pi / 16
    areas = []
    for degree in (1, 2):
        dm = m.to_dolfinx(degree=degree)
        assert dm.mesh.geometry.dim == 2 and len(dm.mesh.geometry.dofmap.links(0)) == 3 * degree
        assert len(dm.cell_tags.indices) == len(m.triangles) and len(dm.facet_tags.indices) == len(m.segments)
        assert sorted(set(dm.facet_tags.values.tolist())) == sorted(set(m.segment_index.tolist()))
        areas.append(fem.assemble_scalar(fem.form(fem.Constant(dm.mesh, 1.0) * ufl.dx(domain=dm.mesh))))
    assert abs(areas[0] - m.volume) < 1e-12
    assert abs(areas[1] - exact) < abs(areas[0] - exact) / 100


@pytest.fixture(scope="module")
def convergence():
    return pc.convergence()


def overall(rows):
    (h0, e0, *_), (h1, e1, *_) = rows[0], rows[-1]
    return math.log(e0 / e1) / math.log(h0 / h1)


def test_poisson_rates_on_the_ball(convergence):
    print("\n" + pc.table(convergence))
    p1, p2s, p2c = convergence["P1 straight"], convergence["P2 straight"], convergence["P2 curved"]
    assert len(p1) == 3
    hs = [r[0] for r in p1]
    assert hs[0] > 1.3 * hs[1] > 1.3 ** 2 * hs[2]  # three distinct sizes
    for k in pc.rates(p1):
        assert 1.7 < k < 2.5, pc.rates(p1)
    assert 1.8 < overall(p1) < 2.3
    for k in pc.rates(p2c):
        assert 2.6 < k < 3.6, pc.rates(p2c)
    assert overall(p2c) > 2.75
    # Straight-sided meshes of the curved ball: P2 stalls near 2.
    for k in pc.rates(p2s):
        assert 1.6 < k < 2.4, pc.rates(p2s)
    assert overall(p2c) - overall(p2s) > 0.6
    assert p2c[-1][1] < p2s[-1][1] / 4
    # The volume by DOLFINx's quadrature on each geometry.
    exact = 4 / 3 * math.pi
    for s, c in zip(p2s, p2c):
        assert abs(c[3] - exact) < abs(s[3] - exact) / 50
    assert abs(p2c[-1][3] - exact) < 1e-4 * exact


def test_jacobian_positive_at_dolfinx_quadrature_points():
    m = pc.ball_mesh(0.3)
    msh = m.to_dolfinx().mesh
    points, _ = basix.make_quadrature(basix.CellType.tetrahedron, 4)
    expr = fem.Expression(ufl.JacobianDeterminant(msh), points)
    cells = np.arange(msh.topology.index_map(3).size_local, dtype=np.int32)
    det = expr.eval(cells)
    assert det.shape == (len(m.tets), len(points))
    assert det.min() > 0
    # The straight mesh's det J is 6 x each tet's volume (our orientation
    # arrives as it is); the curved one's integral is the ball's volume.
    straight = m.to_dolfinx(degree=1).mesh
    det1 = fem.Expression(ufl.JacobianDeterminant(straight), points).eval(cells)
    assert det1.min() > 0 and np.isclose(det1.sum() / 6 / len(points), m.volume)
    _, w = basix.make_quadrature(basix.CellType.tetrahedron, 4)
    curved = float((det * w).sum())
    assert abs(curved - 4 / 3 * math.pi) < abs(m.volume - 4 / 3 * math.pi) / 50


def test_readme_dolfinx_session(tmp_path, monkeypatch):
    """The README's "Solving with DOLFINx" session, as a doctest."""
    import doctest
    import re
    text = (SOURCE / "README.md").read_text()
    block = re.search(r"<!-- python-dolfinx:begin -->\n```pycon\n(.*?)```\n<!-- python-dolfinx:end -->", text, re.S)
    assert block, "README.md has no python-dolfinx block"
    monkeypatch.chdir(tmp_path)
    test = doctest.DocTestParser().get_doctest(block.group(1), {}, "README python-dolfinx", "README.md", 0)
    assert len(test.examples) >= 15
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS)
    runner.run(test, out=sys.stdout.write)
    assert runner.failures == 0 and runner.tries == len(test.examples)


# Two materials, named boundaries ------------------------------------------

A, K_CORE, K_OUTER, F = 0.5, 10.0, 1.0, 6.0


def exact_piecewise(x, mod):
    """-div(k grad u) = 6 with k = 10 in the ball r < 0.5 and 1 outside:
    u = -r^2 / k plus the constant that makes u continuous (the flux
    k du/dr = -2r is continuous by itself)."""
    r2 = x[0] ** 2 + x[1] ** 2 + x[2] ** 2
    inside = A ** 2 / K_CORE - A ** 2 / K_OUTER - r2 / K_CORE
    outside = -r2 / K_OUTER
    if mod is ufl:
        return ufl.conditional(ufl.lt(r2, A ** 2), inside, outside)
    return np.where(r2 < A ** 2, inside, outside)


def two_material_geometry():
    ground = csg.plane((0, 0, -1), (0, 0, -1)).bc(1).flags(bcname="ground")
    block = (csg.orthobrick((-1, -1, -1), (1, 1, 1)) & ground).bc(2).flags(bcname="wall")
    core = csg.sphere((0, 0, 0), A).bc(3).flags(bcname="interface")
    return csg.CSGeometry().add(block - core, material="outer").add(core, material="core")


def solve_two_materials(dm, use_materials=True):
    msh, ct, ft = dm.mesh, dm.cell_tags, dm.facet_tags
    V = fem.FunctionSpace(msh, ("Lagrange", 2))
    Q = fem.FunctionSpace(msh, ("DG", 0))
    k = fem.Function(Q)
    k.x.array[:] = K_OUTER
    if use_materials:
        k.x.array[ct.indices[ct.values == dm.domains["core"]]] = K_CORE
    x = ufl.SpatialCoordinate(msh)
    n = ufl.FacetNormal(msh)
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    ds = ufl.Measure("ds", domain=msh, subdomain_data=ft)
    # Neumann on the walls: k du/dn = -2 x.n (k = 1 there).
    a = k * ufl.inner(ufl.grad(u), ufl.grad(v)) * ufl.dx
    L = F * v * ufl.dx + (-2 * ufl.dot(x, n)) * v * ds(dm.bcs["wall"])
    g = fem.Function(V)
    g.interpolate(lambda p: exact_piecewise(p, np))
    ground = ft.indices[ft.values == dm.bcs["ground"]]
    bc = fem.dirichletbc(g, fem.locate_dofs_topological(V, 2, ground))
    uh = LinearProblem(a, L, bcs=[bc], petsc_options={"ksp_type": "cg", "pc_type": "gamg", "ksp_rtol": 1e-12}).solve()
    return uh, k


def test_two_materials_with_named_boundaries():
    m = two_material_geometry().generate(maxh=0.4, order=2, quiet=True)
    assert m.bc_names == {1: "ground", 2: "wall", 3: "interface"}
    assert m.domain_names == {1: "outer", 2: "core"}
    assert set(m.tet_domains.tolist()) == {1, 2} and set(m.triangle_bcs.tolist()) == {1, 2, 3}
    dm = m.to_dolfinx()
    assert dm.bcs == {"ground": 1, "wall": 2, "interface": 3} and dm.domains == {"outer": 1, "core": 2}
    msh, ct, ft = dm.mesh, dm.cell_tags, dm.facet_tags
    assert len(ct.indices) == len(m.tets) and len(ft.indices) == len(m.triangles)

    def integral(expr):
        return fem.assemble_scalar(fem.form(expr))

    one = fem.Constant(msh, 1.0)
    dx = ufl.Measure("dx", domain=msh, subdomain_data=ct)
    ds = ufl.Measure("ds", domain=msh, subdomain_data=ft)
    dS = ufl.Measure("dS", domain=msh, subdomain_data=ft)
    # The tags mark what the names say: areas and volumes of the pieces.
    assert abs(integral(one * ds(dm.bcs["ground"])) - 4) < 1e-10
    assert abs(integral(one * ds(dm.bcs["wall"])) - 20) < 1e-10
    assert abs(integral(one * dS(dm.bcs["interface"])) - 4 * math.pi * A ** 2) < 1e-3
    core_volume = 4 / 3 * math.pi * A ** 3
    assert abs(integral(one * dx(dm.domains["core"])) - core_volume) < 1e-3 * core_volume
    assert abs(integral(one * dx(dm.domains["outer"])) - (8 - core_volume)) < 1e-3 * core_volume

    uh, k = solve_two_materials(dm)
    x = ufl.SpatialCoordinate(msh)
    u_ex = exact_piecewise(x, ufl)
    err = math.sqrt(integral((uh - u_ex) ** 2 * ufl.dx))
    norm = math.sqrt(integral(u_ex ** 2 * ufl.dx))
    # One coefficient for both materials: a different problem, far off.
    uh1, _ = solve_two_materials(dm, use_materials=False)
    err1 = math.sqrt(integral((uh1 - u_ex) ** 2 * ufl.dx))
    print(f"\n  two materials: relative L2 error {err / norm:.2e}; ignoring the materials {err1 / norm:.2e}")
    assert err < 2e-3 * norm
    assert err1 > 50 * err
    # Flux balance through the named interface: the flux k du/dn out of the
    # core is -(the source inside) = -6 |core| (exact: -2r * 4 pi r^2).
    normal_out = x / ufl.sqrt(ufl.dot(x, x))  # the sphere's outer normal
    flux = integral(ufl.avg(k * ufl.dot(ufl.grad(uh), normal_out)) * dS(dm.bcs["interface"]))
    assert abs(flux - (-F * core_volume)) < 0.02 * F * core_volume, flux
