// Test meshes for the improvers: jittered grids, a grid of alternating
// diagonals (valences 4 and 8), front meshes of polygons, and a star in
// which the unguarded Laplace step inverts a triangle.
#pragma once

#include <random>
#include <vector>

#include "../front2d/polygons.h"
#include "check/mesh_check.h"
#include "front2d/mesher2d.h"
#include "improve/plane_data.h"
#include "mesh/mesh.h"
#include "mesh/mesh_samples.h"

namespace mg::improve::test {

// Moves every free point (see plane_data) by up to amount in x and y.
inline Mesh jittered(Mesh m, double amount, unsigned seed = 7) {
  const PlaneData d = plane_data(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (Index p = 0; p < m.num_points(); ++p)
    if (!d.fixed[size_t(p)]) {
      m.point(p)[0] += u(rng);
      m.point(p)[1] += u(rng);
    }
  return m;
}

// The unit square, n x n cells, each cut along the diagonal that alternates
// with (i + j): interior points get 4 or 8 triangles.
inline Mesh union_jack(int n) {
  Mesh m(2);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.add_point({double(i) / n, double(j) / n, 0});
  auto id = [n](int i, int j) { return Index(i + (n + 1) * j); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if ((i + j) % 2 == 0) {
        m.add_triangle({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, -1, 1});
        m.add_triangle({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}, -1, 1});
      } else {
        m.add_triangle({{id(i, j), id(i + 1, j), id(i, j + 1)}, -1, 1});
        m.add_triangle({{id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)}, -1, 1});
      }
    }
  for (int i = 0; i < n; ++i) {
    m.add_segment({{id(i, 0), id(i + 1, 0)}, 1, 1, 0});
    m.add_segment({{id(n, i), id(n, i + 1)}, 2, 1, 0});
    m.add_segment({{id(n - i, n), id(n - i - 1, n)}, 3, 1, 0});
    m.add_segment({{id(0, n - i), id(0, n - i - 1)}, 4, 1, 0});
  }
  return m;
}

// The advancing-front mesh of polygon loops (outer ccw, holes cw) at size h.
inline Mesh front_mesh(const std::vector<front2d::test::Loop>& loops, double h) {
  const auto size = [h](double, double) { return h; };
  const front2d::Input in = front2d::test::polygon_input(loops, size);
  const front2d::Result r = front2d::mesh_domain(in, size);
  if (!r.ok) return Mesh(2);
  return front2d::to_mesh(in, r);
}

// Point 0 at the origin inside the star polygon R, F1, L1, L2, F2 with the
// reflex corner R = (0.1, 0) close to it: the centre of the neighbours,
// (3.62, 0), lies beyond R, where triangle (p, R, F1) is inverted.
inline Mesh nonconvex_star() {
  Mesh m(2);
  m.add_point({0, 0, 0});
  for (auto q : std::vector<Vec3>{{0.1, 0, 0}, {10, 10, 0}, {-1, 1, 0}, {-1, -1, 0}, {10, -10, 0}}) m.add_point(q);
  for (Index k = 1; k <= 5; ++k) {
    const Index next = k == 5 ? 1 : k + 1;
    m.add_triangle({{0, k, next}, -1, 1});
    m.add_segment({{k, next}, 1, 1, 0});
  }
  return m;
}

inline bool valid(const Mesh& m) { return check::check_plane_mesh(m).ok; }

}  // namespace mg::improve::test
