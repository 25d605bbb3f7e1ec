#include "mesh/high_order.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace mg {
namespace {

using Bary4 = std::array<double, 4>;
using Bary3 = std::array<double, 3>;

Vec3 axpy(const Vec3& acc, double s, const Vec3& x) {
  return {acc[0] + s * x[0], acc[1] + s * x[1], acc[2] + s * x[2]};
}
Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// d x / d l_i of x(l) = sum_i x_i l_i (2 l_i - 1) + sum_(i,j) 4 x_ij l_i l_j,
// the barycentric coordinates taken as independent.
template <size_t N, size_t C, size_t E>
std::array<Vec3, C> bary_gradients(const std::array<Vec3, N>& x, const std::array<double, C>& l,
                                   const int (&edges)[E][2]) {
  std::array<Vec3, C> g{};
  for (size_t i = 0; i < C; ++i) g[i] = axpy(Vec3{0, 0, 0}, 4 * l[i] - 1, x[i]);
  for (size_t e = 0; e < E; ++e) {
    const int a = edges[e][0], b = edges[e][1];
    g[size_t(a)] = axpy(g[size_t(a)], 4 * l[size_t(b)], x[C + e]);
    g[size_t(b)] = axpy(g[size_t(b)], 4 * l[size_t(a)], x[C + e]);
  }
  return g;
}

// Test points of the tet: its 10 nodes, the degree-2 rule (a, b, b, b) with
// a = (5 + 3 sqrt 5) / 20, and the degree-3 rule (centroid, (1/2, 1/6, 1/6, 1/6)).
std::vector<Bary4> tet_test_points() {
  std::vector<Bary4> p;
  for (int i = 0; i < 4; ++i) {
    Bary4 l{0, 0, 0, 0};
    l[size_t(i)] = 1;
    p.push_back(l);
  }
  for (const auto& e : kTetEdges) {
    Bary4 l{0, 0, 0, 0};
    l[size_t(e[0])] = l[size_t(e[1])] = 0.5;
    p.push_back(l);
  }
  const double a = 0.5854101966249685, b = 0.1381966011250105;
  for (int i = 0; i < 4; ++i) {
    Bary4 l{b, b, b, b};
    l[size_t(i)] = a;
    p.push_back(l);
  }
  p.push_back({0.25, 0.25, 0.25, 0.25});
  for (int i = 0; i < 4; ++i) {
    Bary4 l{1.0 / 6, 1.0 / 6, 1.0 / 6, 1.0 / 6};
    l[size_t(i)] = 0.5;
    p.push_back(l);
  }
  return p;
}

// Triangle: its 6 nodes, the degree-2 rule (2/3, 1/6, 1/6), the centroid and
// the 6-point degree-4 rule (Strang-Fix / Dunavant 4).
std::vector<Bary3> triangle_test_points() {
  std::vector<Bary3> p = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0.5, 0.5, 0}, {0, 0.5, 0.5}, {0.5, 0, 0.5}};
  for (int i = 0; i < 3; ++i) {
    Bary3 l{1.0 / 6, 1.0 / 6, 1.0 / 6};
    l[size_t(i)] = 2.0 / 3;
    p.push_back(l);
  }
  p.push_back({1.0 / 3, 1.0 / 3, 1.0 / 3});
  for (const double a : {0.108103018168070, 0.816847572980459}) {
    const double b = (1 - a) / 2;
    for (int i = 0; i < 3; ++i) {
      Bary3 l{b, b, b};
      l[size_t(i)] = a;
      p.push_back(l);
    }
  }
  return p;
}

}  // namespace

SecondOrder make_second_order(const Mesh& m) {
  SecondOrder so;
  std::unordered_map<std::uint64_t, Index> id_of;
  id_of.reserve(size_t(m.num_tets()) * 7 / 5 + size_t(m.num_triangles()) * 3 / 2 + size_t(m.num_segments()));
  const Index np = m.num_points();
  auto node = [&](Index a, Index b) {
    const Index lo = std::min(a, b), hi = std::max(a, b);
    const std::uint64_t key = (std::uint64_t(std::uint32_t(lo)) << 32) | std::uint32_t(hi);
    auto [it, fresh] = id_of.try_emplace(key, np + Index(so.nodes.size()));
    if (fresh) {
      const Vec3 &p = m.point(a), &q = m.point(b);
      so.nodes.push_back({0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])});
      so.ends.push_back({a, b});
    }
    return it->second;
  };
  so.tet.reserve(size_t(m.num_tets()));
  if (m.dim() == 3)
    for (const Tet& t : m.tets()) {
      std::array<Index, 6> e{};
      for (int k = 0; k < 6; ++k) e[size_t(k)] = node(t.v[size_t(kTetEdges[k][0])], t.v[size_t(kTetEdges[k][1])]);
      so.tet.push_back(e);
    }
  for (const Triangle& t : m.triangles()) {
    std::array<Index, 3> e{};
    for (int k = 0; k < 3; ++k)
      e[size_t(k)] = node(t.v[size_t(kTriangleEdges[k][0])], t.v[size_t(kTriangleEdges[k][1])]);
    so.triangle.push_back(e);
  }
  for (const Segment& s : m.segments()) so.segment.push_back(node(s.v[0], s.v[1]));
  return so;
}

