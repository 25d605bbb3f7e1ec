#include "mesh/mesh_samples.h"

#include <cmath>
#include <cstdint>
#include <utility>

#include "mesh/element_quality.h"

namespace mg::samples {
namespace {

// Cube corner k = x + 2y + 4z, shifted by (x0, 0, 0).
void add_cube_points(Mesh& m, double x0) {
  for (int k = 0; k < 8; ++k) m.add_point({x0 + (k & 1), double((k >> 1) & 1), double((k >> 2) & 1)});
}

void add_positive_tet(Mesh& m, Index a, Index b, Index c, Index d, int domain) {
  if (tet_volume(m.point(a), m.point(b), m.point(c), m.point(d)) < 0) std::swap(b, c);
  m.add_tet({{a, b, c, d}, domain});
}

// Side of the box [0,xmax]x[0,1]x[0,1] a boundary face lies on: 1 x=0,
// 2 x=xmax, 3 y=0, 4 y=1, 5 z=0, 6 z=1; 7 for the interface x = 1 inside.
int box_side(const Vec3& n, const Vec3& g, double xmax) {
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(n[k]) > std::abs(n[axis])) axis = k;
  if (axis == 0) {
    if (g[0] < 0.5) return 1;
    if (g[0] > xmax - 0.5) return 2;
    return 7;
  }
  return axis == 1 ? (g[1] < 0.5 ? 3 : 4) : (g[2] < 0.5 ? 5 : 6);
}

void add_cube6_tets(Mesh& m, Index base, int domain) {
  // The six monotone lattice paths from corner 0 to corner 7.
  static const int path[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (const auto& p : path) add_positive_tet(m, base, base + p[0], base + p[1], base + 7, domain);
}

}  // namespace

Mesh cube5() {
  Mesh m(3);
  add_cube_points(m, 0);
  add_positive_tet(m, 1, 2, 4, 7, 1);
  add_positive_tet(m, 0, 1, 2, 4, 1);
  add_positive_tet(m, 3, 1, 2, 7, 1);
  add_positive_tet(m, 5, 1, 4, 7, 1);
  add_positive_tet(m, 6, 2, 4, 7, 1);
  add_boundary_triangles(m, [](const Vec3& n, const Vec3& g) { return box_side(n, g, 1); });
  return m;
}

Mesh cube6() {
  Mesh m(3);
  add_cube_points(m, 0);
  add_cube6_tets(m, 0, 1);
  add_boundary_triangles(m, [](const Vec3& n, const Vec3& g) { return box_side(n, g, 1); });
  return m;
}

Mesh two_domain_block() {
  Mesh m(3);
  // Points of the 3x2x2 lattice; index x + 3y + 6z.
  for (int k = 0; k < 12; ++k) m.add_point({double(k % 3), double((k / 3) % 2), double(k / 6)});
  auto corner = [](int x0, int k) { return Index(x0 + (k & 1) + 3 * ((k >> 1) & 1) + 6 * ((k >> 2) & 1)); };
  static const int path[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (int x0 = 0; x0 < 2; ++x0)
    for (const auto& p : path)
      add_positive_tet(m, corner(x0, 0), corner(x0, p[0]), corner(x0, p[1]), corner(x0, 7), x0 + 1);
  add_boundary_triangles(m, [](const Vec3& n, const Vec3& g) { return box_side(n, g, 2); });
  m.domain_names[1] = "left";
  m.domain_names[2] = "right";
  for (int s = 1; s <= 7; ++s) m.bc_names[s] = s == 7 ? "interface" : "side" + std::to_string(s);
  return m;
}

Mesh grid_cube(int n, double jitter, unsigned seed) {
  Mesh m(3);
  const int k = n + 1;
  std::uint64_t state = seed * 0x9E3779B97F4A7C15ull + 1;
  auto next = [&state]() {  // splitmix64: reproducible on every platform
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return double((z ^ (z >> 31)) >> 11) / 9007199254740992.0 * 2 - 1;
  };
  for (int z = 0; z < k; ++z)
    for (int y = 0; y < k; ++y)
      for (int x = 0; x < k; ++x) {
        Vec3 p{double(x) / n, double(y) / n, double(z) / n};
        bool interior = x > 0 && y > 0 && z > 0 && x < n && y < n && z < n;
        for (double& c : p) c += interior ? jitter * next() / n : 0.0;
        m.add_point(p);
      }
  auto id = [k](int x, int y, int z) { return Index(x + k * (y + k * z)); };
  static const int path[6][2] = {{1, 3}, {1, 5}, {2, 3}, {2, 6}, {4, 5}, {4, 6}};
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        auto corner = [&](int c) { return id(x + (c & 1), y + ((c >> 1) & 1), z + ((c >> 2) & 1)); };
        for (const auto& p : path) add_positive_tet(m, corner(0), corner(p[0]), corner(p[1]), corner(7), 1);
      }
  add_boundary_triangles(m, [](const Vec3& nrm, const Vec3& g) { return box_side(nrm, g, 1); });
  return m;
}

Mesh regular_tet() {
  Mesh m(3);
  m.add_point({0, 0, 0});
  m.add_point({1, 0, 0});
  m.add_point({0.5, std::sqrt(3.0) / 2, 0});
  m.add_point({0.5, std::sqrt(3.0) / 6, std::sqrt(2.0 / 3.0)});
  add_positive_tet(m, 0, 1, 2, 3, 1);
  int next = 0;
  add_boundary_triangles(m, [&next](const Vec3&, const Vec3&) { return ++next; });
  return m;
}

namespace {

// Grid (nx+1) x (ny+1) over [0, nx/n] x [0, ny/n]; returns point index of (i, j).
Mesh plane_grid(int n, int nx, int ny, int (*domain_of)(double x)) {
  Mesh m(2);
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) m.add_point({double(i) / n, double(j) / n, 0});
  auto id = [nx](int i, int j) { return Index(i + (nx + 1) * j); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int d = domain_of((i + 0.5) / n);
      m.add_triangle({{id(i, j), id(i + 1, j), id(i + 1, j + 1)}, -1, d});
      m.add_triangle({{id(i, j), id(i + 1, j + 1), id(i, j + 1)}, -1, d});
    }
  // Boundary segments, counterclockwise around the outside: domain on the left.
  for (int i = 0; i < nx; ++i) {
    m.add_segment({{id(i, 0), id(i + 1, 0)}, 1, domain_of((i + 0.5) / n), 0});
    m.add_segment({{id(nx - i, ny), id(nx - i - 1, ny)}, 3, domain_of((nx - i - 0.5) / n), 0});
  }
  for (int j = 0; j < ny; ++j) {
    m.add_segment({{id(nx, j), id(nx, j + 1)}, 2, domain_of((nx - 0.5) / n), 0});
    m.add_segment({{id(0, ny - j), id(0, ny - j - 1)}, 4, domain_of(0.5 / n), 0});
  }
  return m;
}

}  // namespace

Mesh unit_square(int n) {
  return plane_grid(n, n, n, [](double) { return 1; });
}

Mesh two_domain_rectangle(int n) {
  Mesh m = plane_grid(n, 2 * n, n, [](double x) { return x < 1 ? 1 : 2; });
  // Interface x = 1 going up (+y): domain 1 (x < 1) on the left, 2 on the right.
  for (int j = 0; j < n; ++j)
    m.add_segment({{Index(n + (2 * n + 1) * j), Index(n + (2 * n + 1) * (j + 1))}, 5, 1, 2});
  m.domain_names[1] = "left";
  m.domain_names[2] = "right";
  m.bc_names[5] = "interface";
  return m;
}

}  // namespace mg::samples
