// Test surfaces for the surface improver (also used by
// bench/surface_improve_bench.cpp): icosphere, octahedral sphere split at
// the equator into two faces, torus and open cylinder from (u, v) grids
// (optionally with alternating diagonals: valences 4 and 8), exact
// projectors, and a random tangential perturbation that re-projects.
#pragma once

#include <cmath>
#include <map>
#include <random>
#include <utility>
#include <vector>

#include "improve/surface_improve.h"
#include "mesh/mesh.h"

namespace mg::improve::test {

inline Vec3 scaled(const Vec3& p, double s) { return {p[0] * s, p[1] * s, p[2] * s}; }

// Sphere of radius r about the origin: every face on it.
inline FaceProjector sphere_projector(double r) {
  return [r](int, Vec3& p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const Vec3 n = scaled(p, 1.0 / l);
    p = scaled(n, r);
    return n;
  };
}

// Torus about the z axis: centre circle radius big, tube radius small.
inline FaceProjector torus_projector(double big, double small) {
  return [big, small](int, Vec3& p) {
    const double rho = std::hypot(p[0], p[1]);
    const Vec3 c{big * p[0] / rho, big * p[1] / rho, 0};
    Vec3 u{p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    const double l = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    u = scaled(u, 1.0 / l);
    p = {c[0] + small * u[0], c[1] + small * u[1], c[2] + small * u[2]};
    return u;
  };
}

// Cylinder about the z axis, radius r, outward normals.
inline FaceProjector cylinder_projector(double r) {
  return [r](int, Vec3& p) {
    const double rho = std::hypot(p[0], p[1]);
    const Vec3 n{p[0] / rho, p[1] / rho, 0};
    p = {r * n[0], r * n[1], p[2]};
    return n;
  };
}

// Subdivides every triangle into four (midpoints shared, projected with
// face 0's projector); segments are split at their midpoints too.
inline void subdivide(Mesh& m, const FaceProjector& proj) {
  std::map<std::pair<Index, Index>, Index> mid;
  auto midpoint = [&](Index a, Index b) {
    const auto key = std::minmax(a, b);
    auto it = mid.find(key);
    if (it != mid.end()) return it->second;
    const Vec3 &pa = m.point(a), &pb = m.point(b);
    Vec3 q{0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2])};
    proj(0, q);
    const Index i = m.add_point(q);
    mid[key] = i;
    return i;
  };
  std::vector<Triangle> tris;
  for (const Triangle& t : m.triangles()) {
    const Index a = t.v[0], b = t.v[1], c = t.v[2];
    const Index ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
    for (const auto& v : {std::array<Index, 3>{a, ab, ca}, {ab, b, bc}, {ca, bc, c}, {ab, bc, ca}})
      tris.push_back({v, t.face, 0});
  }
  std::vector<Segment> segs;
  for (const Segment& s : m.segments()) {
    const Index c = midpoint(s.v[0], s.v[1]);
    segs.push_back({{s.v[0], c}, s.index, s.left, s.right});
    segs.push_back({{c, s.v[1]}, s.index, s.left, s.right});
  }
  Mesh out(3);
  for (const Vec3& p : m.points()) out.add_point(p);
  for (Index f = 0; f < m.num_face_descriptors(); ++f) out.add_face_descriptor(m.face_descriptor(f));
  for (const Triangle& t : tris) out.add_triangle(t);
  for (const Segment& s : segs) out.add_segment(s);
  m = std::move(out);
}

