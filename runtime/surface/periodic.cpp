#include "surface/periodic.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "edges/find_edges.h"

namespace mg::surface {

namespace {

bool on_surface(const edges::Edge& e, int s) { return e.surfaces[0] == s || e.surfaces[1] == s; }

// Distance from x to the polyline c.
double polyline_distance(const std::vector<Vec3>& c, const Vec3& x) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i + 1 < c.size(); ++i) {
    const Vec3 d = c[i + 1] - c[i];
    const double l2 = d.squaredNorm();
    const double t = l2 > 0 ? std::clamp((x - c[i]).dot(d) / l2, 0.0, 1.0) : 0.0;
    best = std::min(best, (c[i] + t * d - x).norm());
  }
  if (c.size() == 1) best = (c[0] - x).norm();
  return best;
}

// What S2's partner of a point of S1 is called, for messages.
std::string image_word(const csg::Identification& id) {
  using M = csg::Identification::Map;
  return id.map == M::Shift ? "translate" : id.map == M::Sphere || id.map == M::Cylinder ? "radial image" : "image";
}

// "identify periodic " or "FILE:L:C: identify closesurfaces ", for messages.
std::string what(const csg::Geometry& g, const csg::Identification& id) {
  return id.kind == csg::Identification::Kind::Periodic ? "identify periodic "
                                                        : statement_place(g, id) + "identify closesurfaces ";
}

std::string describe_edge(const edges::EdgeSet& es, int e) {
  const Vec3& a = es.vertices[es.edges[e].start];
  const Vec3& b = es.vertices[es.edges[e].end];
  char buf[200];
  std::snprintf(buf, sizeof buf, "edge %d from (%g, %g, %g) to (%g, %g, %g)", e, a.x(), a.y(), a.z(), b.x(), b.y(),
                b.z());
  return buf;
}

}  // namespace

std::string statement_place(const csg::Geometry& g, const csg::Identification& id) {
  if (id.kind != csg::Identification::Kind::CloseSurfaces) return "";
  return g.file + ":" + std::to_string(id.loc.line) + ":" + std::to_string(id.loc.col) + ": ";
}

std::string match_periodic_edges(const csg::Geometry& g, edges::EdgeSet& es, std::vector<EdgePartner>* pairs) {
  const double scale = edges::geometry_scale(g);
  // Vertices are Newton roots to ~1e-14 of the scale; translates of each
  // other within this are the same vertex.
  const double tol = 1e-8 * scale;
  const int ne = static_cast<int>(es.edges.size());
  for (size_t id = 0; id < g.identifications.size(); ++id) {
    const csg::Identification& ident = g.identifications[id];
    if (ident.kind == csg::Identification::Kind::CloseEdges) continue;  // surface/close_edges.h
    std::vector<int> source_of(ne, -1);
    for (int e = 0; e < ne; ++e) {
      const edges::Edge& src = es.edges[e];
      if (!on_surface(src, ident.s1) || src.points.size() < 2) continue;
      const Vec3 a = ident.image(es.vertices[src.start]), b = ident.image(es.vertices[src.end]);
      const Vec3 mid = ident.image(src.curve[src.curve.size() / 2]);
      int best = -1;
      bool best_rev = false;
      double best_d = std::numeric_limits<double>::infinity();
      for (int f = 0; f < ne; ++f) {
        const edges::Edge& img = es.edges[f];
        if (!on_surface(img, ident.s2) || img.closed != src.closed || img.curve.size() < 2) continue;
        const Vec3& ia = es.vertices[img.start];
        const Vec3& ib = es.vertices[img.end];
        bool fwd = (ia - a).norm() <= tol && (ib - b).norm() <= tol;
        bool rev = (ia - b).norm() <= tol && (ib - a).norm() <= tol;
        if (!fwd && !rev) continue;
        if (fwd && rev) {
          // A closed edge (or two vertices that coincide): the direction
          // from the tangents at the start.
          fwd = (src.curve[1] - src.curve[0]).dot(img.curve[1] - img.curve[0]) > 0;
          rev = !fwd;
        }
        const double d = polyline_distance(img.curve, mid);
        if (d < best_d) {
          best_d = d;
          best = f;
          best_rev = rev;
        }
      }
      // The shifted curve must be the partner's curve, not a chord away.
      if (best < 0 || !(best_d <= 0.05 * std::max(src.length, tol)))
        return what(g, ident) + ident.name1 + " " + ident.name2 + ": " + describe_edge(es, e) + " on '" +
               ident.name1 + "' has no " + image_word(ident) + " on '" + ident.name2 + "' (the two faces must be " +
               image_word(ident) + "s of each other)";
      if (source_of[best] >= 0)
        return what(g, ident) + ident.name1 + " " + ident.name2 + ": " + describe_edge(es, best) + " is the " +
               image_word(ident) + " of two edges";
      source_of[best] = e;
      pairs->push_back({static_cast<int>(id), e, best, best_rev});
    }
    for (int f = 0; f < ne; ++f)
      if (on_surface(es.edges[f], ident.s2) && source_of[f] < 0)
        return what(g, ident) + ident.name1 + " " + ident.name2 + ": " + describe_edge(es, f) + " on '" +
               ident.name2 + "' has no " + image_word(ident) + " on '" + ident.name1 + "' (the two faces must be " +
               image_word(ident) + "s of each other)";
  }
  // The images take their source's subdivision, shifted (the end points
  // stay the image's own vertices: faces use the vertex indices there).
  // Twice: with two identifications an image of one may be the source of
  // another (a box periodic in x and y), and the second pass makes every
  // pair agree.
  for (int pass = 0; pass < 2; ++pass)
  for (const EdgePartner& p : *pairs) {
    const edges::Edge& src = es.edges[p.source];
    edges::Edge& img = es.edges[p.image];
    const csg::Identification& ident = g.identifications[p.id];
    const size_t n = src.points.size();
    std::vector<Vec3> pts(n);
    std::vector<double> h(n);
    for (size_t i = 0; i < n; ++i) {
      const size_t k = p.reversed ? n - 1 - i : i;
      pts[i] = ident.image(src.points[k]);
      h[i] = src.h[k];
    }
    pts.front() = es.vertices[img.start];
    pts.back() = es.vertices[img.end];
    img.points = std::move(pts);
    img.h = std::move(h);
  }
  return "";
}

