// The edge swap of two triangles (section 7, "topological improvement"),
// shared by the plane and the surface improvement: the quadrilateral of an
// edge and the swap of its diagonal on index arrays. Data has v(t, k) (corner
// k of triangle t), p(i) (point i), tri (3 indices a triangle); Topo has nbr
// (3 neighbours a triangle, nbr[3t + k] across edge k = (v(t,k), v(t,k+1)),
// -1 on the boundary).
#pragma once

#include <algorithm>
#include <cassert>
#include <cstddef>

#include "mesh/mesh.h"

namespace mg::improve::swap {

// The quadrilateral of edge k of t: t = (a, b, c), its neighbour u = (b, a, e).
struct Quad {
  Index t, u;
  Index a, b, c, e;
  int k, m;
};

template <class Data, class Topo>
bool quad_of(const Data& d, const Topo& topo, Index t, int k, Quad& q) {
  q.t = t;
  q.k = k;
  q.u = topo.nbr[3 * std::size_t(t) + std::size_t(k)];
  if (q.u < 0) return false;
  q.a = d.v(t, k);
  q.b = d.v(t, (k + 1) % 3);
  q.c = d.v(t, (k + 2) % 3);
  for (q.m = 0; q.m < 3; ++q.m)
    if (d.v(q.u, q.m) == q.b) break;
  assert(q.m < 3 && d.v(q.u, (q.m + 1) % 3) == q.a);
  q.e = d.v(q.u, (q.m + 2) % 3);
  return true;
}

// The smaller of the two triangles' qualities (e.g. min-angle sines) before
// and after the swap.
template <class Data, class Quality>
double pair_before(const Data& d, const Quad& q, Quality f) {
  return std::min(f(d.p(q.a), d.p(q.b), d.p(q.c)), f(d.p(q.b), d.p(q.a), d.p(q.e)));
}
template <class Data, class Quality>
double pair_after(const Data& d, const Quad& q, Quality f) {
  return std::min(f(d.p(q.c), d.p(q.a), d.p(q.e)), f(d.p(q.e), d.p(q.b), d.p(q.c)));
}

template <class Topo>
void replace_nbr(Topo& topo, Index x, Index from, Index to) {
  if (x < 0) return;
  for (int k = 0; k < 3; ++k)
    if (topo.nbr[3 * std::size_t(x) + std::size_t(k)] == from) topo.nbr[3 * std::size_t(x) + std::size_t(k)] = to;
}

// (a, b) -> (c, e): t becomes (c, a, e), u becomes (e, b, c); neighbours
// updated. Per-corner data of the caller (corner normals) moves the same way.
template <class Data, class Topo>
void swap_diagonal(Data& d, Topo& topo, const Quad& q) {
  const std::size_t t3 = 3 * std::size_t(q.t), u3 = 3 * std::size_t(q.u);
  const Index n_bc = topo.nbr[t3 + std::size_t((q.k + 1) % 3)], n_ca = topo.nbr[t3 + std::size_t((q.k + 2) % 3)];
  const Index n_ae = topo.nbr[u3 + std::size_t((q.m + 1) % 3)], n_eb = topo.nbr[u3 + std::size_t((q.m + 2) % 3)];
  d.tri[t3] = q.c, d.tri[t3 + 1] = q.a, d.tri[t3 + 2] = q.e;
  d.tri[u3] = q.e, d.tri[u3 + 1] = q.b, d.tri[u3 + 2] = q.c;
  topo.nbr[t3] = n_ca, topo.nbr[t3 + 1] = n_ae, topo.nbr[t3 + 2] = q.u;
  topo.nbr[u3] = n_eb, topo.nbr[u3 + 1] = n_bc, topo.nbr[u3 + 2] = q.t;
  replace_nbr(topo, n_ae, q.u, q.t);
  replace_nbr(topo, n_bc, q.t, q.u);
}

}  // namespace mg::improve::swap