// Icosahedron subdivided `levels` times, on the sphere of radius r; one
// face (descriptor 0: domain 1 inside, outward normals).
inline Mesh icosphere(int levels, double r = 1.0) {
  Mesh m(3);
  m.add_face_descriptor({1, 1, 1, 0});
  const double g = (1 + std::sqrt(5.0)) / 2;
  const double v[12][3] = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                           {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  const int f[20][3] = {{0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                        {11, 10, 2}, {10, 7, 6}, {7, 1, 8}, {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8},
                        {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  const FaceProjector proj = sphere_projector(r);
  for (const auto& p : v) {
    Vec3 q{p[0], p[1], p[2]};
    proj(0, q);
    m.add_point(q);
  }
  for (const auto& t : f) m.add_triangle({{t[0], t[1], t[2]}, 0, 0});
  for (int l = 0; l < levels; ++l) subdivide(m, proj);
  return m;
}

// Octahedron subdivided `levels` times on the unit sphere, split at the
// equator (z = 0, a chain of edges, stored as segments) into face 0 (z > 0)
// and face 1 (z < 0). fixed marks the equator points.
inline Mesh octasphere(int levels, std::vector<char>& fixed) {
  Mesh m(3);
  m.add_face_descriptor({1, 1, 1, 0});
  m.add_face_descriptor({2, 2, 1, 0});
  const double v[6][3] = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const auto& p : v) m.add_point({p[0], p[1], p[2]});
  for (int i = 0; i < 4; ++i) {
    m.add_triangle({{Index(i), Index((i + 1) % 4), 4}, 0, 0});
    m.add_triangle({{Index((i + 1) % 4), Index(i), 5}, 1, 0});
    m.add_segment({{Index(i), Index((i + 1) % 4)}, 0, 0, 1});
  }
  const FaceProjector proj = sphere_projector(1.0);
  for (int l = 0; l < levels; ++l) subdivide(m, proj);
  fixed.assign(size_t(m.num_points()), 0);
  for (Index p = 0; p < m.num_points(); ++p) fixed[size_t(p)] = m.point(p)[2] == 0.0;
  return m;
}

// A (u, v) grid of nu x nv cells, periodic in u (and in v if closed_v),
// cut along one diagonal, or along alternating diagonals (union jack:
// valences 4 and 8). at(i, j) gives the point; cells are counterclockwise
// seen from the normal side.
template <class At>
inline Mesh grid_surface(int nu, int nv, bool closed_v, bool union_jack, At&& at) {
  Mesh m(3);
  m.add_face_descriptor({1, 1, 1, 0});
  const int rows = closed_v ? nv : nv + 1;
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < nu; ++i) m.add_point(at(i, j));
  auto id = [&](int i, int j) { return Index((i % nu) + nu * (j % rows)); };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      const Index a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (!union_jack || (i + j) % 2 == 0) {
        m.add_triangle({{a, b, c}, 0, 0});
        m.add_triangle({{a, c, d}, 0, 0});
      } else {
        m.add_triangle({{a, b, d}, 0, 0});
        m.add_triangle({{b, c, d}, 0, 0});
      }
    }
  return m;
}

inline Mesh torus(int nu, int nv, double big, double small, bool union_jack) {
  return grid_surface(nu, nv, true, union_jack, [&](int i, int j) {
    const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
    return Vec3{(big + small * std::cos(v)) * std::cos(u), (big + small * std::cos(v)) * std::sin(u), small * std::sin(v)};
  });
}

// Open cylinder, radius r, z in [0, height]; fixed marks the two rims.
inline Mesh cylinder(int nu, int nv, double r, double height, bool union_jack, std::vector<char>& fixed) {
  Mesh m = grid_surface(nu, nv, false, union_jack, [&](int i, int j) {
    const double u = 2 * M_PI * i / nu;
    return Vec3{r * std::cos(u), r * std::sin(u), height * j / nv};
  });
  fixed.assign(size_t(m.num_points()), 0);
  for (Index p = 0; p < m.num_points(); ++p) fixed[size_t(p)] = m.point(p)[2] == 0.0 || m.point(p)[2] == height;
  return m;
}

// Mean edge length (each edge counted from both triangles).
inline double mean_edge(const Mesh& m) {
  double s = 0;
  for (const Triangle& t : m.triangles())
    for (int k = 0; k < 3; ++k) {
      const Vec3 &a = m.point(t.v[size_t(k)]), &b = m.point(t.v[size_t((k + 1) % 3)]);
      s += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
    }
  return s / (3.0 * m.num_triangles());
}

// Moves every point with fixed[p] == 0 by up to amount in each of two
// tangent directions, then projects it back (with the face of one of its
// triangles).
inline void perturb(Mesh& m, const std::vector<char>& fixed, const FaceProjector& proj, double amount,
                    unsigned seed = 7) {
  std::vector<int> face(size_t(m.num_points()), -1);
  for (const Triangle& t : m.triangles())
    for (Index v : t.v) face[size_t(v)] = t.face;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (Index p = 0; p < m.num_points(); ++p) {
    if ((size_t(p) < fixed.size() && fixed[size_t(p)]) || face[size_t(p)] < 0) continue;
    Vec3 q = m.point(p);
    const Vec3 n = proj(face[size_t(p)], q);
    // Tangent frame.
    Vec3 a{1, 0, 0};
    if (std::abs(n[0]) > 0.6) a = {0, 1, 0};
    Vec3 e1{n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2], n[0] * a[1] - n[1] * a[0]};
    e1 = scaled(e1, 1.0 / std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]));
    const Vec3 e2{n[1] * e1[2] - n[2] * e1[1], n[2] * e1[0] - n[0] * e1[2], n[0] * e1[1] - n[1] * e1[0]};
    const double s = u(rng), t = u(rng);
    for (int i = 0; i < 3; ++i) q[size_t(i)] += s * e1[size_t(i)] + t * e2[size_t(i)];
    proj(face[size_t(p)], q);
    m.point(p) = q;
  }
}

inline double surface_area(const Mesh& m) {
  double a = 0;
  for (const Triangle& t : m.triangles()) {
    const Vec3 &p = m.point(t.v[0]), &q = m.point(t.v[1]), &r = m.point(t.v[2]);
    const Vec3 u{q[0] - p[0], q[1] - p[1], q[2] - p[2]}, w{r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const Vec3 c{u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
    a += 0.5 * std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
  }
  return a;
}

}  // namespace mg::improve::test
