// Template part of mesh_samples.h.
#pragma once

#include <algorithm>
#include <vector>

namespace mg::samples {

template <class F>
void add_boundary_triangles(Mesh& m, F surface_of) {
  // Outward faces of a positive tet (a,b,c,d): the face opposite each vertex
  // ordered so that its normal points away from that vertex.
  static const int kFace[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  struct Side { std::array<Index, 3> key, f; int domain; };
  std::vector<Side> all;
  all.reserve(4 * size_t(m.num_tets()));
  for (const Tet& t : m.tets())
    for (const auto& fi : kFace) {
      std::array<Index, 3> f{t.v[fi[0]], t.v[fi[1]], t.v[fi[2]]};
      std::array<Index, 3> key = f;
      std::sort(key.begin(), key.end());
      all.push_back({key, f, t.domain});
    }
  // Sorting (not a map) keeps this fast for the million-tet grid_cube.
  std::stable_sort(all.begin(), all.end(), [](const Side& x, const Side& y) { return x.key < y.key; });
  for (size_t i = 0; i < all.size();) {
    size_t j = i;
    while (j < all.size() && all[j].key == all[i].key) ++j;
    const Side* use = nullptr;
    int out = 0;
    if (j - i == 1) {
      use = &all[i];
    } else if (j - i == 2 && all[i].domain != all[i + 1].domain) {
      use = all[i].domain < all[i + 1].domain ? &all[i] : &all[i + 1];
      out = use == &all[i] ? all[i + 1].domain : all[i].domain;
    }
    i = j;
    if (!use) continue;
    const Vec3& a = m.point(use->f[0]);
    const Vec3& b = m.point(use->f[1]);
    const Vec3& c = m.point(use->f[2]);
    Vec3 u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    Vec3 n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
    Vec3 g{(a[0] + b[0] + c[0]) / 3, (a[1] + b[1] + c[1]) / 3, (a[2] + b[2] + c[2]) / 3};
    int s = surface_of(n, g);
    Index fd = m.find_or_add_face_descriptor({s, s, use->domain, out});
    m.add_triangle({use->f, fd, 0});
  }
}

}  // namespace mg::samples