std::vector<FacePartner> match_periodic_faces(const csg::Geometry& g, const edges::EdgeSet& es, const FaceSet& fs,
                                              const std::vector<EdgePartner>& edges, std::string* error) {
  std::vector<FacePartner> out;
  for (size_t id = 0; id < g.identifications.size(); ++id) {
    const csg::Identification& ident = g.identifications[id];
    if (ident.kind == csg::Identification::Kind::CloseEdges) continue;
    // Per identification: an edge may be an image under two (x and y).
    std::vector<int> source_edge(es.edges.size(), -1);
    for (const EdgePartner& p : edges)
      if (p.id == static_cast<int>(id)) source_edge[p.image] = p.source;
    const Vec3 n1 = g.surface(ident.s1).gradient(Vec3::Zero());
    const Vec3 n2 = g.surface(ident.s2).gradient(Vec3::Zero());
    int sources = 0, images = 0;
    for (size_t fi = 0; fi < fs.faces.size(); ++fi) {
      const FaceInfo& img = fs.faces[fi];
      sources += img.surface == ident.s1;
      if (img.surface != ident.s2) continue;
      ++images;
      std::vector<int> want;
      for (int e : img.edges) want.push_back(source_edge[e]);
      std::sort(want.begin(), want.end());
      int found = -1;
      for (size_t fj = 0; fj < fs.faces.size() && found < 0; ++fj)
        if (fs.faces[fj].surface == ident.s1 && fs.faces[fj].edges == want) found = static_cast<int>(fj);
      // A whole closed surface (a sphere) has a seed and no edges: its
      // partner is the edge-free face on S1 with as many seeds.
      if (found < 0 || img.seeds.size() != fs.faces[size_t(found)].seeds.size()) {
        *error = what(g, ident) + ident.name1 + " " + ident.name2 + ": the face on '" + ident.name2 +
                 "' between domains " + std::to_string(img.domain_in) + " and " + std::to_string(img.domain_out) +
                 " is not the translate of a face on '" + ident.name1 + "'";
        return {};
      }
      bool turn = n1.dot(n2) < 0;
      if (ident.map != csg::Identification::Map::Shift) {
        // The normals at a point of the source face and at its image.
        const FaceInfo& src = fs.faces[size_t(found)];
        const Vec3 x = src.edges.empty() ? src.seeds[0] : es.vertices[size_t(es.edges[size_t(src.edges[0])].start)];
        turn = g.surface(ident.s1).gradient(x).dot(g.surface(ident.s2).gradient(ident.image(x))) < 0;
      }
      out.push_back({static_cast<int>(id), found, static_cast<int>(fi), turn});
    }
    if (sources == 0 || images == 0) {
      *error = what(g, ident) + ident.name1 + " " + ident.name2 + ": '" +
               (sources == 0 ? ident.name1 : ident.name2) + "' bounds no face of a tlo";
      return {};
    }
  }
  return out;
}

