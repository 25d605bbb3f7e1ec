// Test surfaces for the 3D front, built here: voxel unions (cube, slab,
// L-block, two-domain cube) with every voxel face split by its diagonal, and
// a sphere from a subdivided icosahedron. Orientation as in mesh.h: normals
// point from domain_in to domain_out.
#pragma once

#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <vector>

#include "mesh/mesh.h"

namespace mg::front3d::test {

// Cells (i,j,k), 0 <= i < n[0] ..., of size d[0] x d[1] x d[2], labelled by
// label(i,j,k) (0: outside). Every face between cells of different labels
// becomes two triangles.
inline Mesh voxel_surface(std::array<int, 3> n, std::array<double, 3> d,
                          const std::function<int(int, int, int)>& label) {
  Mesh m(3);
  std::map<std::array<int, 3>, Index> pts;
  auto P = [&](std::array<int, 3> q) {
    auto it = pts.find(q);
    if (it != pts.end()) return it->second;
    Index id = m.add_point({q[0] * d[0], q[1] * d[1], q[2] * d[2]});
    pts.emplace(q, id);
    return id;
  };
  auto L = [&](int i, int j, int k) {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return 0;
    return label(i, j, k);
  };
  for (int ax = 0; ax < 3; ++ax) {
    const int u = (ax + 1) % 3, v = (ax + 2) % 3;
    std::array<int, 3> c{};
    for (c[ax] = 0; c[ax] <= n[ax]; ++c[ax])
      for (c[u] = 0; c[u] < n[u]; ++c[u])
        for (c[v] = 0; c[v] < n[v]; ++c[v]) {
          std::array<int, 3> lo = c;
          lo[ax] -= 1;
          const int a = L(lo[0], lo[1], lo[2]), b = L(c[0], c[1], c[2]);
          if (a == b) continue;
          FaceDescriptor fd;
          bool plus;  // normal along +ax (from cell lo to cell c)
          if (a > 0) fd.domain_in = a, fd.domain_out = b, plus = true;
          else fd.domain_in = b, fd.domain_out = 0, plus = false;
          fd.surface = ax;
          const Index f = m.find_or_add_face_descriptor(fd);
          std::array<int, 3> q00 = c, q10 = c, q11 = c, q01 = c;
          q10[u] += 1;
          q11[u] += 1, q11[v] += 1;
          q01[v] += 1;
          Index p00 = P(q00), p10 = P(q10), p11 = P(q11), p01 = P(q01);
          // u x v = +e_ax.
          if (plus) {
            m.add_triangle({{p00, p10, p11}, f});
            m.add_triangle({{p00, p11, p01}, f});
          } else {
            m.add_triangle({{p00, p11, p10}, f});
            m.add_triangle({{p00, p01, p11}, f});
          }
        }
  }
  return m;
}

inline Mesh cube_surface(int n) {
  return voxel_surface({n, n, n}, {1.0 / n, 1.0 / n, 1.0 / n}, [](int, int, int) { return 1; });
}

// Unit sphere, icosahedron subdivided `levels` times, outward normals.
inline Mesh sphere_surface(int levels, double radius = 1.0) {
  Mesh m(3);
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0},
                         {0, -1, t}, {0, 1, t}, {0, -1, -t}, {0, 1, -t},
                         {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {
      {0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
      {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
      {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  auto norm = [&](Vec3 p) {
    const double l = std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    return Vec3{p[0] / l * radius, p[1] / l * radius, p[2] / l * radius};
  };
  for (auto& p : v) p = norm(p);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> mid;
    auto M = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      Vec3 p;
      for (int k = 0; k < 3; ++k) p[k] = 0.5 * (v[a][k] + v[b][k]);
      v.push_back(norm(p));
      mid.emplace(key, static_cast<int>(v.size()) - 1);
      return static_cast<int>(v.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for (auto [a, b, c] : f) {
      const int ab = M(a, b), bc = M(b, c), ca = M(c, a);
      g.push_back({a, ab, ca});
      g.push_back({b, bc, ab});
      g.push_back({c, ca, bc});
      g.push_back({ab, bc, ca});
    }
    f.swap(g);
  }
  for (const auto& p : v) m.add_point(p);
  const Index fd = m.add_face_descriptor({0, 0, 1, 0});
  for (auto [a, b, c] : f) m.add_triangle({{a, b, c}, fd});
  return m;
}

inline double mean_edge(const Mesh& m) {
  double s = 0;
  for (const Triangle& t : m.triangles())
    for (int i = 0; i < 3; ++i) {
      const Vec3 &a = m.point(t.v[i]), &b = m.point(t.v[(i + 1) % 3]);
      s += std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                     (a[2] - b[2]) * (a[2] - b[2]));
    }
  return s / (3.0 * m.num_triangles());
}

// Enclosed volume of domain k's surface: sum over its triangles of the
// signed volumes of the tets (0, a, b, c), outward normals counted +.
inline double enclosed_volume(const Mesh& m, int k) {
  double vol = 0;
  for (const Triangle& t : m.triangles()) {
    const FaceDescriptor& fd = m.face_descriptor(t.face);
    const double s = fd.domain_in == k ? 1 : fd.domain_out == k ? -1 : 0;
    if (s == 0) continue;
    const Vec3 &a = m.point(t.v[0]), &b = m.point(t.v[1]), &c = m.point(t.v[2]);
    vol += s * (a[0] * (b[1] * c[2] - b[2] * c[1]) + a[1] * (b[2] * c[0] - b[0] * c[2]) +
                a[2] * (b[0] * c[1] - b[1] * c[0])) / 6;
  }
  return vol;
}

}  // namespace mg::front3d::test
