#include "app/size_estimate.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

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

long long surface_triangle_limit(const csg::Geometry& g, const Options& o) {
  if (o.force || o.max_elements <= 0) return 0;
  const double est = estimate_csg_elements(g, o.maxh, false);
  const double limit = std::min(static_cast<double>(o.max_elements), std::max(1e6, 100 * est));
  return static_cast<long long>(limit);
}

SurfaceRunaway::SurfaceRunaway(long long limit)
    : std::runtime_error("more than " + std::to_string(limit) +
                         " surface triangles, 100 times the estimate from box size / h (or --max-elements): the "
                         "size field keeps shrinking somewhere (a singular point such as a cone's apex?); "
                         "--force goes on") {}

}  // namespace mg::app
