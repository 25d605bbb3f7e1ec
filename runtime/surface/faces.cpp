#include "surface/faces.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

#include "csg/parse_error.h"
#include "edges/find_edges.h"
#include "size3d/size_field3d.h"

namespace mg::surface {

bool project_to_surface(const csg::Surface& s, Vec3& x, double tol) {
  double last = INFINITY;
  for (int it = 0; it < 40; ++it) {
    const Vec3 gr = s.gradient(x);
    const double g2 = gr.squaredNorm();
    if (!(g2 > 0)) return false;
    const Vec3 step = s.value(x) / g2 * gr;
    const double len = step.norm();
    if (!std::isfinite(len)) return false;
    x -= step;
    // Quadratic convergence: stop below tol, or when the step stops
    // shrinking at rounding level.
    if (len <= tol || (len >= 0.5 * last && len <= 1e3 * tol)) return true;
    last = len;
  }
  return false;
}

void name_mesh(const csg::Geometry& g, const FaceSet& fs, Mesh& m) {
  // In file order of the names, so that the message points at the later one.
  std::vector<const FaceInfo*> order;
  for (const FaceInfo& f : fs.faces)
    if (!f.bcname.empty()) order.push_back(&f);
  std::stable_sort(order.begin(), order.end(), [](const FaceInfo* a, const FaceInfo* b) {
    return std::make_pair(a->bcname_loc.line, a->bcname_loc.col) < std::make_pair(b->bcname_loc.line, b->bcname_loc.col);
  });
  std::map<int, const FaceInfo*> named;  // bc -> the face that named it first
  for (const FaceInfo* fp : order) {
    const FaceInfo& f = *fp;
    auto [it, fresh] = named.emplace(f.bc, &f);
    if (!fresh && it->second->bcname != f.bcname) {
      const csg::SourceLoc first = it->second->bcname_loc;
      throw csg::ParseError(csg::format_error(
          g.file, f.bcname_loc,
          "bc " + std::to_string(f.bc) + " gets a second name, '" + f.bcname + "' (it is '" +
              it->second->bcname + "' from " + std::to_string(first.line) + ":" + std::to_string(first.col) +
              "): a name belongs to a bc number in .vol and .msh files; give these surfaces their own -bc"));
    }
    m.bc_names[f.bc] = f.bcname;
  }
  for (size_t t = 0; t < g.tlos.size(); ++t)
    if (g.tlos[t].flags.material) m.domain_names[static_cast<int>(t) + 1] = *g.tlos[t].flags.material;
}

void colour_faces(const csg::Geometry& g, Mesh& m) {
  // A face shows the colour of the tlo inside it, else of the one outside.
  auto colour_of = [&](int domain) -> std::optional<std::array<double, 3>> {
    if (domain < 1 || domain > static_cast<int>(g.tlos.size())) return std::nullopt;
    return g.tlos[static_cast<size_t>(domain - 1)].flags.col;
  };
  for (Index i = 0; i < m.num_face_descriptors(); ++i) {
    FaceDescriptor& d = m.face_descriptor(i);
    d.colour = colour_of(d.domain_in);
    if (!d.colour) d.colour = colour_of(d.domain_out);
  }
}

FaceSet find_faces(const csg::Geometry& g, const edges::EdgeSet& es) {
  FaceSet fs;
  fs.points = es.vertices;
  fs.kind.assign(es.vertices.size(), kVertexPoint);
  std::map<std::tuple<int, int, int, int>, int> index;
  auto face_of = [&](int s, int din, int dout, int sheet = -1) {
    auto [it, fresh] = index.try_emplace({s, din, dout, sheet}, static_cast<int>(fs.faces.size()));
    if (fresh) {
      FaceInfo f;
      f.surface = s;
      csg::Geometry::FaceBc bc = g.face_bc(s, din, dout);
      if (sheet >= 0) {  // a surface tlo's -bc and -bcname come first
        const csg::Flags& fl = g.sheets[static_cast<size_t>(sheet)].flags;
        // On a face between two domains the sheet's part is a face of its
        // own: without -bc it takes a number no surface's default has (as
        // Netgen gives it the next face number), so the files keep it apart.
        if (din != dout) bc.bc = g.num_surfaces() + 1 + sheet;
        if (fl.bc) bc.bc = *fl.bc;
        if (fl.bcname) bc.name = *fl.bcname, bc.name_loc = fl.bcname_loc;
      }
      f.bc = bc.bc;
      f.bcname = bc.name;
      f.bcname_loc = bc.name_loc;
      f.domain_in = din;
      f.domain_out = dout;
      f.sheet = sheet;
      fs.faces.push_back(f);
    }
    return it->second;
  };
  std::vector<char> has_edge(g.num_surfaces(), 0);
  for (size_t ei = 0; ei < es.edges.size(); ++ei) {
    const edges::Edge& e = es.edges[ei];
    std::vector<int> ids;
    const size_t n = e.points.size();
    for (size_t i = 0; i < n; ++i) {
      if (i == 0) {
        ids.push_back(e.start);
      } else if (i + 1 == n) {
        ids.push_back(e.end);
      } else {
        ids.push_back(static_cast<int>(fs.points.size()));
        fs.points.push_back(e.points[i]);
        fs.kind.push_back(kEdgePoint);
      }
    }
    fs.edge_points.push_back(ids);
    for (int s : e.surfaces) has_edge[s] = 1;
    for (const edges::EdgeFace& ef : e.faces) {
      has_edge[ef.surface] = 1;  // also a tangent surface's face (edges/local_faces.h)
      FaceInfo& f = fs.faces[face_of(ef.surface, ef.domain_in, ef.domain_out, ef.sheet)];
      f.edges.push_back(static_cast<int>(ei));
      const bool ccw = e.runs_ccw(ef);
      for (size_t i = 0; i + 1 < n; ++i)
        f.boundary.push_back(ccw ? std::array<int, 2>{ids[i], ids[i + 1]}
                                 : std::array<int, 2>{ids[i + 1], ids[i]});
    }
  }
  // Closed surfaces without edges: a bounded surface of a tlo with no edge on
  // it is either a whole face or no face (a proper part of a connected
  // surface would be bounded by edges).
  const double scale = edges::geometry_scale(g);
  for (int s = 0; s < g.num_surfaces(); ++s) {
    if (has_edge[s]) continue;
    const csg::Surface& surf = g.surface(s);
    // One with apexes (a lens: one spline with a tip at both ends) starts
    // from their fans (below), which cover its face as a seed would; a seed
    // too would be one more front to merge.
    if (!surf.apexes().empty()) continue;
    const csg::Box b = surf.bounding_box();
    if (!(b.lo.array().isFinite().all() && b.hi.array().isFinite().all())) continue;
    // A point on the surface: the box's top corner pulled onto it.
    Vec3 x = b.hi + 1e-3 * (b.hi - b.lo);
    if (!project_to_surface(surf, x, 1e-14 * scale)) {
      x = b.center() + Vec3(0.31, 0.17, 0.05).cwiseProduct(b.hi - b.lo);
      if (!project_to_surface(surf, x, 1e-14 * scale)) {
        fs.problems.push_back("surface " + std::to_string(s) + " (" + surf.describe() +
                              "): no point found on it");
        continue;
      }
    }
    const Vec3 n = surf.gradient(x).normalized();
    const double eps = 1e-7 * scale;
    const int din = size3d::domain_at(g, x - eps * n), dout = size3d::domain_at(g, x + eps * n);
    // A closed surface inside a surface tlo's solid: the sheet is all of it
    // (on a face between two domains: that face, with the sheet's flags).
    int sheet = -1;
    for (size_t k = 0; k < g.sheets.size(); ++k)
      if (g.sheets[k].surface == s && (g.inside(g.sheets[k].region, x - eps * n) == csg::Tri::Yes ||
                                       g.inside(g.sheets[k].region, x + eps * n) == csg::Tri::Yes))
        sheet = static_cast<int>(k);
    if (din == dout && sheet < 0) continue;
    fs.faces[face_of(s, din, dout, sheet)].seeds.push_back(x);
  }
  // Apexes (section 3, singular points): each nappe around a vertex at a
  // cone's apex, sampled by generator points at a small distance r all
  // round, belongs to one face if all of them lie between the same domains.
  for (int s = 0; s < g.num_surfaces(); ++s)
    for (const csg::Surface::Apex& a : g.surface(s).apexes()) {
      int v = -1;
      for (size_t i = 0; i < es.vertices.size() && v < 0; ++i)
        if ((es.vertices[i] - a.p).norm() <= 1e-9 * scale) v = static_cast<int>(i);
      if (v < 0) continue;
      const double r = 1e-5 * scale, eps = 1e-3 * r * std::sin(a.half_angle);
      const std::string where = "the apex (" + std::to_string(a.p.x()) + ", " + std::to_string(a.p.y()) + ", " +
                                std::to_string(a.p.z()) + ") of surface " + std::to_string(s) + " (" +
                                g.surface(s).describe() + ")";
      // Another surface through the apex whose face passes over it (a cone's
      // tip touching a box face from inside): that face would need the apex
      // as an inner vertex, which its front does not make.
      for (int s2 = 0; s2 < g.num_surfaces(); ++s2) {
        const csg::Surface& o = g.surface(s2);
        const Vec3 gn = o.gradient(a.p);
        if (s2 == s || !(gn.norm() > 0) || std::abs(o.value(a.p)) > 1e-9 * scale * gn.norm()) continue;
        const Vec3 n = gn.normalized();
        const Vec3 ax = std::abs(n.x()) < 0.6 ? Vec3::UnitX() : Vec3::UnitY();
        const Vec3 t1 = n.cross(ax).normalized(), t2 = n.cross(t1);
        bool face = false;
        for (int j = 0; j < 8 && !face; ++j) {
          const double phi = 0.3 + 2 * M_PI * j / 8;
          Vec3 x = a.p + r * (std::cos(phi) * t1 + std::sin(phi) * t2);
          if (!project_to_surface(o, x, 1e-14 * scale)) continue;
          const Vec3 nx = o.gradient(x).normalized();
          face = size3d::domain_at(g, x - 1e-3 * r * nx) != size3d::domain_at(g, x + 1e-3 * r * nx);
        }
        if (face)
          fs.problems.push_back(where + " lies on a face of surface " + std::to_string(s2) + " (" + o.describe() +
                                "): a cone's tip touching a face is not supported");
      }
      for (int side : {1, -1}) {
        int din = -1, dout = -1;
        bool mixed = false;
        for (int j = 0; j < 8; ++j) {
          Vec3 x = csg::apex_generator_point(a, side, r, 0.3 + 2 * M_PI * j / 8);
          const Vec3 n = g.surface(s).gradient(x).normalized();
          const int di = size3d::domain_at(g, x - eps * n), dou = size3d::domain_at(g, x + eps * n);
          if (j == 0) din = di, dout = dou;
          mixed = mixed || di != din || dou != dout;
        }
        if (mixed) {
          fs.problems.push_back(
              where + ": another surface cuts its nappe at the apex; edges through an apex are not supported");
          continue;
        }
        if (din == dout) continue;
        const int fi = face_of(s, din, dout);
        fs.faces[fi].apexes.push_back({v, side, a});
      }
    }
  for (FaceInfo& f : fs.faces) {
    std::sort(f.edges.begin(), f.edges.end());
    f.edges.erase(std::unique(f.edges.begin(), f.edges.end()), f.edges.end());
  }
  // Every boundary must be closed: each point as often a start as an end.
  for (size_t fi = 0; fi < fs.faces.size(); ++fi) {
    std::map<int, int> bal;
    for (const auto& s : fs.faces[fi].boundary) ++bal[s[0]], --bal[s[1]];
    for (const auto& [p, v] : bal)
      if (v != 0) {
        const Vec3& x = fs.points[p];
        fs.problems.push_back("face " + std::to_string(fi) + " (surface " +
                              std::to_string(fs.faces[fi].surface) + "): boundary not closed at point (" +
                              std::to_string(x.x()) + ", " + std::to_string(x.y()) + ", " +
                              std::to_string(x.z()) + ")");
        break;
      }
  }
  return fs;
}

}  // namespace mg::surface
