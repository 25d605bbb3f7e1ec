#include "surface/mesh_surfaces.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "edges/find_edges.h"
#include "improve/surface_improve.h"
#include "surface/coverage.h"
#include "surface/edge_sizes.h"
#include "surface/face_jobs.h"
#include "surface/face_mesher.h"
#include "surface/user_points.h"
#include "surface/close_edges.h"
#include "surface/periodic.h"
#include "surface/prism_layer.h"

namespace mg::surface {

double min_angle_degrees(const Mesh& m) {
  double best = 180;
  for (const Triangle& t : m.triangles()) {
    Vec3 p[3];
    for (int k = 0; k < 3; ++k) p[k] = {m.point(t.v[k])[0], m.point(t.v[k])[1], m.point(t.v[k])[2]};
    for (int k = 0; k < 3; ++k) {
      double u[3], w[3];
      for (int j = 0; j < 3; ++j) {
        u[j] = p[(k + 1) % 3][j] - p[k][j];
        w[j] = p[(k + 2) % 3][j] - p[k][j];
      }
      const double c[3] = {u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]};
      const double s = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]);
      const double d = u[0] * w[0] + u[1] * w[1] + u[2] * w[2];
      best = std::min(best, std::atan2(s, d) * 180 / M_PI);
    }
  }
  return m.num_triangles() ? best : 0;
}

double max_surface_distance(const csg::Geometry& g, const Mesh& m, Index* where) {
  double worst = 0;
  std::vector<std::vector<csg::Surface::Apex>> apexes_of(g.num_surfaces());
  for (int k = 0; k < g.num_surfaces(); ++k) apexes_of[k] = g.surface(k).apexes();
  for (const Triangle& t : m.triangles()) {
    const int si = m.face_descriptor(t.face).surface;
    const csg::Surface& s = g.surface(si);
    const std::vector<csg::Surface::Apex>& apexes = apexes_of[si];
    for (Index v : t.v) {
      const csg::Vec3 x(m.point(v)[0], m.point(v)[1], m.point(v)[2]);
      const double ga = s.gradient(x).norm();
      double d = std::abs(s.value(x)) / ga;
      // At a cone's apex grad f vanishes and f is rounding of the size of
      // |grad f| there: the first-order distance means nothing; the
      // distance to the apex does (a vertex, csg::find_apex_points).
      for (const csg::Surface::Apex& a : apexes) d = std::min(d, (x - a.p).norm());
      if (!(d <= worst)) {
        worst = d;
        if (where) *where = v;
      }
    }
  }
  return worst;
}

namespace {

// After a face front gave up at `where`: two surfaces there (the face's and
// others bounding one of its domains, within 0.01 h) with normals within 10
// degrees of colinear, as where a cylinder touches another from inside
// along a line (colinear normals, section 3.3: a 0-degree cusp of the face
// itself, or of its boundary where two of its edges touch, which the face
// front cannot close), else "". Part of the message only.
std::string cusp_note(const csg::Geometry& g, const FaceSet& fs, size_t fi, const Vec3& where, double h) {
  const FaceInfo& f = fs.faces[fi];
  struct Near { int surface, face; double d; csg::Vec3 n; };
  std::vector<Near> near = {{f.surface, int(fi), 0.0, g.surface(f.surface).gradient(where)}};
  for (size_t j = 0; j < fs.faces.size(); ++j) {
    const FaceInfo& o = fs.faces[j];
    auto shares = [&](int d) { return d > 0 && (d == o.domain_in || d == o.domain_out); };
    bool seen = false;
    for (const Near& x : near) seen = seen || x.surface == o.surface;
    if (seen || !(shares(f.domain_in) || shares(f.domain_out))) continue;
    const csg::Surface& s = g.surface(o.surface);
    const double d = std::abs(s.distance_bound(where));
    if (d <= 0.01 * h) near.push_back({o.surface, int(j), d, s.gradient(where)});
  }
  for (size_t a = 0; a < near.size(); ++a)
    for (size_t b = a + 1; b < near.size(); ++b) {
      const csg::Vec3 &n = near[a].n, &m = near[b].n;
      if (!(n.norm() > 0 && m.norm() > 0)) continue;
      const double c = std::min(1.0, std::abs(n.normalized().dot(m.normalized())));
      if (c < std::cos(10 * M_PI / 180)) continue;
      char buf[300];
      std::snprintf(buf, sizeof buf,
                    "; surfaces %d and %d (faces %d and %d, %.2g and %.2g from there) have normals %.2g degrees "
                    "from colinear there: they touch or nearly touch (a 0-degree cusp or a thin gap, section 3.3)",
                    near[a].surface, near[b].surface, near[a].face, near[b].face, near[a].d, near[b].d,
                    std::acos(c) * 180 / M_PI);
      return buf;
    }
  return "";
}

}  // namespace

