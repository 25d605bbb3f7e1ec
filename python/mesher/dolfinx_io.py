"""A mesher.Mesh handed to DOLFINx (0.5, Debian's python3-dolfinx).

DOLFINx takes the nodes of a cell in its own input order: the corners,
then for a quadratic cell the edge nodes in basix's edge order, which for
the reference tet is (2,3) (1,3) (1,2) (0,3) (0,2) (0,1) and for the
triangle (1,2) (0,2) (0,1) -- the edge opposite corner k of the triangle
comes k-th. Ours (mesh/high_order.h, VTK's) is 01 12 02 03 13 23 and
01 12 02, so the edge nodes are permuted; the corners keep their order.
"""

from collections import namedtuple

# Our (VTK's) edge order and basix's, as corner pairs.
_OURS = {4: [(0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3)], 3: [(0, 1), (1, 2), (0, 2)]}
_BASIX = {4: [(2, 3), (1, 3), (1, 2), (0, 3), (0, 2), (0, 1)], 3: [(1, 2), (0, 2), (0, 1)]}


def _permutation(corners):
    ours = _OURS[corners]
    return list(range(corners)) + [corners + ours.index(e) for e in _BASIX[corners]]


# Column c of a DOLFINx row is column PERM[n][c] of ours (n nodes per cell).
PERM = {10: _permutation(4), 6: _permutation(3)}

DolfinxMesh = namedtuple("DolfinxMesh", "mesh cell_tags facet_tags domains bcs")
DolfinxMesh.__doc__ = """to_dolfinx's result: the dolfinx.mesh.Mesh, its cell tags (the domain
numbers), its facet tags (the bc numbers of the boundary and interface
facets), and the {name: number} maps of the named domains and bcs."""


def dolfinx_order(cells):
    """Rows of tets10 / triangles6 (our order) in DOLFINx's input order (a
    new array); linear cells and segments are returned as they are."""
    import numpy
    cells = numpy.asarray(cells)
    perm = PERM.get(cells.shape[1]) if cells.ndim == 2 else None
    return cells if perm is None else cells[:, perm]


def to_dolfinx(mesh, comm=None, degree=None):
    """See mesher.Mesh.to_dolfinx."""
    import numpy
    import ufl
    from mpi4py import MPI
    import dolfinx.cpp
    import dolfinx.mesh

    comm = MPI.COMM_WORLD if comm is None else comm
    degree = mesh.order if degree is None else int(degree)
    if degree not in (1, 2):
        raise ValueError(f"degree must be 1 or 2, not {degree}")
    if degree == 2 and mesh.order != 2:
        raise ValueError("degree 2 needs a second-order mesh: generate(..., order=2)")
    if mesh.dim == 3 and len(mesh.tets) == 0:
        raise ValueError("a surface mesh (no tets): DOLFINx needs the volume stage")
    gdim = mesh.dim
    if gdim == 3:
        cell = ufl.tetrahedron
        cells = mesh.tets10 if degree == 2 else mesh.tets
        facets = mesh.triangles6 if degree == 2 else mesh.triangles
        cell_values, facet_values = mesh.tet_domains, mesh.triangle_bcs
    else:
        cell = ufl.triangle
        cells = mesh.triangles6 if degree == 2 else mesh.triangles
        facets = mesh.segments3 if degree == 2 else mesh.segments
        cell_values, facet_values = mesh.triangle_domains, mesh.segment_index
    # Degree 1: the corners only (they come first, so the ids stay).
    x = (mesh.nodes if degree == 2 else mesh.points)[:, :gdim]
    cells = dolfinx_order(cells).astype(numpy.int64)
    facets = dolfinx_order(facets).astype(numpy.int64)
    if comm.rank != 0:  # rank 0 has it all; DOLFINx distributes it
        x, cells, facets = x[:0], cells[:0], facets[:0]
        cell_values, facet_values = cell_values[:0], facet_values[:0]
    domain = ufl.Mesh(ufl.VectorElement("Lagrange", cell, degree))
    msh = dolfinx.mesh.create_mesh(comm, cells, numpy.ascontiguousarray(x, dtype=numpy.float64), domain)

    def tags(dim, entities, values):
        # The input's node ids -> DOLFINx's local entities (as gmshio does).
        local, vals = dolfinx.cpp.io.distribute_entity_data(msh._mesh, dim, entities,
                                                            numpy.asarray(values, dtype=numpy.int32))
        msh.topology.create_connectivity(dim, 0)
        adj = dolfinx.cpp.graph.AdjacencyList_int32(local)
        return dolfinx.mesh.meshtags_from_entities(msh, dim, adj, vals.astype(numpy.int32))

    tdim = msh.topology.dim
    cell_tags = tags(tdim, cells, cell_values)
    cell_tags.name = "domains"
    msh.topology.create_connectivity(tdim - 1, tdim)
    facet_tags = tags(tdim - 1, facets, facet_values)
    facet_tags.name = "bcs"
    domains = {name: number for number, name in mesh.domain_names.items()}
    bcs = {name: number for number, name in mesh.bc_names.items()}
    return DolfinxMesh(msh, cell_tags, facet_tags, domains, bcs)
