#!/usr/bin/env python3
"""Poisson on a ball meshed by mesher, solved by DOLFINx 0.5: the L2 error
and its rate for P1 and P2 on straight (degree-1 geometry) and curved
(order=2, degree-2 geometry) meshes at three sizes.

    PYTHONPATH=build/python python3 python/examples/poisson_convergence.py

-Δu = f in the unit ball, u = g on its sphere, with the smooth solution
u = sin(2x) cos(y) exp(z/2) giving f and g. g is known on the sphere only,
as a user's boundary data are: a boundary node gets g at its radial
projection onto the sphere. The error is integrated over the mesh's own
domain. On the straight mesh the polyhedron misses the ball by O(h^2) (its
mid-edge nodes sit on chords, inside), so P2 stalls at rate 2 there; on
the curved mesh (mid nodes on the sphere) it reaches 3.
python/tests/test_dolfinx_poisson.py asserts these rates with this
module's functions.
"""

import math
import sys
import time

import numpy as np

import mesher
from mesher import csg

SIZES = (0.45, 0.3, 0.2)   # maxh; the curvature rules off so that maxh alone sets h
RADIUS = 1.0
CASES = (("P1", 1, 1), ("P2", 2, 1), ("P2", 2, 2))  # (name, space degree, geometry degree)


def ball_mesh(maxh, radius=RADIUS):
    """The ball at second order (its straight version: the corners only)."""
    geo = csg.CSGeometry().add(csg.sphere((0, 0, 0), radius))
    return geo.generate(maxh=maxh, order=2, chordal_error=0, curvature_safety=1, quiet=True)


def mean_edge(mesh):
    p, t = mesh.points, mesh.tets
    return float(np.mean([np.linalg.norm(p[t[:, a]] - p[t[:, b]], axis=1).mean()
                          for a, b in ((0, 1), (1, 2), (0, 2), (0, 3), (1, 3), (2, 3))]))


def exact(x, mod):
    """The solution as an expression of x, with mod = ufl or numpy."""
    return mod.sin(2 * x[0]) * mod.cos(x[1]) * mod.exp(x[2] / 2)


def solve(msh, degree):
    """P`degree` Poisson on a DOLFINx mesh: (L2 error, dofs, mesh volume)."""
    import ufl
    from dolfinx import fem, mesh as dmesh
    from dolfinx.fem.petsc import LinearProblem
    from mpi4py import MPI

    V = fem.FunctionSpace(msh, ("Lagrange", degree))
    x = ufl.SpatialCoordinate(msh)
    u_ex = exact(x, ufl)
    f = -ufl.div(ufl.grad(u_ex))
    u, v = ufl.TrialFunction(V), ufl.TestFunction(V)
    dx = ufl.dx(metadata={"quadrature_degree": 2 * degree + 3})
    a = ufl.inner(ufl.grad(u), ufl.grad(v)) * ufl.dx
    L = f * v * dx
    tdim = msh.topology.dim
    msh.topology.create_connectivity(tdim - 1, tdim)
    boundary = dmesh.exterior_facet_indices(msh.topology)
    g = fem.Function(V)
    g.interpolate(lambda p: exact(RADIUS * p / np.linalg.norm(p, axis=0), np))
    bc = fem.dirichletbc(g, fem.locate_dofs_topological(V, tdim - 1, boundary))
    problem = LinearProblem(a, L, bcs=[bc], petsc_options={
        "ksp_type": "cg", "pc_type": "gamg", "ksp_rtol": 1e-12, "ksp_atol": 1e-14, "ksp_max_it": 1000})
    uh = problem.solve()
    if problem.solver.getConvergedReason() <= 0:
        raise RuntimeError(f"CG did not converge: {problem.solver.getConvergedReason()}")
    err2 = fem.assemble_scalar(fem.form((uh - u_ex) ** 2 * dx))
    vol = fem.assemble_scalar(fem.form(fem.Constant(msh, 1.0) * ufl.dx(domain=msh)))
    comm = msh.comm
    err = math.sqrt(comm.allreduce(err2, op=MPI.SUM))
    return err, V.dofmap.index_map.size_global * V.dofmap.index_map_bs, comm.allreduce(vol, op=MPI.SUM)


def convergence(sizes=SIZES, cases=CASES):
    """{case name: [(h, error, dofs, volume), ...]} over the sizes, with the
    case names "P1 straight", "P2 straight", "P2 curved"."""
    rows = {f"{name} {'curved' if g == 2 else 'straight'}": [] for name, _, g in cases}
    for maxh in sizes:
        m = ball_mesh(maxh)
        h = mean_edge(m)
        meshes = {}
        for name, p, g in cases:
            if g not in meshes:
                meshes[g] = m.to_dolfinx(degree=g).mesh
            err, dofs, vol = solve(meshes[g], p)
            rows[f"{name} {'curved' if g == 2 else 'straight'}"].append((h, err, dofs, vol))
    return rows


def rates(rows):
    """The rate between each size and the one before: log(e0/e1) / log(h0/h1)."""
    return [math.log(e0 / e1) / math.log(h0 / h1) for (h0, e0, *_), (h1, e1, *_) in zip(rows, rows[1:])]


def table(results):
    lines = ["case          h       dofs    L2 error   rate   volume error"]
    exact_volume = 4 / 3 * math.pi * RADIUS ** 3
    for case, rows in results.items():
        r = [None] + rates(rows)
        for (h, err, dofs, vol), k in zip(rows, r):
            rate = "    " if k is None else f"{k:4.2f}"
            lines.append(f"{case:12s}  {h:.3f}  {dofs:6d}  {err:.3e}  {rate}   {(vol - exact_volume) / exact_volume:+.2e}")
    return "\n".join(lines)


if __name__ == "__main__":
    t0 = time.time()
    res = convergence()
    print(table(res))
    print(f"({time.time() - t0:.1f} s)", file=sys.stderr)
