// Test meshes for the 3D improvers: the Kuhn (Freudenthal) lattice of a box
// (6 tets per cube), its surface triangles (and interfaces between domains)
// with face descriptors, perturbation of the interior points that keeps
// every tet positive, flattened tets, and the small configurations on which
// each swap kind must happen.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <vector>

#include "geom/predicates.h"
#include "improve/volume_data.h"
#include "mesh/element_quality.h"
#include "mesh/mesh.h"

namespace mg::improve::test {

inline bool tet_positive(const Mesh& m, const std::array<Index, 4>& v) {
  return pred::orient3d(m.point(v[0]).data(), m.point(v[1]).data(), m.point(v[2]).data(), m.point(v[3]).data()) > 0;
}

// Adds a tet, swapping two vertices if needed so it is positive.
inline void add_oriented(Mesh& m, std::array<Index, 4> v, int domain) {
  if (!tet_positive(m, v)) std::swap(v[2], v[3]);
  m.add_tet({v, domain});
}

// Replaces the surface triangles by the faces of the tets that lie in only
// one tet (domain_in = its domain, domain_out 0, outward) or between tets of
// different domains (domain_in = the smaller domain, normal towards the
// larger one). One face descriptor per (domain_in, domain_out) pair.
inline void add_surface(Mesh& m) {
  while (m.num_triangles() > 0) m.remove_triangle(m.num_triangles() - 1);
  // Faces (f0, f1, f2) of tet T with (f0, f1, f2, T[k]) even: normal inward.
  static const int face[4][3] = {{1, 3, 2}, {0, 2, 3}, {0, 3, 1}, {0, 1, 2}};
  struct Side { std::array<Index, 3> outward; int domain; };
  std::map<std::array<Index, 3>, std::vector<Side>> faces;
  for (const Tet& t : m.tets())
    for (int k = 0; k < 4; ++k) {
      std::array<Index, 3> f{t.v[size_t(face[k][0])], t.v[size_t(face[k][2])], t.v[size_t(face[k][1])]};
      std::array<Index, 3> key = f;
      std::sort(key.begin(), key.end());
      faces[key].push_back({f, t.domain});
    }
  for (auto& [key, sides] : faces) {
    if (sides.size() == 1) {
      const Index fd = m.find_or_add_face_descriptor({1, 1, sides[0].domain, 0});
      m.add_triangle({sides[0].outward, fd, 0});
    } else if (sides.size() == 2 && sides[0].domain != sides[1].domain) {
      const Side& s = sides[0].domain < sides[1].domain ? sides[0] : sides[1];
      const Side& o = sides[0].domain < sides[1].domain ? sides[1] : sides[0];
      const Index fd = m.find_or_add_face_descriptor({2, 2, s.domain, o.domain});
      m.add_triangle({s.outward, fd, 0});
    }
  }
}

// [0, n]^3 scaled by 1/n, each cube cut into the 6 tets of the Kuhn
// triangulation along its diagonal (conforming across cubes). domain_of
// (optional) gives each tet's domain from its centroid.
inline Mesh kuhn_lattice(int n, const std::function<int(const Vec3&)>& domain_of = {}) {
  Mesh m(3);
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) m.add_point({double(i) / n, double(j) / n, double(k) / n});
  auto id = [n](int i, int j, int k) { return Index(i + (n + 1) * (j + (n + 1) * k)); };
  static const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (auto& pm : perms) {
          int c[3] = {i, j, k};
          std::array<Index, 4> v;
          v[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[pm[s]];
            v[size_t(s) + 1] = id(c[0], c[1], c[2]);
          }
          Vec3 g{0, 0, 0};
          for (Index x : v)
            for (int a = 0; a < 3; ++a) g[size_t(a)] += 0.25 * m.point(x)[size_t(a)];
          add_oriented(m, v, domain_of ? domain_of(g) : 1);
        }
  add_surface(m);
  return m;
}

