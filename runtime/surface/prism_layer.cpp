#include "surface/prism_layer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <unordered_map>

#include "edges/find_edges.h"
#include "geom/predicates.h"
#include "mesh/prism_split.h"

namespace mg::surface {

namespace {

using CloseKind = csg::Identification::Kind;
using CloseMap = csg::Identification::Map;

double plane_distance(const csg::Surface& s, const Vec3& x) { return std::abs(s.value(x)) / s.gradient(x).norm(); }

std::string where(const Vec3& x) {
  char b[100];
  std::snprintf(b, sizeof b, "(%g, %g, %g)", x.x(), x.y(), x.z());
  return b;
}

std::string tlo_name(const csg::Geometry& g, int domain) {
  return domain >= 1 && domain <= static_cast<int>(g.tlos.size()) ? "tlo '" + g.tlos[domain - 1].name + "'"
                                                                    : "domain " + std::to_string(domain);
}

// Is b the partner of a across the gap (b = image(a))?
bool across(const csg::Identification& id, const Vec3& a, const Vec3& b, double tol) {
  if (id.map == CloseMap::Shift) return (b - a - id.shift).norm() <= tol;
  return (b - id.image(a)).norm() <= tol;
}

// The side of face f (domain) toward direction t: out where grad f . t > 0.
int domain_toward(const csg::Geometry& g, const FaceInfo& f, const Vec3& x, const Vec3& t) {
  return g.surface(f.surface).gradient(x).dot(t) > 0 ? f.domain_out : f.domain_in;
}

}  // namespace

std::vector<int> subdivide_gap_edges(const csg::Geometry& g, edges::EdgeSet& es) {
  std::vector<int> gap_of(es.edges.size(), -1);
  const double tol = 1e-8 * edges::geometry_scale(g);
  for (size_t id = 0; id < g.identifications.size(); ++id) {
    const csg::Identification& ident = g.identifications[id];
    if (ident.kind != CloseKind::CloseSurfaces) continue;
    const csg::Surface &s1 = g.surface(ident.s1), &s2 = g.surface(ident.s2);
    const int n = 1 << ident.reflevels;
    for (size_t e = 0; e < es.edges.size(); ++e) {
      edges::Edge& ed = es.edges[e];
      if (ed.closed || ed.curve.size() < 2) continue;
      const Vec3 a = es.vertices[ed.start], b = es.vertices[ed.end];
      const bool up = plane_distance(s1, a) <= tol && plane_distance(s2, b) <= tol && across(ident, a, b, tol);
      const bool down = plane_distance(s2, a) <= tol && plane_distance(s1, b) <= tol && across(ident, b, a, tol);
      if (!up && !down) continue;
      // Straight: every point of the followed curve on the chord.
      bool straight = true;
      const Vec3 d = (b - a).normalized();
      for (const Vec3& x : ed.curve) straight = straight && ((x - a) - (x - a).dot(d) * d).norm() <= tol;
      if (!straight) continue;
      gap_of[e] = static_cast<int>(id);
      ed.points.resize(size_t(n) + 1);
      ed.h.assign(size_t(n) + 1, (b - a).norm() / n);
      for (int k = 0; k <= n; ++k) ed.points[size_t(k)] = a + (double(k) / n) * (b - a);
      ed.points.front() = a;
      ed.points.back() = b;
    }
  }
  return gap_of;
}

std::vector<PrismLayer> find_prism_layers(const csg::Geometry& g, const edges::EdgeSet& es, const FaceSet& fs,
                                          const std::vector<EdgePartner>& edges, const std::vector<int>& gap_of,
                                          std::string* error) {
  std::vector<PrismLayer> out;
  const double tol = 1e-8 * edges::geometry_scale(g);
  for (size_t id = 0; id < g.identifications.size(); ++id) {
    const csg::Identification& ident = g.identifications[id];
    if (ident.kind != CloseKind::CloseSurfaces) continue;
    const std::string what =
        statement_place(g, ident) + "identify closesurfaces " + ident.name1 + " " + ident.name2 + ": ";
    const std::string pair = ident.map == CloseMap::Shift      ? "planes"
                             : ident.map == CloseMap::Sphere ? "spheres"
                             : ident.map == CloseMap::Cone   ? "cones"
                             : ident.map == CloseMap::Torus  ? "tori"
                             : ident.map == CloseMap::Quadric ? "ellipsoids"
                                                             : "cylinders";
    std::vector<char> source(es.edges.size(), 0), image(es.edges.size(), 0);
    for (const EdgePartner& p : edges)
      if (p.id == static_cast<int>(id)) source[p.source] = image[p.image] = 1;
    // The domains on S2's side of S1's faces.
    std::vector<int> domains;
    for (const FaceInfo& f : fs.faces) {
      if (f.surface != ident.s1 || (f.edges.empty() && f.seeds.empty())) continue;
      const Vec3 x = f.edges.empty() ? f.seeds[0] : es.vertices[es.edges[f.edges[0]].start];
      const int d = domain_toward(g, f, x, ident.direction(x));
      if (d == 0 || (ident.tlo >= 0 && d != ident.tlo + 1)) continue;
      if (std::find(domains.begin(), domains.end(), d) == domains.end()) domains.push_back(d);
    }
    for (const int d : domains) {
      PrismLayer L;
      L.id = static_cast<int>(id);
      L.domain = d;
      L.layers = 1 << ident.reflevels;
      for (size_t e = 0; e < es.edges.size(); ++e)
        if (source[e]) L.source_edges.push_back(static_cast<int>(e));
      for (size_t fi = 0; fi < fs.faces.size(); ++fi) {
        const FaceInfo& f = fs.faces[fi];
        if (f.domain_in != d && f.domain_out != d) continue;
        const Vec3 x = f.edges.empty() ? (f.seeds.empty() ? Vec3::Zero() : f.seeds[0])
                                       : es.edges[f.edges[0]].points[es.edges[f.edges[0]].points.size() / 2];
        if (f.surface == ident.s1 || f.surface == ident.s2) {
          // On S2 the direction back to S1 at x is about -direction(x):
          // the radial line through x (exactly for planes).
          const Vec3 t = ident.direction(x);
          const bool ok = f.surface == ident.s1 ? domain_toward(g, f, x, t) == d : domain_toward(g, f, x, -t) == d;
          if (!ok) {
            *error = what + tlo_name(g, d) + " lies on both sides of '" +
                     (f.surface == ident.s1 ? ident.name1 : ident.name2) + "' near " + where(x) +
                     ": a prism layer needs the tlo between the two " + pair + " only";
            return {};
          }
          if (f.surface == ident.s1) L.sources.push_back(static_cast<int>(fi));
          continue;
        }
        // A wall: bounded by edges on S1, on S2 and across the gap only,
        // and its surface contains the segments from S1 to S2 (between
        // planes a plane or cylinder along the shift, not a sphere's band;
        // between cylinders or spheres a surface holding the radial lines:
        // a plane across the axis or through it, a cone about the centre;
        // between cones or tori one holding S1's normal lines: a plane
        // through the axis, a cone about it normal to S1; a torus's
        // equator plane).
        // Then its quads are planar: the radial lines of two neighbouring
        // points lie in one plane there.
        bool wall = !f.edges.empty(), has_source = false;
        for (const int e : f.edges) {
          has_source = has_source || source[e];
          wall = wall && (source[e] || image[e] || gap_of[e] == static_cast<int>(id));
        }
        wall = wall && has_source;
        if (wall)
          for (const int e : f.edges) {
            if (!source[e]) continue;
            for (const Vec3& p : es.edges[e].points) {
              const Vec3 t = ident.direction(p);
              for (const double s : {0.25, 0.5, 0.75})
                wall = wall && plane_distance(g.surface(f.surface), p + s * t) <= tol;
            }
          }
        if (!wall) {
          *error = what + tlo_name(g, d) + " lies between the " + pair + ", but its face on surface " +
                   std::to_string(f.surface) + " near " + where(x) +
                   " does not span the gap from '" + ident.name1 + "' to '" + ident.name2 +
                   "' (a prism layer needs the whole tlo between the two " + pair +
                   ", its sides along the gap; -tlo= names the tlo to get prisms)";
          return {};
        }
        L.walls.push_back(static_cast<int>(fi));
      }
      if (L.sources.empty()) continue;
      out.push_back(std::move(L));
    }
  }
  return out;
}

std::string layers_need_split(const std::vector<PrismLayer>& layers, const FaceSet& fs) {
  auto is_layer = [&](int d) {
    for (const PrismLayer& L : layers)
      if (L.domain == d) return true;
    return false;
  };
  for (const PrismLayer& L : layers)
    for (const int w : L.walls) {
      const FaceInfo& f = fs.faces[w];
      const int other = f.domain_in == L.domain ? f.domain_out : f.domain_in;
      if (other != 0 && !is_layer(other))
        return "a side face of the prism layer in domain " + std::to_string(L.domain) + " is an interface with " +
               "the tets of domain " + std::to_string(other);
    }
  return "";
}

std::string build_prism_layers(const csg::Geometry& g, const std::vector<PrismLayer>& layers, const FaceSet& fs,
                               const std::vector<std::vector<Index>>& edge_chain, const std::vector<int>& gap_of,
                               bool split, Mesh& m) {
  const double tol = 1e-8 * edges::geometry_scale(g);
  // Per identification one column of points per point of S1: k/n of the
  // way to its image; shared by the layers, their walls and their prisms.
  std::vector<std::unordered_map<Index, std::vector<Index>>> columns(g.identifications.size());
  std::vector<std::unordered_map<Index, Index>> image(g.identifications.size());
  for (const Mesh::Identification& p : m.identifications) image[size_t(p.number - 1)][p.a] = p.b;
  auto vec = [&](Index i) { return Vec3(m.point(i)[0], m.point(i)[1], m.point(i)[2]); };
  for (const PrismLayer& L : layers) {
    const csg::Identification& ident = g.identifications[size_t(L.id)];
    auto& col = columns[size_t(L.id)];
    if (!col.empty()) continue;
    // The gap edges' own points (shared with the neighbouring faces).
    for (size_t e = 0; e < edge_chain.size(); ++e) {
      const std::vector<Index>& c = edge_chain[e];
      if (gap_of[e] != L.id || c.size() != size_t(L.layers) + 1) continue;
      const Vec3 a = vec(c.front()), b = vec(c.back());
      std::vector<Index> up(c);
      if (across(ident, b, a, tol)) std::reverse(up.begin(), up.end());
      else if (!across(ident, a, b, tol)) continue;
      if (plane_distance(g.surface(ident.s1), vec(up.front())) > tol) continue;
      col[up.front()] = up;
    }
  }
  std::string error;
  auto column = [&](const PrismLayer& L, Index p) -> const std::vector<Index>& {
    auto& col = columns[size_t(L.id)];
    auto it = col.find(p);
    if (it != col.end()) return it->second;
    std::vector<Index> c(size_t(L.layers) + 1);
    c[0] = p;
    auto im = image[size_t(L.id)].find(p);
    if (im == image[size_t(L.id)].end()) {
      error = statement_place(g, g.identifications[size_t(L.id)]) +
              "identify closesurfaces: a point of the layer's face on S1 has no image on S2";
      c.back() = p;
    } else {
      c.back() = im->second;
    }
    // On the radial line from p to its image (planes: the shift), at
    // radii in between.
    const Vec3 a = vec(p), t = vec(c.back()) - a;
    for (int k = 1; k < L.layers; ++k) {
      const Vec3 x = a + (double(k) / L.layers) * t;
      c[size_t(k)] = m.add_point({x.x(), x.y(), x.z()});
    }
    return col.emplace(p, std::move(c)).first->second;
  };
  std::vector<char> done(fs.faces.size(), 0);  // a wall between two layers once
  for (const PrismLayer& L : layers) {
    // Walls: a column of quads over each segment of an S1 edge of the wall.
    for (const int w : L.walls) {
      if (done[size_t(w)]) continue;
      done[size_t(w)] = 1;
      const csg::Surface& s = g.surface(fs.faces[size_t(w)].surface);
      for (const int e : fs.faces[size_t(w)].edges) {
        if (!std::binary_search(L.source_edges.begin(), L.source_edges.end(), e)) continue;
        const std::vector<Index>& c = edge_chain[size_t(e)];
        for (size_t i = 0; i + 1 < c.size(); ++i) {
          const std::vector<Index> ca = column(L, c[i]), cb = column(L, c[i + 1]);
          for (int k = 0; k < L.layers; ++k) {
            std::array<Index, 4> q{ca[size_t(k)], cb[size_t(k)], cb[size_t(k) + 1], ca[size_t(k) + 1]};
            const Vec3 p0 = vec(q[0]), p1 = vec(q[1]), p3 = vec(q[3]);
            const Vec3 mid = 0.5 * (p1 + p3);
            // Normal from domain_in to domain_out, as the triangles'.
            if ((p1 - p0).cross(p3 - p0).dot(s.gradient(mid)) < 0) std::swap(q[1], q[3]);
            if (split) {
              for (const auto& tri : split_quad(q)) {
                Triangle tr;
                tr.v = tri;
                tr.face = w;
                m.add_triangle(tr);
              }
            } else {
              m.add_quad({q, w});
            }
          }
        }
      }
    }
    // Prisms: over each triangle of the layer's faces on S1.
    const csg::Identification& ident = g.identifications[size_t(L.id)];
    for (Index ti = 0; ti < m.num_triangles(); ++ti) {
      const Triangle tr = m.triangle(ti);
      if (std::find(L.sources.begin(), L.sources.end(), tr.face) == L.sources.end()) continue;
      std::array<Index, 3> v = tr.v;
      const Vec3 t = ident.direction((vec(v[0]) + vec(v[1]) + vec(v[2])) / 3);
      if ((vec(v[1]) - vec(v[0])).cross(vec(v[2]) - vec(v[0])).dot(t) < 0) std::swap(v[1], v[2]);
      const std::vector<Index> c0 = column(L, v[0]), c1 = column(L, v[1]), c2 = column(L, v[2]);
      for (int k = 0; k < L.layers; ++k) {
        const std::array<Index, 6> pv{c0[size_t(k)], c1[size_t(k)], c2[size_t(k)], c0[size_t(k) + 1],
                                      c1[size_t(k) + 1], c2[size_t(k) + 1]};
        // S1's normal lines may cross inside the layer (a gap beyond S1's
        // radius of curvature, or S2's image points bunched by the map
        // between ellipsoids): then a prism turns over; say so here
        // rather than as the volume check's inverted tets.
        // (The sign from the predicates, as the volume check takes it.)
        for (const auto& t : split_prism(pv)) {
          if (error.empty() && pred::orient3d(m.point(t[0]).data(), m.point(t[1]).data(), m.point(t[2]).data(),
                                              m.point(t[3]).data()) <= 0)
            error = statement_place(g, ident) + "identify closesurfaces " + ident.name1 + " " + ident.name2 +
                    ": the prism over the triangle of '" + ident.name1 + "' near " +
                    where((vec(v[0]) + vec(v[1]) + vec(v[2])) / 3) +
                    " is inverted: the lines from its corners to their images on '" + ident.name2 +
                    "' cross inside the layer (it is thicker than the surfaces' curvature allows)";
        }
        m.add_prism({pv, L.domain});
      }
    }
    if (!error.empty()) return error;
  }
  return error;
}

}  // namespace mg::surface