Vec3 straight_midpoint(const Mesh& m, const SecondOrder& so, Index k) {
  const Vec3 &p = m.point(so.ends[size_t(k)][0]), &q = m.point(so.ends[size_t(k)][1]);
  return {0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2])};
}

std::array<Vec3, 10> tet_nodes(const Mesh& m, const SecondOrder& so, Index t) {
  std::array<Vec3, 10> x;
  for (int i = 0; i < 4; ++i) x[size_t(i)] = m.point(m.tet(t).v[size_t(i)]);
  for (int e = 0; e < 6; ++e) x[size_t(4 + e)] = node_position(m, so, so.tet[size_t(t)][size_t(e)]);
  return x;
}

std::array<Vec3, 6> triangle_nodes(const Mesh& m, const SecondOrder& so, Index t) {
  std::array<Vec3, 6> x;
  for (int i = 0; i < 3; ++i) x[size_t(i)] = m.point(m.triangle(t).v[size_t(i)]);
  for (int e = 0; e < 3; ++e) x[size_t(3 + e)] = node_position(m, so, so.triangle[size_t(t)][size_t(e)]);
  return x;
}

double tet_jacobian_ratio(const std::array<Vec3, 10>& x, const std::array<double, 4>& l) {
  const std::array<Vec3, 4> g = bary_gradients(x, l, kTetEdges);
  // Columns d x / d l_k with l_0 = 1 - l_1 - l_2 - l_3.
  const Vec3 j1 = sub(g[1], g[0]), j2 = sub(g[2], g[0]), j3 = sub(g[3], g[0]);
  const double det = dot(cross(j1, j2), j3);
  const double det0 = dot(cross(sub(x[1], x[0]), sub(x[2], x[0])), sub(x[3], x[0]));
  return det / det0;
}

double triangle_jacobian_ratio(const std::array<Vec3, 6>& x, const std::array<double, 3>& l, bool planar) {
  const std::array<Vec3, 3> g = bary_gradients(x, l, kTriangleEdges);
  const Vec3 j1 = sub(g[1], g[0]), j2 = sub(g[2], g[0]);
  const Vec3 e1 = sub(x[1], x[0]), e2 = sub(x[2], x[0]);
  if (planar) return (j1[0] * j2[1] - j1[1] * j2[0]) / (e1[0] * e2[1] - e1[1] * e2[0]);
  const Vec3 n0 = cross(e1, e2);
  return dot(cross(j1, j2), n0) / dot(n0, n0);
}

double min_tet_jacobian_ratio(const std::array<Vec3, 10>& x) {
  static const std::vector<Bary4> pts = tet_test_points();
  double lo = std::numeric_limits<double>::infinity();
  for (const Bary4& l : pts) lo = std::min(lo, tet_jacobian_ratio(x, l));
  return lo;
}

double min_triangle_jacobian_ratio(const std::array<Vec3, 6>& x, bool planar) {
  static const std::vector<Bary3> pts = triangle_test_points();
  double lo = std::numeric_limits<double>::infinity();
  for (const Bary3& l : pts) lo = std::min(lo, triangle_jacobian_ratio(x, l, planar));
  return lo;
}

double curved_tet_volume(const std::array<Vec3, 10>& x) {
  // Degree 3: -4/5 at the centroid, 9/20 at the four (1/2, 1/6, 1/6, 1/6);
  // times the straight volume det0 / 6 (the ratio is det / det0).
  const double det0 = dot(cross(sub(x[1], x[0]), sub(x[2], x[0])), sub(x[3], x[0]));
  double s = -0.8 * tet_jacobian_ratio(x, {0.25, 0.25, 0.25, 0.25});
  for (int i = 0; i < 4; ++i) {
    Bary4 l{1.0 / 6, 1.0 / 6, 1.0 / 6, 1.0 / 6};
    l[size_t(i)] = 0.5;
    s += 0.45 * tet_jacobian_ratio(x, l);
  }
  return s * det0 / 6;
}

double curved_triangle_area_2d(const std::array<Vec3, 6>& x) {
  const Vec3 e1 = sub(x[1], x[0]), e2 = sub(x[2], x[0]);
  const double det0 = e1[0] * e2[1] - e1[1] * e2[0];
  double s = 0;
  for (int i = 0; i < 3; ++i) {
    Bary3 l{1.0 / 6, 1.0 / 6, 1.0 / 6};
    l[size_t(i)] = 2.0 / 3;
    s += triangle_jacobian_ratio(x, l, true) / 3;
  }
  return s * det0 / 2;
}

}  // namespace mg
