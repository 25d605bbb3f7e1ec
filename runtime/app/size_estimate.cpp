#include "app/size_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "surface/faces.h"

namespace mg::app {

namespace {

const double kInf = std::numeric_limits<double>::infinity();

std::string sci(double v) {
  std::ostringstream s;
  s.precision(2);
  s << v;
  return s.str();
}

}  // namespace

double estimate_csg_elements(const csg::Geometry& g, double maxh, bool volume) {
  double total = 0;
  for (const csg::TopLevelObject& t : g.tlos) {
    const csg::Vec3 d = (t.bbox.hi - t.bbox.lo).cwiseMax(0.0);
    double h = maxh > 0 ? maxh : kInf;
    if (t.flags.maxh) h = std::min(h, *t.flags.maxh);
    if (t.solid >= 0 && g.solids[t.solid].flags.maxh) h = std::min(h, *g.solids[t.solid].flags.maxh);
    if (!(h < kInf)) h = d.norm();
    if (!(h > 0)) continue;  // a point-like tlo
    total += volume ? d.prod() / (h * h * h) : 2 * (d.x() * d.y() + d.y() * d.z() + d.z() * d.x()) / (h * h);
  }
  return total;
}

double estimate_plane_elements(const geom2d::Geometry2D& g, double maxh) {
  if (g.points.empty()) return 0;
  geom2d::Vec2 lo = g.points[0].x, hi = lo;
  for (const geom2d::GeomPoint& p : g.points) {
    lo = lo.cwiseMin(p.x);
    hi = hi.cwiseMax(p.x);
  }
  const geom2d::Vec2 d = hi - lo;
  double h = maxh > 0 ? maxh : kInf;
  for (const geom2d::Domain& dom : g.domains) h = std::min(h, dom.maxh);
  if (!(h < kInf)) h = d.norm();
  if (!(h > 0)) return 0;
  return d.x() * d.y() / (h * h);
}

std::string element_limit_error(double estimate, const Options& o, const std::string& elements) {
  if (o.force || o.max_elements <= 0 || !(estimate > static_cast<double>(o.max_elements))) return "";
  return "the mesh would have about " + sci(estimate) + " " + elements + " (box size / h), more than " +
         "--max-elements " + std::to_string(o.max_elements) + "; give a larger -h (or -maxh), " +
         "--max-elements N or --force";
}

namespace {

struct Grid {
  csg::Vec3 lo, step;
  int n = 24;
  bool ok = false;
};

Grid tlo_grid(const csg::Geometry& g) {
  Grid gr;
  if (g.num_point_objects() == 0) return gr;
  const csg::Vec3 lo = g.objects_box().lo, hi = g.objects_box().hi;  // tlos and sheets
  gr.lo = lo;
  gr.step = (hi - lo) / gr.n;
  gr.ok = gr.step.allFinite() && gr.step.prod() > 0;
  return gr;
}

csg::Vec3 node(const Grid& gr, int i, int j, int k) {
  return gr.lo + csg::Vec3((i + 0.5) * gr.step.x(), (j + 0.5) * gr.step.y(), (k + 0.5) * gr.step.z());
}

}  // namespace

double estimate_surface_triangles(const csg::Geometry& g, const edges::EdgeSet& es,
                                  const size3d::SizeField3d& field) {
  const double per_area = 1 / 0.433;  // triangles per h^2
  double sum = 0;
  const Grid gr = tlo_grid(g);
  if (gr.ok) {
    const double t = 0.5 * gr.step.maxCoeff();  // slab |distance| <= t
    const double w = gr.step.prod() / (2 * t);  // the face area one node stands for
    const double eps = 1e-7 * gr.step.norm() * gr.n;
    for (int s = 0; s < g.num_surfaces(); ++s) {
      const csg::Surface& surf = g.surface(s);
      for (int i = 0; i < gr.n; ++i)
        for (int j = 0; j < gr.n; ++j)
          for (int k = 0; k < gr.n; ++k) {
            const csg::Vec3 x0 = node(gr, i, j, k);
            if (std::abs(surf.distance_bound(x0)) > t) continue;
            csg::Vec3 x = x0;
            if (!surface::project_to_surface(surf, x, 1e-12 * t) || (x - x0).norm() > t) continue;
            const csg::Vec3 nrm = surf.gradient(x).normalized();
            const int din = size3d::domain_at(g, x - eps * nrm), dout = size3d::domain_at(g, x + eps * nrm);
            if (din == dout && !size3d::on_sheet(g, s, x, eps * nrm)) continue;
            const double h = field.h_on_face(x, s, din, dout);
            if (h > 0) sum += w / (h * h);
          }
    }
  }
  const double H = field.global(), grading = field.grading();
  if (grading > 0)
    for (const edges::Edge& e : es.edges)
      for (size_t i = 0; i + 1 < e.points.size() && i + 1 < e.h.size(); ++i) {
        const double h0 = 0.5 * (e.h[i] + e.h[i + 1]);
        if (!(h0 > 0) || !(h0 < H)) continue;
        sum += (e.points[i + 1] - e.points[i]).norm() * static_cast<double>(e.faces.size()) *
               (1 / h0 - 1 / H) / grading;
      }
  return per_area * sum;
}

double estimate_tets(const csg::Geometry& g, const Mesh& surface, const size3d::SizeField3d& field) {
  const double per_volume = 1 / 0.1178;  // tets per h^3
  double sum = 0;
  const Grid gr = tlo_grid(g);
  if (gr.ok) {
    const double w = gr.step.prod();
    for (int i = 0; i < gr.n; ++i)
      for (int j = 0; j < gr.n; ++j)
        for (int k = 0; k < gr.n; ++k) {
          const csg::Vec3 x = node(gr, i, j, k);
          if (size3d::domain_at(g, x) == 0) continue;
          const double h = field.h(x);
          if (h > 0) sum += w / (h * h * h);
        }
  }
  const double H = field.global(), grading = field.grading();
  if (grading > 0)
    for (const Triangle& t : surface.triangles()) {
      const mg::Vec3 &a = surface.point(t.v[0]), &b = surface.point(t.v[1]), &c = surface.point(t.v[2]);
      const csg::Vec3 A(a[0], a[1], a[2]), B(b[0], b[1], b[2]), C(c[0], c[1], c[2]);
      const double h0 = field.h((A + B + C) / 3);
      if (!(h0 > 0) || !(h0 < H)) continue;
      const FaceDescriptor& d = surface.face_descriptor(t.face);
      const int sides = (d.domain_in > 0) + (d.domain_out > 0);
      sum += 0.5 * (B - A).cross(C - A).norm() * sides * (1 / (h0 * h0) - 1 / (H * H)) / (2 * grading);
    }
  return per_volume * sum;
}

long long element_run_limit(double estimate, const Options& o) {
  if (o.force || o.max_elements <= 0) return 0;
  const double limit = std::min(static_cast<double>(o.max_elements), kRunawayFactor * estimate + 1000);
  return static_cast<long long>(limit);
}

std::string run_limit_why(double estimate, long long limit, const Options& o) {
  if (limit >= o.max_elements) return " (--max-elements)";
  return ", 10 times the estimate of about " + sci(estimate) +
         " from the size field, plus 1000: the size field keeps shrinking there (a singular point such as a "
         "cone's apex?) or the face runs on past an edge that was not found; --force goes on";
}

}  // namespace mg::app