std::vector<int> edge_point_images(const FaceSet& fs, const std::vector<EdgePartner>& edges, int id) {
  std::vector<int> image_of(fs.points.size(), -1);
  for (const EdgePartner& p : edges) {
    if (p.id != id) continue;
    const std::vector<int>& s = fs.edge_points[p.source];
    const std::vector<int>& t = fs.edge_points[p.image];
    const size_t n = s.size();
    for (size_t i = 0; i < n && t.size() == n; ++i) image_of[s[p.reversed ? n - 1 - i : i]] = t[i];
  }
  return image_of;
}

std::vector<std::array<int, 3>> map_face(const csg::Geometry& g, const FacePartner& fp,
                                         const std::vector<std::array<int, 3>>& source, FaceSet& fs,
                                         std::vector<int>& image_of) {
  const csg::Identification& ident = g.identifications[fp.id];
  std::vector<std::array<int, 3>> out;
  out.reserve(source.size());
  for (const std::array<int, 3>& tri : source) {
    std::array<int, 3> im{};
    for (int k = 0; k < 3; ++k) {
      const int p = tri[k];
      if (static_cast<size_t>(p) >= image_of.size()) image_of.resize(fs.points.size(), -1);
      if (image_of[p] < 0) {
        // A face point (the boundary points come from the edge partners).
        image_of[p] = static_cast<int>(fs.points.size());
        fs.points.push_back(ident.image(fs.points[p]));
        fs.kind.push_back(kFacePoint);
      }
      im[k] = image_of[p];
    }
    if (fp.turn) std::swap(im[1], im[2]);
    out.push_back(im);
  }
  return out;
}

std::string remap_periodic_faces(const csg::Geometry& g, const std::vector<FacePartner>& faces,
                                 const std::vector<Mesh::Identification>& pairs,
                                 const std::vector<char>& point_kind, Mesh& m) {
  for (const FacePartner& fp : faces) {
    // Each identification its own map: a point on two source planes (an
    // edge of a box periodic in x and y) has an image under each.
    std::vector<Index> image_of(m.num_points(), -1);
    for (const Mesh::Identification& p : pairs)
      if (p.number == fp.id + 1) image_of[p.a] = p.b;
    const csg::Identification& ident = g.identifications[fp.id];
    std::vector<Index> src, img;
    for (Index i = 0; i < m.num_triangles(); ++i) {
      if (m.triangle(i).face == fp.source) src.push_back(i);
      if (m.triangle(i).face == fp.image) img.push_back(i);
    }
    if (src.size() != img.size())
      return "identify periodic: the improvement changed the number of triangles of a face";
    for (size_t k = 0; k < src.size(); ++k) {
      Triangle tr = m.triangle(src[k]);
      for (Index& v : tr.v) {
        const Index b = image_of[v];
        if (b < 0) return "identify periodic: a point of a source face has no image";
        v = b;
      }
      if (fp.turn) std::swap(tr.v[1], tr.v[2]);
      tr.face = fp.image;
      m.triangle(img[k]) = tr;
    }
    // The moved face points follow their sources (the edge and vertex
    // points did not move: the improvement keeps them fixed).
    for (Index i : src)
      for (Index v : m.triangle(i).v) {
        if (point_kind[v] != kFacePoint) continue;
        const mg::Vec3& a = m.point(v);
        const Vec3 b = ident.image(Vec3(a[0], a[1], a[2]));
        m.point(image_of[v]) = {b.x(), b.y(), b.z()};
      }
  }
  return "";
}

}  // namespace mg::surface