SurfaceResult mesh_surfaces(const csg::Geometry& g, const edges::EdgeSet& es, const SurfaceOptions& opt) {
  size3d::SizeOptions zo;
  zo.maxh = opt.maxh;
  zo.grading = opt.grading;
  zo.curvature_safety = opt.curvature_safety;
  zo.torus_factor = opt.torus_factor;
  zo.chordal_error = opt.chordal_error;
  zo.surface_curvature = opt.surface_curvature;
  const size3d::SizeField3d field(g, es, zo);
  return mesh_surfaces(g, es, field, opt);
}

SurfaceResult mesh_surfaces(const csg::Geometry& g, const edges::EdgeSet& es_in, const size3d::SizeField3d& field,
                            const SurfaceOptions& opt) {
  SurfaceResult res;
  edges::EdgeSet es = es_in;
  res.stats.resubdivided_edges = resubdivide_edges(g, field, es);
  // identify periodic: the edges on S2 take their partners' subdivision.
  std::vector<EdgePartner> edge_partners;
  if (!g.identifications.empty()) {
    res.error = match_periodic_edges(g, es, &edge_partners);
    if (!res.error.empty()) return res;
  }
  // identify closeedges: the edges F-S2 take their partners' points.
  std::vector<CloseEdgePair> close_pairs;
  if (!g.identifications.empty()) {
    res.error = match_close_edges(g, es, &close_pairs);
    if (!res.error.empty()) return res;
  }
  // identify closesurfaces: the straight edges across the gap, one segment
  // per prism layer.
  const std::vector<int> gap_of = subdivide_gap_edges(g, es);
  FaceSet fs = find_faces(g, es);
  if (!fs.problems.empty()) {
    res.error = fs.problems.front();
    return res;
  }
  // A closed surface without edges near another face (a cavity close to its
  // ball's wall, SizeOptions::close_surfaces) starts its front at the gap's
  // narrowest place, the field's smallest h there: a front that grows
  // towards smaller sizes closes its last hole there with triangles of
  // the larger h it brings (twice the gap's h on random seed 117 with the
  // chordal rule off), and those sag across the gap into the other face.
  // (Not with identifications: the periodic partners go by their seeds.)
  if (g.identifications.empty())
    for (FaceInfo& f : fs.faces) {
      Vec3 x;
      if (!f.edges.empty() || f.seeds.size() != 1 || f.sheet >= 0 || !field.close_surface_start(f.surface, &x)) continue;
      if (project_to_surface(g.surface(f.surface), x, 1e-14 * edges::geometry_scale(g))) f.seeds[0] = x;
    }
  std::vector<FacePartner> face_partners;
  std::vector<int> image_face(fs.faces.size(), -1);  // face -> its FacePartner, if an image
  std::vector<PrismLayer> layers;
  std::vector<char> wall_face(fs.faces.size(), 0);  // a side of a prism layer: quads, made below
  if (!g.identifications.empty()) {
    face_partners = match_periodic_faces(g, es, fs, edge_partners, &res.error);
    if (!res.error.empty()) return res;
    for (size_t k = 0; k < face_partners.size(); ++k) image_face[face_partners[k].image] = static_cast<int>(k);
    layers = find_prism_layers(g, es, fs, edge_partners, gap_of, &res.error);
    if (!res.error.empty()) return res;
    for (const PrismLayer& L : layers) {
      for (int w : L.walls) wall_face[w] = 1;
      res.layer_domains.push_back(L.domain);
    }
    if (!layers.empty()) {
      const std::string why = layers_need_split(layers, fs);
      res.prisms_split = opt.split_prisms || !why.empty();
      res.prisms_split_why = !why.empty() ? why : opt.split_why;
    }
  }
  // The box of all tlos, padded: the search trees' domain.
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  if (g.num_point_objects() > 0) {  // tlos and sheets
    lo = g.objects_box().lo;
    hi = g.objects_box().hi;
  }
  for (const Vec3& p : fs.points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Vec3 pad = Vec3::Constant(0.05 * (hi - lo).norm() + 1e-300);
  lo -= pad;
  hi += pad;

  FaceMeshOptions fo;
  fo.box_lo = lo;
  fo.box_hi = hi;
  fo.interpret = opt.interpret;
  fo.max_class = opt.max_class;
  fo.progress = opt.progress;
  fo.max_triangles = opt.max_triangles;
  fo.limit_why = opt.limit_why;
  fo.keep_twin_segments = !g.sheets.empty();
  Mesh& m = res.mesh;
  name_mesh(g, fs, m);  // before the work: a clash of names is an input error
  std::vector<std::vector<std::array<int, 3>>> tris(fs.faces.size());
  // The strips of identify closeedges: one layer of triangles, no front.
  std::vector<char> strip(fs.faces.size(), 0);
  std::vector<std::array<int, 3>> close_idents;  // (source point, image point, number)
  if (!close_pairs.empty()) {
    res.error = mesh_close_edge_strips(g, es, fs, close_pairs, tris, strip, &close_idents);
    if (!res.error.empty()) return res;
  }
  // The faces with a front, side by side (surface/face_jobs.h); the mesh
  // is the one of meshing them one after the other.
  std::vector<int> todo;
  for (size_t fi = 0; fi < fs.faces.size(); ++fi)
    if (image_face[fi] < 0 && !strip[fi] && !wall_face[fi]) todo.push_back(static_cast<int>(fi));
  FaceJobsResult fj = mesh_faces(g, fs, todo, field, fo, opt.threads, tris, &res.stats);
  long long total = fj.triangles;
  for (size_t fi = 0; fi < fs.faces.size(); ++fi) {
    if (fj.failed >= 0 && static_cast<int>(fi) > fj.failed) break;  // as a loop that stops at the failed face
    const FaceInfo& f = fs.faces[fi];
    FaceDescriptor d;
    d.surface = f.surface;
    d.bc = f.bc;
    d.domain_in = f.domain_in;
    d.domain_out = f.domain_out;
    m.add_face_descriptor(d);
    res.face_surface.push_back(f.surface);
  }
  if (fj.failed >= 0) {
    const FaceInfo& f = fs.faces[size_t(fj.failed)];
    const FaceMeshResult& fr = fj.failure;
    res.error = fr.error;
    if (fr.at_front)
      res.error += cusp_note(g, fs, size_t(fj.failed), fr.where,
                             field.h_on_face(fr.where, f.surface, f.domain_in, f.domain_out));
  }
  // The faces on S2 of identify periodic: their sources' triangles shifted.
  std::vector<std::vector<int>> image_of(g.identifications.size());
  if (res.error.empty())
    for (const FacePartner& fp : face_partners) {
      if (image_of[fp.id].empty()) image_of[fp.id] = edge_point_images(fs, edge_partners, fp.id);
      tris[fp.image] = map_face(g, fp, tris[fp.source], fs, image_of[fp.id]);
      total += static_cast<long long>(tris[fp.image].size());
    }
  colour_faces(g, m);
  for (size_t fi = 0; fi < fs.faces.size(); ++fi)  // a sheet shows its surface tlo's -col
    if (fs.faces[fi].sheet >= 0 && g.sheets[size_t(fs.faces[fi].sheet)].flags.col)
      m.face_descriptor(static_cast<Index>(fi)).colour = g.sheets[size_t(fs.faces[fi].sheet)].flags.col;
  // Points used by a triangle or an edge; the rest (removed by local repair)
  // are dropped.
  const int np = static_cast<int>(fs.points.size());
  std::vector<char> used(np, 0);
  for (const auto& ft : tris)
    for (const auto& t : ft)
      for (int v : t) used[v] = 1;
  for (const auto& ep : fs.edge_points)
    for (int v : ep) used[v] = 1;
  std::vector<Index> renum(np, -1);
  for (int p = 0; p < np; ++p)
    if (used[p]) {
      renum[p] = m.add_point({fs.points[p].x(), fs.points[p].y(), fs.points[p].z()});
      res.point_kind.push_back(fs.kind[p]);
    }
  for (size_t fi = 0; fi < tris.size(); ++fi)
    for (const auto& t : tris[fi]) {
      Triangle tr;
      tr.v = {renum[t[0]], renum[t[1]], renum[t[2]]};
      tr.face = static_cast<Index>(fi);
      m.add_triangle(tr);
    }
  // The identified point pairs: every point of a source face and its image.
  if (res.error.empty())
  for (const FacePartner& fp : face_partners) {
    std::vector<char> seen(np, 0);
    for (const auto& t : tris[fp.source])
      for (int v : t)
        if (!seen[v]) {
          seen[v] = 1;
          m.identifications.push_back({renum[v], renum[image_of[fp.id][v]], fp.id + 1});
        }
  }
  if (res.error.empty())
    for (const auto& c : close_idents) m.identifications.push_back({renum[c[0]], renum[c[1]], c[2]});
  if (!face_partners.empty() || !close_idents.empty()) {
    for (const csg::Identification& id : g.identifications) {
      // Netgen's identification types: 2 periodic, 3 close surfaces, 4 close edges.
      using K = csg::Identification::Kind;
      m.identification_types.push_back(id.kind == K::Periodic ? 2 : id.kind == K::CloseSurfaces ? 3 : 4);
      if (id.map == csg::Identification::Map::Shift) {
        const Vec3 t = id.shift;
        m.identification_maps.push_back({1, 0, 0, t.x(), 0, 1, 0, t.y(), 0, 0, 1, t.z(), 0, 0, 0, 1});
      } else if (id.map == csg::Identification::Map::Cone || id.map == csg::Identification::Map::Torus ||
                 id.map == csg::Identification::Map::Quadric) {
        // Not affine on S1 (the offset's scaling varies over it): no
        // matrix (zeros; the maps are written for periodic ones only).
        m.identification_maps.push_back({});
      } else {
        // The radial map restricted to S1 is affine: x -> c + P (x - c), P
        // the scaling by r2 / r1 across the axis (about the centre).
        const double l = id.radius2 / id.radius1;
        const Vec3 a = id.map == csg::Identification::Map::Cylinder ? id.axis : Vec3::Zero();
        const csg::Mat3 P = l * csg::Mat3::Identity() + (1 - l) * a * a.transpose();
        const Vec3 t = id.centre - P * id.centre;
        m.identification_maps.push_back({P(0, 0), P(0, 1), P(0, 2), t.x(), P(1, 0), P(1, 1), P(1, 2), t.y(),
                                         P(2, 0), P(2, 1), P(2, 2), t.z(), 0, 0, 0, 1});
      }
    }
    std::sort(m.identifications.begin(), m.identifications.end(),
              [](const Mesh::Identification& a, const Mesh::Identification& b) {
                return std::tie(a.number, a.a) < std::tie(b.number, b.a);
              });
    // A point on the boundary of two source faces (an interface) once.
    m.identifications.erase(std::unique(m.identifications.begin(), m.identifications.end(),
                                        [](const Mesh::Identification& a, const Mesh::Identification& b) {
                                          return a.number == b.number && a.a == b.a;
                                        }),
                            m.identifications.end());
  }
  // Edge segments with the (first two) face descriptors meeting the edge.
  std::vector<std::vector<int>> faces_of_edge(es.edges.size());
  for (size_t fi = 0; fi < fs.faces.size(); ++fi)
    for (int e : fs.faces[fi].edges) faces_of_edge[e].push_back(static_cast<int>(fi));
  for (size_t e = 0; e < es.edges.size(); ++e) {
    const std::vector<int>& ids = fs.edge_points[e];
    const std::vector<int>& fe = faces_of_edge[e];
    for (size_t i = 0; i + 1 < ids.size(); ++i) {
      Segment s;
      s.v = {renum[ids[i]], renum[ids[i + 1]]};
      s.index = static_cast<int>(e);
      s.left = fe.size() > 0 ? fe[0] : -1;
      s.right = fe.size() > 1 ? fe[1] : -1;
      m.add_segment(s);
    }
  }
  // The file's points on faces (surface/user_points.h).
  if (res.error.empty() && !g.points.empty()) res.error = insert_user_points(g, m, res.point_kind);
  // No face piece missed (surface/coverage.h), and the angles before the
  // improvement. With threads and an improvement to come, both run on a
  // copy of the mesh on a thread of their own, beside the improvement (the
  // surface of a single face is improved on one thread; issue 18): if the
  // check then finds a missed piece, the improved mesh is dropped for the
  // copy, as if the improvement had never run. The same mesh and figures
  // either way.
  const bool will_improve = opt.optimize_steps > 0 && m.num_triangles() > 0;
  std::optional<Mesh> unimproved;
  CoverageStats cov;
  std::exception_ptr check_failed;
  std::thread beside;
  struct Join {
    std::thread& t;
    ~Join() {
      if (t.joinable()) t.join();
    }
  } join_beside{beside};
  auto check = [&](const Mesh& of) {
    if (res.error.empty()) cov = check_coverage(g, of, field, 12, &wall_face);
    res.stats.min_angle_before = min_angle_degrees(of);
  };
  if (res.error.empty() && will_improve && opt.threads > 1) {
    const Vec3 x0(m.point(0)[0], m.point(0)[1], m.point(0)[2]);
    field.h_near_faces(x0);  // its lazy search trees are built here, on one thread
    unimproved.emplace(m);
    beside = std::thread([&] {
      try {
        check(*unimproved);
      } catch (...) {
        check_failed = std::current_exception();
      }
    });
  } else {
    check(m);
  }
  auto take_check = [&] {  // joins the check beside; false: a missed piece
    if (beside.joinable()) beside.join();
    if (check_failed) std::rethrow_exception(check_failed);
    res.stats.coverage_samples = cov.samples;
    if (cov.uncovered > 0 && res.error.empty()) res.error = cov.first;
    res.stats.min_angle = res.stats.min_angle_before;
    return cov.uncovered == 0;
  };
  if (!beside.joinable()) take_check();
  // Improvement (section 7, runtime/improve/surface_improve.h): edge and
  // vertex points stay fixed, moved points are projected onto their face's
  // surface, swaps stay within one face.
  if (res.error.empty() && will_improve) {
    std::vector<char> fixed(res.point_kind.size());
    for (size_t p = 0; p < fixed.size(); ++p) fixed[p] = res.point_kind[p] != kFacePoint;
    const double tol = 1e-15 * (hi - lo).norm();
    const improve::FaceProjector project = [&](int face, mg::Vec3& p) {
      const csg::Surface& s = g.surface(m.face_descriptor(face).surface);
      Vec3 x(p[0], p[1], p[2]);
      project_to_surface(s, x, tol);
      p = {x.x(), x.y(), x.z()};
      const Vec3 n = s.gradient(x).normalized();
      return mg::Vec3{n.x(), n.y(), n.z()};
    };
    const improve::SizeAt size = [&](const mg::Vec3& p) { return field.h_near_faces(Vec3(p[0], p[1], p[2])); };
    improve::SurfaceImproveOptions io;
    io.sweeps = opt.optimize_steps;
    io.threads = opt.threads;  // faces side by side; the same mesh
    const improve::SurfaceImproveStats is = improve::improve_surface(m, fixed, project, size, io);
    (void)is;
    if (!unimproved || take_check()) {
      res.stats.improved = true;
      // The improvement treats each face on its own: the images again.
      if (!face_partners.empty())
        res.error = remap_periodic_faces(g, face_partners, m.identifications, res.point_kind, m);
      res.stats.min_angle = min_angle_degrees(m);
    } else {
      m = std::move(*unimproved);  // the check failed: the mesh it checked
    }
  }
  // The prism layers over the final faces (periodic.h's images included).
  if (res.error.empty() && !layers.empty()) {
    std::vector<std::vector<Index>> chain(es.edges.size());
    for (size_t e = 0; e < es.edges.size(); ++e)
      for (int v : fs.edge_points[e]) chain[e].push_back(renum[v]);
    res.error = build_prism_layers(g, layers, fs, chain, gap_of, res.prisms_split, m);
    res.point_kind.resize(size_t(m.num_points()), kFacePoint);
    // identify periodic on two walls (a slab periodic in x): the walls are
    // translates by construction; their point pairs by position.
    bool paired = false;
    for (const FacePartner& fp : face_partners) {
      if (!wall_face[fp.source] || !res.error.empty()) continue;
      const Vec3 t = g.identifications[fp.id].shift;
      const double tol = 1e-9 * (hi - lo).norm();
      auto points_of = [&](int face) {
        std::vector<Index> v;
        for (const Quad& q : m.quads())
          if (q.face == face) v.insert(v.end(), q.v.begin(), q.v.end());
        for (const Triangle& tr : m.triangles())
          if (tr.face == face) v.insert(v.end(), tr.v.begin(), tr.v.end());
        std::sort(v.begin(), v.end());
        v.erase(std::unique(v.begin(), v.end()), v.end());
        return v;
      };
      const std::vector<Index> src = points_of(fp.source), img = points_of(fp.image);
      for (Index a : src) {
        const Vec3 x = Vec3(m.point(a)[0], m.point(a)[1], m.point(a)[2]) + t;
        Index b = -1;
        for (Index c : img)
          if ((Vec3(m.point(c)[0], m.point(c)[1], m.point(c)[2]) - x).norm() <= tol) b = c;
        if (b < 0) {
          res.error = "identify periodic: a point of a prism layer's wall has no translate on the other wall";
          break;
        }
        m.identifications.push_back({a, b, fp.id + 1});
        paired = true;
      }
    }
    if (paired) {
      std::sort(m.identifications.begin(), m.identifications.end(),
                [](const Mesh::Identification& a, const Mesh::Identification& b) {
                  return std::tie(a.number, a.a) < std::tie(b.number, b.a);
                });
      m.identifications.erase(std::unique(m.identifications.begin(), m.identifications.end(),
                                          [](const Mesh::Identification& a, const Mesh::Identification& b) {
                                            return a.number == b.number && a.a == b.a;
                                          }),
                              m.identifications.end());
    }
  }
  res.ok = res.error.empty();
  return res;
}

}  // namespace mg::surface