// Moves every free point (volume_data's rule) by up to amount (absolute) in
// each coordinate; a move that would make a tet of its star non-positive
// (exact) is tried at half the size, then dropped.
inline Mesh perturbed(Mesh m, double amount, unsigned seed = 7) {
  VolumeData d = volume_data(m);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (Index p = 0; p < d.num_points(); ++p) {
    if (d.fixed[size_t(p)]) continue;
    const double dx[3] = {u(rng), u(rng), u(rng)};
    for (double s = 1; s > 0.2; s *= 0.5) {
      const double q[3] = {d.p(p)[0] + s * dx[0], d.p(p)[1] + s * dx[1], d.p(p)[2] + s * dx[2]};
      if (star_valid_with(d, p, q)) {
        for (int k = 0; k < 3; ++k) d.p(p)[k] = q[k];
        break;
      }
    }
  }
  write_back(d, m);
  return m;
}

// Flattens tets on purpose: each of `count` free points (chosen at random)
// moves `fraction` of the way towards the plane of the face opposite it in
// one tet of its star, as far as its star stays positive (exact).
inline Mesh with_flat_tets(Mesh m, int count, double fraction, unsigned seed = 3) {
  VolumeData d = volume_data(m);
  std::mt19937 rng(seed);
  std::vector<Index> free;
  for (Index p = 0; p < d.num_points(); ++p)
    if (!d.fixed[size_t(p)]) free.push_back(p);
  std::shuffle(free.begin(), free.end(), rng);
  for (int c = 0; c < count && c < int(free.size()); ++c) {
    const Index p = free[size_t(c)];
    const TetV& t = d.t(d.star[size_t(p)][rng() % d.star[size_t(p)].size()]);
    const double* f[3];
    int n = 0;
    for (Index x : t)
      if (x != p) f[n++] = d.p(x);
    double u[3], v[3], nn[3], w[3];
    for (int k = 0; k < 3; ++k) u[k] = f[1][k] - f[0][k], v[k] = f[2][k] - f[0][k], w[k] = d.p(p)[k] - f[0][k];
    nn[0] = u[1] * v[2] - u[2] * v[1], nn[1] = u[2] * v[0] - u[0] * v[2], nn[2] = u[0] * v[1] - u[1] * v[0];
    const double nl2 = nn[0] * nn[0] + nn[1] * nn[1] + nn[2] * nn[2];
    const double dist = (w[0] * nn[0] + w[1] * nn[1] + w[2] * nn[2]) / nl2;
    for (double s = fraction; s > 0.05; s *= 0.7) {
      const double q[3] = {d.p(p)[0] - s * dist * nn[0], d.p(p)[1] - s * dist * nn[1], d.p(p)[2] - s * dist * nn[2]};
      if (star_valid_with(d, p, q)) {
        for (int k = 0; k < 3; ++k) d.p(p)[k] = q[k];
        break;
      }
    }
  }
  write_back(d, m);
  return m;
}

// Volume of the tets of each domain (index = domain number).
inline std::vector<double> domain_volumes(const Mesh& m) {
  std::vector<double> v(size_t(m.max_domain()) + 1, 0.0);
  for (const Tet& t : m.tets())
    v[size_t(t.domain)] += tet_volume(m.point(t.v[0]), m.point(t.v[1]), m.point(t.v[2]), m.point(t.v[3]));
  return v;
}

// The points of all surface triangles, with their coordinates.
inline std::map<Index, Vec3> surface_points(const Mesh& m) {
  std::map<Index, Vec3> out;
  for (const Triangle& t : m.triangles())
    for (Index p : t.v) out[p] = m.point(p);
  return out;
}

// Mesh of the tets (a, b, r_i, r_i+1) around the edge a-b, with the ring
// r_0 .. r_(n-1) given; surface added.
inline Mesh ring_mesh(const Vec3& a, const Vec3& b, const std::vector<Vec3>& ring) {
  Mesh m(3);
  const Index ia = m.add_point(a), ib = m.add_point(b);
  std::vector<Index> r;
  for (const Vec3& p : ring) r.push_back(m.add_point(p));
  const size_t n = r.size();
  for (size_t i = 0; i < n; ++i) add_oriented(m, {ia, ib, r[i], r[(i + 1) % n]}, 1);
  add_surface(m);
  return m;
}

}  // namespace mg::improve::test
