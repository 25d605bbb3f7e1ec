"""The second-order Mesh (generate(order=2), read() of a second-order file):
its arrays against the files the program writes, and the curved
triangles of every shipped .in2d example valid at the quadrature points
(the .geo examples at their listed h: tests/app/second_order_test.cpp)."""
import numpy as np
import pytest

import mesher
from conftest import EXAMPLES, run_cli

# Barycentric quadrature points of the triangle: the degree-2 3-point rule
# and the degree-4 6-point rule (Dunavant), plus the nodes.
_A, _B = 0.445948490915965, 0.091576213509771
POINTS = np.array([(2 / 3, 1 / 6, 1 / 6), (1 / 6, 2 / 3, 1 / 6), (1 / 6, 1 / 6, 2 / 3),
                   (_A, _A, 1 - 2 * _A), (_A, 1 - 2 * _A, _A), (1 - 2 * _A, _A, _A),
                   (_B, _B, 1 - 2 * _B), (_B, 1 - 2 * _B, _B), (1 - 2 * _B, _B, _B),
                   (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.5, 0.5, 0), (0, 0.5, 0.5), (0.5, 0, 0.5)])


def triangle_jacobian_ratios(x):
    """det J / straight det of 6-node plane triangles x (n, 6, 2), nodes in
    our order (corners, 01 12 02), at every point of POINTS: (n, points)."""
    out = []
    straight = np.cross(x[:, 1] - x[:, 0], x[:, 2] - x[:, 0])
    for l0, l1, l2 in POINTS:
        # dN/dr and dN/ds with r = l1, s = l2
        dr = np.array([-(4 * l0 - 1), 4 * l1 - 1, 0, 4 * (l0 - l1), 4 * l2, -4 * l2])
        ds = np.array([-(4 * l0 - 1), 0, 4 * l2 - 1, -4 * l1, 4 * l1, 4 * (l0 - l2)])
        jr, js = np.einsum("k,nkc->nc", dr, x), np.einsum("k,nkc->nc", ds, x)
        out.append(np.cross(jr, js) / straight)
    return np.stack(out, axis=1)


def test_straight_triangle_has_ratio_one_and_a_fold_is_seen():
    x = np.array([[[0, 0], [1, 0], [0, 1], [0.5, 0], [0.5, 0.5], [0, 0.5]]], float)
    assert np.allclose(triangle_jacobian_ratios(x), 1)
    x[0, 4] = [0.05, 0.05]  # the 12 node pulled across to the corner 0
    assert triangle_jacobian_ratios(x).min() < 0


@pytest.mark.parametrize("name", sorted(p.stem for p in (EXAMPLES / "in2d").glob("*.in2d")))
def test_plane_examples_curved_triangles_are_valid(name):
    m = mesher.generate(EXAMPLES / "in2d" / f"{name}.in2d", order=2, quiet=True)
    assert m.order == 2 and m.dim == 2
    x = m.nodes[m.triangles6][:, :, :2]
    r = triangle_jacobian_ratios(x)
    curved = ~np.all(np.isclose(r, 1, atol=1e-12), axis=1)
    print(f"  {name}: {len(x)} triangles, {int(curved.sum())} curved, min det J ratio {r.min():.3f}")
    assert r.min() > 0
    assert r.min() >= m.report["second_order"]["min_jacobian_ratio"] - 1e-9
    if m.report["second_order"]["on_surface"] > 0:
        assert curved.any()


def test_read_gives_the_generated_second_order(tmp_path):
    geo = EXAMPLES / "csg" / "p1_cylsphere.geo"
    msh, vol = tmp_path / "p1.msh", tmp_path / "p1.vol"
    m = mesher.generate(geo, maxh=25, order=2, output=[msh, vol], quiet=True)
    _, _, err = run_cli(geo, "-h", 25, "--order", 2, "-o", tmp_path / "cli.msh")
    assert (tmp_path / "cli.msh").read_bytes() == msh.read_bytes()

    def key(rows):
        return np.lexsort(np.round(rows, 9).T[::-1])

    for path in (msh, vol):
        r = mesher.read(path)
        assert r.order == 2 and len(r.mid_nodes) == len(m.mid_nodes)
        assert np.allclose(r.nodes[key(r.nodes)], m.nodes[key(m.nodes)], atol=1e-9)
        # Each tet's 10 positions in our order, as a set of rows.
        a = r.nodes[r.tets10].reshape(len(r.tets), -1)
        b = m.nodes[m.tets10].reshape(len(m.tets), -1)
        assert np.allclose(a[key(a)], b[key(b)], atol=1e-9)
    assert mesher.read(tmp_path / "cli.msh").order == 2
    m1 = mesher.generate(geo, maxh=25, output=tmp_path / "o1.msh", quiet=True)
    assert m1.order == 1 and mesher.read(tmp_path / "o1.msh").order == 1


def test_to_meshio_has_the_second_order_cells(tmp_path):
    meshio = pytest.importorskip("meshio")
    geo = EXAMPLES / "csg" / "p1_cylsphere.geo"
    vtu = tmp_path / "p1.vtu"
    m = mesher.generate(geo, maxh=25, order=2, output=vtu, quiet=True)
    mine = m.to_meshio()
    theirs = meshio.read(vtu)  # the program's .vtu, read by meshio
    assert [c.type for c in mine.cells] == ["tetra10", "triangle6", "line3"]
    assert len(mine.points) == len(theirs.points) == len(m.points) + len(m.mid_nodes)
    for kind in ("tetra10", "triangle6"):
        a = mine.points[mine.get_cells_type(kind)].reshape(-1, 3 * (10 if kind == "tetra10" else 6))
        b = theirs.points[theirs.get_cells_type(kind)].reshape(a.shape)
        ka, kb = np.lexsort(np.round(a, 9).T[::-1]), np.lexsort(np.round(b, 9).T[::-1])
        assert np.allclose(a[ka], b[kb], atol=1e-9)
    mine.write(tmp_path / "again.vtu")
    assert len(meshio.read(tmp_path / "again.vtu").get_cells_type("tetra10")) == len(m.tets)


def test_second_order_views_are_read_only_and_keep_their_storage():
    import gc
    geo = EXAMPLES / "csg" / "cube.geo"
    m = mesher.generate(geo, maxh=2, order=2, quiet=True)
    views = [m.mid_nodes, m.mid_node_ends, m.tet_edge_nodes, m.triangle_edge_nodes, m.segment_mid_nodes]
    copies = [v.copy() for v in views]
    assert all(not v.flags.writeable and not v.flags.owndata for v in views)
    assert [v.shape[0] for v in views] == [len(m.mid_nodes), len(m.mid_nodes), len(m.tets),
                                            len(m.triangles), len(m.segments)]
    with pytest.raises(ValueError):
        views[0][0, 0] = 1.0
    del m
    gc.collect()
    for v, c in zip(views, copies):  # the SecondOrder outlives the Mesh
        assert np.array_equal(v, c)
