// The sources of the singular edges, faces and points (csg::SingularEntity):
// samples of the entity with the floor h_f, graded with slope 1 - factor
// (size_field3d.h), so that the layers of elements around it shrink by the
// factor from one to the next.
#include <algorithm>
#include <cmath>

#include "edges/find_edges.h"
#include "size3d/size_field3d.h"
#include "size3d/surface_projection.h"

namespace mg::size3d {
namespace {

// Whether x lies on one of the surfaces (to tol, by the first-order distance).
bool on_any(const csg::Geometry& g, const std::vector<int>& surfaces, const Vec3& x, double tol) {
  for (int s : surfaces) {
    const csg::Surface& f = g.surface(s);
    const double gn = f.gradient(x).norm();
    if (gn > 0 && std::abs(f.value(x)) / gn <= tol) return true;
  }
  return false;
}

bool contains(const std::vector<int>& v, int s) { return std::find(v.begin(), v.end(), s) != v.end(); }

// Whether edge ed bounds domain d (-tlo=d of a singular edge or point; 0:
// any edge). A point counts where one of its edges bounds d.
bool bounds(const edges::Edge& ed, int d) { return d == 0 || contains(ed.domains(), d); }

}  // namespace

void SizeField3d::add_singular_sources(const csg::Geometry& g, const edges::EdgeSet& es, const Vec3& lo,
                                       const Vec3& hi) {
  using K = csg::SingularEntity::Kind;
  const double scale = edges::geometry_scale(g);
  const double tol = 1e-9 * scale;
  for (const csg::SingularEntity& e : g.singulars) {
    const double q = e.factor, slope = 1 - q;
    const double h0 = rules_.global;
    const double floor_h = e.maxh ? std::min(*e.maxh, h0) : h0 * std::pow(q, e.levels);
    // Samples this far apart keep h on the entity below 1.5 h_f.
    double spacing = floor_h / slope;
    Sources t(slope);
    if (e.kind == K::Edge) {
      for (const edges::Edge& ed : es.edges) {
        const int a = ed.surfaces[0], b = ed.surfaces[1];
        const bool match = (contains(e.surfaces[0], a) && contains(e.surfaces[1], b)) ||
                           (contains(e.surfaces[0], b) && contains(e.surfaces[1], a));
        if (!match || ed.curve.empty() || !bounds(ed, e.domain)) continue;
        t.add(ed.curve[0], floor_h);
        for (size_t i = 1; i < ed.curve.size(); ++i) {
          const Vec3 d = ed.curve[i] - ed.curve[i - 1];
          const long n = std::min(1000000L, std::max(1L, std::lround(std::ceil(d.norm() / spacing))));
          for (long k = 1; k <= n; ++k) t.add(ed.curve[i - 1] + d * (double(k) / double(n)), floor_h);
        }
      }
    } else if (e.kind == K::Point) {
      std::vector<Vec3> found;
      for (const edges::Edge& ed : es.edges) {
        if (ed.curve.empty() || !bounds(ed, e.domain)) continue;
        for (const Vec3& p : {ed.curve.front(), ed.curve.back()}) {
          bool on_all = true;
          for (const std::vector<int>& s : e.surfaces) on_all = on_all && on_any(g, s, p, tol);
          bool seen = false;
          for (const Vec3& f : found) seen = seen || (f - p).norm() <= tol;
          if (on_all && !seen) found.push_back(p);
        }
      }
      for (const Vec3& p : found) t.add(p, floor_h);
    } else {
      // Grid nodes near a surface of the solid, projected onto it, where it
      // is a face (of the tlo, in the TLO SOLID form); at most 256 per axis
      // (a coarser grid raises h on the face above 1.5 h_f).
      // (On a face the samples stand in a 2D pattern: sqrt 2 closer.)
      const Vec3 ext = hi - lo;
      spacing = std::max(spacing / std::sqrt(2.0), ext.maxCoeff() / 255);
      const int nx = 1 + static_cast<int>(std::ceil(ext.x() / spacing));
      const int ny = 1 + static_cast<int>(std::ceil(ext.y() / spacing));
      const int nz = 1 + static_cast<int>(std::ceil(ext.z() / spacing));
      for (int s : e.surfaces[0]) {
        const csg::Surface& surf = g.surface(s);
        for (int i = 0; i < nx; ++i)
          for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k) {
              const Vec3 x0 = lo + spacing * Vec3(i, j, k);
              if (std::abs(surf.distance_bound(x0)) > spacing) continue;
              Vec3 x = x0;
              if (!project_to_surface(surf, x, tol) || (x - x0).norm() > spacing) continue;
              const Vec3 nrm = surf.gradient(x).normalized();
              const double eps = 1e-7 * scale;
              const int din = domain_at(g, x - eps * nrm), dout = domain_at(g, x + eps * nrm);
              if (din == dout || (e.domain && din != e.domain && dout != e.domain)) continue;
              t.add(x, floor_h);
            }
      }
    }
    if (t.size() > 0) singular_.push_back(std::move(t));
  }
}

}  // namespace mg::size3d
