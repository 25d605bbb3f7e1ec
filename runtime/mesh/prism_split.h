// Splitting a prism into three tets and a quad into two triangles by one
// rule that needs no neighbour information (Dompierre, Labbé, Vallet,
// Camarero, "How to subdivide pyramids, prisms and hexahedra into
// tetrahedra", 1999): every quad is cut by the diagonal from its smallest
// global vertex index. Two elements sharing a quad cut it the same way, so
// a split mesh conforms; and the prism's smallest vertex lies on two of its
// quads, both cut from it, so the three diagonals never form the cycle
// that has no split without a new point. Used by the checker (a prism is
// valid when its three tets are) and by `--prisms split`.
#pragma once

#include <algorithm>
#include <array>

#include "mesh/mesh.h"

namespace mg {

// The two triangles of quad v (same orientation as the quad).
inline std::array<std::array<Index, 3>, 2> split_quad(const std::array<Index, 4>& v) {
  const int i = int(std::min_element(v.begin(), v.end()) - v.begin());
  const Index a = v[size_t(i)], b = v[size_t((i + 1) % 4)], c = v[size_t((i + 2) % 4)], d = v[size_t((i + 3) % 4)];
  return {{{a, b, c}, {a, c, d}}};
}

// The three tets of a prism (a,b,c | d,e,f), d over a: positively oriented
// when the prism is (mesh.h).
inline std::array<std::array<Index, 4>, 3> split_prism(std::array<Index, 6> p) {
  // Bring the smallest vertex to position 0 by the prism's symmetries that
  // keep its orientation: turning both triangles, and swapping them with a
  // reflection of each.
  const int i = int(std::min_element(p.begin(), p.end()) - p.begin());
  if (i >= 3) p = {p[3], p[5], p[4], p[0], p[2], p[1]};
  while (p[0] != std::min({p[0], p[1], p[2], p[3], p[4], p[5]})) p = {p[1], p[2], p[0], p[4], p[5], p[3]};
  const Index a = p[0], b = p[1], c = p[2], d = p[3], e = p[4], f = p[5];
  // Quads (a,b,e,d) and (a,d,f,c) are cut from a; quad (b,c,f,e) from its
  // smallest vertex: b-f or c-e.
  if (std::min(b, f) < std::min(c, e)) return {{{a, b, c, f}, {a, b, f, e}, {a, e, f, d}}};
  return {{{a, b, c, e}, {a, e, c, f}, {a, e, f, d}}};
}

// A copy of m with every prism as its three tets and every quad as its two
// triangles (the mesh the checker and the tet-only writers see).
inline Mesh split_mixed(const Mesh& m) {
  Mesh s = m;
  s.clear_prisms();
  s.clear_quads();
  for (const Prism& p : m.prisms())
    for (const auto& t : split_prism(p.v)) s.add_tet({t, p.domain});
  for (const Quad& q : m.quads())
    for (const auto& t : split_quad(q.v)) {
      Triangle tr;
      tr.v = t;
      tr.face = q.face;
      s.add_triangle(tr);
    }
  return s;
}

}  // namespace mg
