#include "surface/coverage.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>
#include <vector>

#include "edges/find_edges.h"
#include "surface/box_tree3.h"
#include "surface/faces.h"

namespace mg::surface {
namespace {

// Distance from p to triangle abc (closest point by the region tests of
// Ericson, Real-Time Collision Detection 5.1.5).
double point_triangle_distance(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return (p - a).norm();
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return (p - b).norm();
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return (p - (a + d1 / (d1 - d3) * ab)).norm();
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return (p - c).norm();
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return (p - (a + d2 / (d2 - d6) * ac)).norm();
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0)
    return (p - (b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b))).norm();
  const double den = 1 / (va + vb + vc);
  return (p - (a + ab * (vb * den) + ac * (vc * den))).norm();
}

Vec3 vec(const mg::Vec3& p) { return Vec3(p[0], p[1], p[2]); }

}  // namespace

CoverageStats check_coverage(const csg::Geometry& g, const Mesh& m, const size3d::SizeField3d& field,
                             int samples_per_axis, const std::vector<char>* skip_face) {
  CoverageStats st;
  if (g.tlos.empty() || samples_per_axis < 2) return st;
  Vec3 lo = g.objects_box().lo, hi = g.objects_box().hi;  // tlos and sheets
  const double scale = edges::geometry_scale(g);
  // Several faces may share (surface, domains): a surface tlo marking part
  // of a face between two domains (edges/local_faces.cpp) splits it.
  std::map<std::tuple<int, int, int>, std::vector<int>> face_of;
  for (int f = 0; f < m.num_face_descriptors(); ++f) {
    const FaceDescriptor& d = m.face_descriptor(f);
    face_of[{d.surface, d.domain_in, d.domain_out}].push_back(f);
  }
  BoxTree3 tree;
  const Vec3 pad = Vec3::Constant(0.05 * (hi - lo).norm());
  const Vec3 tlo = lo - pad, thi = hi + pad;
  const double tl[3] = {tlo.x(), tlo.y(), tlo.z()}, th[3] = {thi.x(), thi.y(), thi.z()};
  tree.reset(tl, th);
  for (int t = 0; t < m.num_triangles(); ++t) {
    double box[6] = {INFINITY, INFINITY, INFINITY, -INFINITY, -INFINITY, -INFINITY};
    for (Index v : m.triangle(t).v)
      for (int k = 0; k < 3; ++k) {
        box[k] = std::min(box[k], m.point(v)[k]);
        box[3 + k] = std::max(box[3 + k], m.point(v)[k]);
      }
    tree.insert(t, box);
  }
  const int n = samples_per_axis;
  // Offset from the grid of the size field's samples, so both do not see
  // the same points.
  const Vec3 step = (hi - lo) / n;
  const double cell = step.norm();
  std::vector<int> near;
  const double eps = 1e-7 * scale;  // the offset of the side tests along the normal
  // Is the sample x on surface s within tol of a triangle of its face?
  // Samples between two equal domains are no face's and count as covered.
  // A sample at an apex of s (a grid point projected onto a cone may land
  // on its tip: `revolution` of a line from the axis at 18.4 degrees about
  // (1, 1, 1), tests/app/language_test.cpp) has no normal: its side points
  // straddle the tip, one in the solid's nappe, and read a face reversed.
  // The apex is a vertex of its faces' fans: covered.
  std::vector<std::vector<csg::Surface::Apex>> apexes(g.num_surfaces());
  for (int s = 0; s < g.num_surfaces(); ++s) apexes[s] = g.surface(s).apexes();
  auto covered_at = [&](int s, const Vec3& x, int& din, int& dout) {
    for (const csg::Surface::Apex& a : apexes[s])
      if ((x - a.p).norm() <= 10 * eps) {
        din = dout = 0;
        return true;
      }
    const Vec3 nrm = g.surface(s).gradient(x).normalized();
    din = size3d::domain_at(g, x - eps * nrm);
    dout = size3d::domain_at(g, x + eps * nrm);
    if (din == dout) return true;
    const double tol = 0.5 * field.h_on_face(x, s, din, dout);
    auto it = face_of.find({s, din, dout});
    if (it == face_of.end()) return false;
    const std::vector<int>& fs = it->second;
    if (skip_face)
      for (int f : fs)
        if ((*skip_face)[size_t(f)]) return true;
    const double q[6] = {x.x() - tol, x.y() - tol, x.z() - tol, x.x() + tol, x.y() + tol, x.z() + tol};
    near.clear();
    tree.query(q, near);
    for (int t : near) {
      const Triangle& tr = m.triangle(t);
      if (std::find(fs.begin(), fs.end(), tr.face) == fs.end()) continue;
      if (point_triangle_distance(x, vec(m.point(tr.v[0])), vec(m.point(tr.v[1])), vec(m.point(tr.v[2]))) <= tol)
        return true;
    }
    return false;
  };
  // A sample on an edge of its face (within the side tests' offset of
  // another surface r) says nothing about the domains there: its side points
  // x -+ eps n lie on r too, where the point tests are undecided (a grid
  // node on the edge of a box: trafo.geo's y = -6, tests/hostile/degenerate).
  // Such a sample is moved along s off r to both sides of the edge, each
  // side a sample of its own face; a direction t of r's normal in s's
  // tangent plane of zero length (r tangent to or the same as s) gives none.
  auto edge_direction = [&](int s, const Vec3& x, Vec3& t) {
    const Vec3 n = g.surface(s).gradient(x).normalized();
    for (int r = 0; r < g.num_surfaces(); ++r) {
      if (r == s) continue;
      const csg::Surface& sr = g.surface(r);
      const Vec3 gr = sr.gradient(x);
      const double gn = gr.norm();
      if (!(gn > 0) || !(std::abs(sr.value(x)) <= 10 * eps * gn)) continue;
      const Vec3 d = gr / gn - (gr.dot(n) / gn) * n;
      if (d.norm() < 0.1) continue;  // nearly tangent: no way off r along s
      t = d.normalized();
      return true;
    }
    return false;
  };
  struct Pending { Vec3 x; int depth; };
  std::vector<Pending> todo;
  for (int s = 0; s < g.num_surfaces(); ++s) {
    const csg::Surface& surf = g.surface(s);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const Vec3 x0 = lo + Vec3((i + 0.5) * step.x(), (j + 0.5) * step.y(), (k + 0.5) * step.z());
          if (std::abs(surf.distance_bound(x0)) > cell) continue;
          Vec3 x = x0;
          if (!project_to_surface(surf, x, 1e-14 * scale) || (x - x0).norm() > cell) continue;
          todo.assign(1, {x, 0});
          while (!todo.empty()) {
            const Pending p = todo.back();
            todo.pop_back();
            int din = 0, dout = 0;
            if (covered_at(s, p.x, din, dout)) {
              st.samples += din != dout;
              continue;
            }
            // Off the edge by far more than the side tests' offset, far
            // less than the tolerance h / 2; two levels reach a corner.
            Vec3 t;
            if (p.depth < 2 && edge_direction(s, p.x, t)) {
              const double delta = std::clamp(0.01 * field.h_on_face(p.x, s, din, dout), 100 * eps, 1e3 * eps);
              for (const double sign : {1.0, -1.0}) {
                Vec3 y = p.x + sign * delta * t;
                if (project_to_surface(surf, y, 1e-14 * scale)) todo.push_back({y, p.depth + 1});
              }
              continue;
            }
            ++st.samples;
            if (st.uncovered++ == 0) {
              char buf[300];
              std::snprintf(buf, sizeof buf,
                            "surface %d (%s) separates domains %d|%d at (%.9g, %.9g, %.9g), but no triangle of "
                            "that face is near: a face piece was missed (an edge bounding it not found?)",
                            s, surf.describe().c_str(), din, dout, p.x.x(), p.x.y(), p.x.z());
              st.first = buf;
            }
          }
        }
  }
  return st;
}

}  // namespace mg::surface
