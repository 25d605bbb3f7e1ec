// Semantic checks and construction of the Geometry from the syntax tree.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>

#include "csg/bounding_box.h"
#include "csg/driver.h"
#include "csg/extrusion.h"
#include "csg/keywords.h"
#include "csg/localize.h"
#include "csg/motion.h"
#include "csg/parse.h"
#include "csg/polyhedron.h"
#include "csg/revolution_chain.h"
#include "csg/round_quadric.h"

namespace mg::csg {

namespace {

struct Signature {
  std::vector<int> groups;  // numbers per ';'-group
  const char* text;
  // What each group is, for moving the primitive: P a point, V a vector
  // (direction or axis), S a scalar (orthobrick is moved as six planes).
  const char* roles;
};

const std::map<std::string, Signature>& signatures() {
  static const std::map<std::string, Signature> s = {
      {"plane", {{3, 3}, "(px, py, pz; nx, ny, nz)", "PV"}},
      {"plain", {{3, 3}, "(px, py, pz; nx, ny, nz)", "PV"}},
      {"sphere", {{3, 1}, "(cx, cy, cz; r)", "PS"}},
      {"cylinder", {{3, 3, 1}, "(ax, ay, az; bx, by, bz; r)", "PPS"}},
      {"cone", {{3, 1, 3, 1}, "(ax, ay, az; ra; bx, by, bz; rb)", "PSPS"}},
      {"orthobrick", {{3, 3}, "(x1, y1, z1; x2, y2, z2)", "PP"}},
      {"brick", {{3, 3, 3, 3}, "(p1; p2; p3; p4), 3 numbers each", "PPPP"}},
      {"ellipsoid", {{3, 3, 3, 3}, "(c; v1; v2; v3), 3 numbers each", "PVVV"}},
      {"ellipticcylinder", {{3, 3, 3}, "(a; v1; v2), 3 numbers each", "PVV"}},
      {"torus", {{3, 3, 1, 1}, "(cx, cy, cz; nx, ny, nz; R; r)", "PVSS"}},
      {"ellipticcone", {{3, 3, 3, 1, 1}, "(a; vl; vs; h; r), a, vl, vs 3 numbers each", "PVVSS"}},
      {"revolution", {{3, 3}, "(p1x, p1y, p1z; p2x, p2y, p2z; curve)", "PP"}},
      {"extrusion", {{3}, "(path; profile; dx, dy, dz)", "V"}},
  };
  return s;
}

class Builder {
 public:
  Builder(const Ast& ast, const std::string& file) : ast_(ast), file_(file) { g_.file = file; }

  Geometry run() {
    for (const Curve2dDecl& c : ast_.curves) curve2d(c);
    for (const Curve3dDecl& c : ast_.curves3d) curve3d(c);
    for (const SolidDecl& d : ast_.solids) {
      auto it = names_.find(d.name);
      if (it != names_.end()) {
        SourceLoc f = g_.solids[it->second].loc;
        fail(d.loc, "redefinition of solid '" + d.name + "' (first defined at " +
                        std::to_string(f.line) + ":" + std::to_string(f.col) + ")");
      }
      int node = expr(d.expr);
      if (d.flags.factor || d.flags.levels || d.flags.tlo)
        fail(d.loc, "-factor, -levels and -tlo are flags of a singular statement, not of solid '" + d.name + "'");
      if (d.flags.reflevels || d.flags.tlo_name || d.flags.direction)
        fail(d.loc, "-reflevels, -tlo and -direction are flags of identify closesurfaces, not of solid '" + d.name +
                        "'");
      if (d.flags.material)
        fail(d.loc, "-material is a flag of a tlo, not of solid '" + d.name + "'");
      // Like -bc, a surface keeps the name of the first solid that gives one.
      if (d.flags.bc || d.flags.bcname)
        for (int s : g_.surfaces_of(node)) {
          if (d.flags.bc && g_.surface_bc[s] < 0) g_.surface_bc[s] = *d.flags.bc;
          if (d.flags.bcname && g_.surface_bcname[s].empty()) {
            g_.surface_bcname[s] = *d.flags.bcname;
            g_.surface_bcname_loc[s] = d.flags.bcname_loc;
          }
        }
      names_[d.name] = static_cast<int>(g_.solids.size());
      g_.solids.push_back({d.name, node, d.flags, d.loc});
    }
    if (ast_.tlos.empty()) fail(ast_.end, "no tlo: the file defines no top-level object");
    if (ast_.bounding_box) {
      const BoundingBoxDecl& b = *ast_.bounding_box;
      g_.bounding_box = Box(Vec3(b.lo[0], b.lo[1], b.lo[2]), Vec3(b.hi[0], b.hi[1], b.hi[2]));
    }
    for (const TloDecl& t : ast_.tlos) {
      auto it = names_.find(t.name);
      if (it == names_.end()) fail(t.loc, undefined(t.name));
      if (!t.surface.empty()) {
        sheet(t, it->second);
        continue;
      }
      if (t.flags.factor || t.flags.levels || t.flags.tlo)
        fail(t.loc, "-factor, -levels and -tlo are flags of a singular statement, not of tlo '" + t.name + "'");
      if (t.flags.reflevels || t.flags.tlo_name || t.flags.direction)
        fail(t.loc, "-reflevels, -tlo and -direction are flags of identify closesurfaces, not of tlo '" + t.name +
                        "'");
      if (t.flags.bcname)
        fail(t.flags.bcname_loc, "-bcname names the surfaces of a solid: give it in 'solid " + t.name +
                                     " = ...', not on the tlo");
      TopLevelObject tlo;
      tlo.name = t.name;
      tlo.solid = it->second;
      tlo.node = g_.solids[it->second].node;
      tlo.flags = t.flags;
      tlo.loc = t.loc;
      if (!solid_bounding_box(g_, tlo.node, &tlo.bbox, g_.bounding_box ? &*g_.bounding_box : nullptr)) {
        if (!g_.bounding_box)
          fail(t.loc, "tlo '" + t.name + "' is unbounded (not contained in a finite box)");
        const SourceLoc b = ast_.bounding_box->loc;
        fail(t.loc, "tlo '" + t.name + "' is unbounded or reaches outside the boundingbox (at " +
                        std::to_string(b.line) + ":" + std::to_string(b.col) + ")");
      }
      g_.tlos.push_back(tlo);
    }
    sheet_point_objects();
    for (const BcStatement& b : ast_.bc_statements) {
      auto it = names_.find(b.solid);
      if (it == names_.end()) fail(b.solid_loc, "undefined solid '" + b.solid + "'");
      Geometry::BcChange c;
      c.surfaces = g_.surfaces_of(g_.solids[it->second].node);
      for (size_t k = 0; k < g_.tlos.size() && c.domain == 0; ++k)
        if (g_.tlos[k].name == b.tlo) c.domain = static_cast<int>(k) + 1;
      if (c.domain == 0) fail(b.tlo_loc, "'" + b.tlo + "' is not a tlo");
      c.bc = b.bc;
      c.name = b.name;
      c.loc = b.loc;
      g_.bc_changes.push_back(std::move(c));
    }
    for (const PointDecl& d : ast_.points) user_point(d);
    for (const SingularDecl& d : ast_.singulars) singular(d);
    for (const IdentifyDecl& d : ast_.identifications) identification(d);
    return std::move(g_);
  }

 private:
  // tlo SOLID SURFACE: SURFACE must be a solid of one surface (a plane,
  // sphere, ...); its part inside SOLID is the sheet. Its flags are those
  // of a face (-bc, -bcname) and of a tlo (-maxh, -col); -maxh limits h on
  // the surface, as on the surface's solid (edges::SizeRules::from).
  void sheet(const TloDecl& t, int solid) {
    auto it = names_.find(t.surface);
    if (it == names_.end()) fail(t.surface_loc, undefined(t.surface));
    const std::vector<int> ss = g_.surfaces_of(g_.solids[it->second].node);
    if (ss.size() != 1)
      fail(t.surface_loc, "'" + t.surface + "' has " + std::to_string(ss.size()) +
                              " surfaces: the surface of a surface tlo (tlo SOLID SURFACE) is a solid of one surface, "
                              "e.g. 'solid " + t.surface + " = plane (...);'");
    if (t.flags.material) fail(t.loc, "-material is a flag of a volume tlo, not of surface tlo '" + t.name + "'");
    if (t.flags.factor || t.flags.levels)
      fail(t.loc, "-factor and -levels are flags of a singular statement, not of tlo '" + t.name + "'");
    for (const SheetObject& o : g_.sheets)
      if (o.surface == ss[0])
        fail(t.surface_loc, "surface tlo on the surface of '" + t.surface + "' again (first at " +
                                std::to_string(o.loc.line) + ":" + std::to_string(o.loc.col) +
                                "): one surface tlo per surface");
    SheetObject o;
    o.name = t.name;
    o.surface_name = t.surface;
    o.solid = solid;
    o.region = g_.solids[solid].node;
    o.surface = ss[0];
    o.flags = t.flags;
    o.loc = t.loc;
    o.surface_loc = t.surface_loc;
    Box box;
    if (!solid_bounding_box(g_, o.region, &box, g_.bounding_box ? &*g_.bounding_box : nullptr))
      fail(t.loc, "surface tlo '" + t.name + "': solid '" + t.name +
                      "' is unbounded (not contained in a finite box" +
                      (g_.bounding_box ? std::string(" within the boundingbox)") : std::string(")")));
    g_.sheets.push_back(std::move(o));
    sheet_boxes_.push_back(box);
  }

  // After all tlos: the solids of the sheets' special points (SheetObject):
  // region and f < 0 (its edges are the sheet's free boundary), and that
  // and each volume tlo whose box meets it (where the sheet's curves meet
  // the tlo's faces).
  void sheet_point_objects() {
    for (size_t k = 0; k < g_.sheets.size(); ++k) {
      const SheetObject& o = g_.sheets[k];
      const Box& box = sheet_boxes_[k];
      TopLevelObject p;
      p.name = o.name;
      p.solid = o.solid;
      p.loc = o.loc;
      p.bbox = box;
      p.node = g_.add_node(Node::op(Node::Kind::And, o.region, g_.add_node(Node::primitive(o.surface, false))));
      const int half = p.node;
      g_.sheet_points.push_back(p);
      for (const TopLevelObject& t : g_.tlos) {
        const Vec3 lo = box.lo.cwiseMax(t.bbox.lo), hi = box.hi.cwiseMin(t.bbox.hi);
        if (!(lo.array() <= hi.array()).all()) continue;
        p.node = g_.add_node(Node::op(Node::Kind::And, half, t.node));
        p.bbox = Box(lo, hi);
        g_.sheet_points.push_back(p);
      }
    }
  }

  std::vector<Box> sheet_boxes_;  // per sheet: its solid's box

  [[noreturn]] void fail(SourceLoc loc, const std::string& msg) const {
    throw ParseError(format_error(file_, loc, msg));
  }

  // "undefined solid 'x'", with the closest defined solid (a typo) or
  // else the closest primitive (written without its arguments).
  std::string undefined(const std::string& name) const {
    std::vector<std::string> defined;
    for (const auto& [n, i] : names_) defined.push_back(n);
    std::string c = closest_word(name, defined);
    if (c.empty()) c = closest_word(name, words_of(Word::Role::Solid));
    return "undefined solid '" + name + "'" + (c.empty() ? "" : "; did you mean '" + c + "'?");
  }

  int expr(int i) {
    const Expr& e = ast_.exprs[i];
    switch (e.kind) {
      case Expr::Kind::Ref: {
        auto it = names_.find(e.name);
        if (it == names_.end()) fail(e.loc, undefined(e.name));
        if (motion_.identity) return g_.solids[it->second].node;
        return moved_solid(it->second);
      }
      case Expr::Kind::Transform:
        return transform(e);
      case Expr::Kind::And:
      case Expr::Kind::Or: {
        int a = expr(e.a), b = expr(e.b);
        return g_.add_node(Node::op(e.kind == Expr::Kind::And ? Node::Kind::And : Node::Kind::Or, a, b));
      }
      case Expr::Kind::Not:
        return g_.add_node(Node::op(Node::Kind::Not, expr(e.a)));
      case Expr::Kind::Primitive:
        return primitive(e);
    }
    return -1;
  }

  // The one surface of a named solid (identify names solids made of one
  // surface, as Netgen's manual does: solid p1 = plane (...);).
  int single_surface(const std::string& name, SourceLoc loc, const char* what) const {
    auto it = names_.find(name);
    if (it == names_.end()) fail(loc, undefined(name));
    const std::vector<int> ss = g_.surfaces_of(g_.solids[it->second].node);
    if (ss.size() != 1)
      fail(loc, std::string(what) + ": solid '" + name + "' must be a single surface (it has " +
                    std::to_string(ss.size()) + ")");
    return ss[0];
  }

  static bool is_plane(const Surface& s) {
    if (!s.is_quadric()) return false;
    const std::array<double, 10> q = s.quadric();
    for (int k = 0; k < 6; ++k)
      if (q[k] != 0) return false;
    return true;
  }

  // identify closeedges F S1 S2 (Netgen's CloseEdgesIdentification takes
  // the facet first, then the two surfaces): any surfaces, each a solid of
  // one; the edges F-S1 and F-S2 are matched in the surface stage.
  void close_edges(const IdentifyDecl& d) {
    const char* what = "identify closeedges";
    Identification id;
    id.kind = Identification::Kind::CloseEdges;
    id.facet = single_surface(d.s1, d.s1_loc, what);
    id.s1 = single_surface(d.s2, d.s2_loc, what);
    id.s2 = single_surface(d.s3, d.s3_loc, what);
    id.name1 = d.s2;
    id.name2 = d.s3;
    id.flags = d.flags;
    id.loc = d.loc;
    if (id.s1 == id.s2 || id.facet == id.s1 || id.facet == id.s2)
      fail(d.loc, std::string(what) + ": '" + d.s1 + "', '" + d.s2 + "' and '" + d.s3 +
                      "' must be three different surfaces");
    for (const Identification& o : g_.identifications)
      for (int s : {id.s1, id.s2})
        if (s == o.s1 || s == o.s2)
          fail(d.loc, std::string(what) + ": a surface of '" + d.s2 + "' or '" + d.s3 +
                          "' is already identified (at " + std::to_string(o.loc.line) + ":" +
                          std::to_string(o.loc.col) + "); each surface in one identification only");
    g_.identifications.push_back(std::move(id));
  }

  void identification(const IdentifyDecl& d) {
    if (d.kind == IdentifyDecl::Kind::CloseEdges) return close_edges(d);
    const bool periodic = d.kind == IdentifyDecl::Kind::Periodic;
    const char* what = periodic ? "identify periodic" : "identify closesurfaces";
    Identification id;
    id.kind = periodic ? Identification::Kind::Periodic : Identification::Kind::CloseSurfaces;
    id.s1 = single_surface(d.s1, d.s1_loc, what);
    id.s2 = single_surface(d.s2, d.s2_loc, what);
    id.name1 = d.s1;
    id.name2 = d.s2;
    id.flags = d.flags;
    id.loc = d.loc;
    if (id.s1 == id.s2) fail(d.s2_loc, std::string(what) + ": '" + d.s1 + "' and '" + d.s2 + "' are the same surface");
    for (const Identification& o : g_.identifications)
      for (int s : {id.s1, id.s2})
        if (s == o.s1 || s == o.s2)
          fail(d.loc, std::string(what) + ": a surface of '" + d.s1 + "' or '" + d.s2 +
                          "' is already identified (at " + std::to_string(o.loc.line) + ":" +
                          std::to_string(o.loc.col) + "); each surface in one identification only");
    const RoundQuadric ka = classify_quadric(g_.surface(id.s1)), kb = classify_quadric(g_.surface(id.s2));
    if (!periodic && (ka.kind != RoundQuadric::Kind::Plane || kb.kind != RoundQuadric::Kind::Plane)) {
      round_close_surfaces(d, ka, kb, id);
    } else {
      // Both kinds: two parallel planes (closesurfaces: their distance is
      // the gap the size field resolves).
      const Surface& a = g_.surface(id.s1);
      const Surface& b = g_.surface(id.s2);
      const std::string only = periodic ? "" : " (only two parallel planes are supported yet)";
      if (!is_plane(a)) fail(d.s1_loc, std::string(what) + ": '" + d.s1 + "' must be a plane" + only);
      if (!is_plane(b)) fail(d.s2_loc, std::string(what) + ": '" + d.s2 + "' must be a plane" + only);
      // Netgen maps x on s1 to its orthogonal projection onto s2: a
      // translation when the planes are parallel (the only case we read).
      const Vec3 na = a.gradient(Vec3::Zero()).normalized(), nb = b.gradient(Vec3::Zero()).normalized();
      if (na.cross(nb).norm() > 1e-12)
        fail(d.loc, std::string(what) + ": the planes '" + d.s1 + "' and '" + d.s2 + "' are not parallel" +
                        (periodic ? " (only a translation is supported)" : only));
      const Vec3 x0 = -a.value(Vec3::Zero()) * na / a.gradient(Vec3::Zero()).norm();
      id.shift = -b.value(x0) * nb / b.gradient(x0).norm();
      if (!(id.shift.norm() > 0)) fail(d.loc, std::string(what) + ": the planes coincide");
    }
    if (!periodic) {
      id.reflevels = d.flags.reflevels.value_or(0);
      if (d.flags.tlo_name) {
        for (size_t k = 0; k < g_.tlos.size(); ++k)
          if (g_.tlos[k].name == *d.flags.tlo_name) id.tlo = static_cast<int>(k);
        if (id.tlo < 0)
          fail(d.flags.tlo_loc, "identify closesurfaces: -tlo='" + *d.flags.tlo_name + "' is not a tlo");
      } else if (d.flags.tlo) {
        if (*d.flags.tlo > static_cast<int>(g_.tlos.size()))
          fail(d.flags.tlo_loc, "identify closesurfaces: -tlo=" + std::to_string(*d.flags.tlo) +
                                    " names no tlo (the file has " + std::to_string(g_.tlos.size()) + ")");
        id.tlo = *d.flags.tlo - 1;
      }
      if (d.flags.direction && id.map != Identification::Map::Shift)
        fail(d.flags.direction_loc, "identify closesurfaces: -direction is not supported between curved "
                                    "surfaces (the prisms stand on S1's normal lines)");
      if (d.flags.direction) {
        // Netgen's prisms stand on S1 along the direction; ours along the
        // planes' normal (the shift), so another direction is refused.
        const Vec3 dir((*d.flags.direction)[0], (*d.flags.direction)[1], (*d.flags.direction)[2]);
        if (!(dir.norm() > 0) || dir.normalized().cross(id.shift.normalized()).norm() > 1e-9)
          fail(d.flags.direction_loc, "identify closesurfaces: -direction must be along the planes' normal "
                                      "(prisms oblique to the planes are not supported)");
      }
    }
    g_.identifications.push_back(std::move(id));
  }

  // identify closesurfaces between two coaxial cylinders, two concentric
  // spheres, two coaxial cones of one half-angle (offset surfaces of each
  // other) or two tori of one core circle: x on S1 goes to the point of S2
  // on S1's normal through x, which is S2's normal there too (the layer has
  // one thickness; csg::Identification::image); between two ellipsoids
  // (one may be a sphere) along S1's normal. Anything else (a plane with a
  // sphere, off-centre spheres, an ellipsoid with a cone) is refused.
  void round_close_surfaces(const IdentifyDecl& d, const RoundQuadric& a, const RoundQuadric& b,
                            Identification& id) {
    using K = RoundQuadric::Kind;
    const std::string what = "identify closesurfaces: ";
    const std::string supported =
        " (supported: two parallel planes, two coaxial cylinders, two concentric spheres, two coaxial cones of one "
        "half-angle, two tori of one centre, axis and major radius, two ellipsoids)";
    if ((a.kind == K::Ellipsoid && (b.kind == K::Ellipsoid || b.kind == K::Sphere)) ||
        (b.kind == K::Ellipsoid && a.kind == K::Sphere)) {
      // Two ellipsoids (one a sphere, perhaps): no common normals; x goes
      // along S1's normal to S2 (Identification::Map::Quadric).
      id.map = Identification::Map::Quadric;
      id.q1 = g_.surface(id.s1).quadric();
      id.q2 = g_.surface(id.s2).quadric();
      return;
    }
    if (a.kind == K::Other) fail(d.s1_loc, what + "'" + d.s1 + "' is " + describe_kind(a.kind) + supported);
    if (b.kind == K::Other) fail(d.s2_loc, what + "'" + d.s2 + "' is " + describe_kind(b.kind) + supported);
    if (a.kind != b.kind)
      fail(d.s2_loc, what + "'" + d.s2 + "' is " + describe_kind(b.kind) + " and '" + d.s1 + "' " +
                         describe_kind(a.kind) + supported);
    const double r = std::max({a.radius, b.radius, a.major, b.major, (a.centre - b.centre).norm()});
    const double tol = 1e-9 * std::max(r, 1e-300);
    const bool parallel = a.axis.cross(b.axis).norm() <= 1e-9;
    const Vec3 off = b.centre - a.centre;
    const bool on_axis = (off - off.dot(a.axis) * a.axis).norm() <= tol;
    switch (a.kind) {
      case K::Sphere:
        if ((a.centre - b.centre).norm() > tol)
          fail(d.loc, what + "the spheres '" + d.s1 + "' and '" + d.s2 + "' are not concentric (only concentric "
                             "spheres are supported)");
        break;
      case K::Cylinder:
        if (!parallel || !on_axis)
          fail(d.loc, what + "the cylinders '" + d.s1 + "' and '" + d.s2 + "' are not coaxial (only cylinders on "
                             "one axis are supported)");
        break;
      case K::Cone:
        if (!parallel || !on_axis)
          fail(d.loc, what + "the cones '" + d.s1 + "' and '" + d.s2 + "' are not coaxial (only cones on one "
                             "axis are supported)");
        if (std::abs(a.half_angle - b.half_angle) > 1e-9)
          fail(d.loc, what + "the cones '" + d.s1 + "' and '" + d.s2 + "' have different half-angles (" +
                         std::to_string(a.half_angle * 180 / M_PI) + " and " +
                         std::to_string(b.half_angle * 180 / M_PI) +
                         " degrees; only cones of one half-angle, a layer of one thickness, are supported)");
        if (std::abs(off.dot(a.axis)) <= tol)
          fail(d.loc, what + "'" + d.s1 + "' and '" + d.s2 + "' are the same cone");
        break;
      case K::Torus:
        if (!parallel || (a.centre - b.centre).norm() > tol || std::abs(a.major - b.major) > tol)
          fail(d.loc, what + "the tori '" + d.s1 + "' and '" + d.s2 + "' do not share their core circle (only "
                             "tori of one centre, axis and major radius are supported)");
        break;
      default:
        fail(d.loc, what + "'" + d.s1 + "' and '" + d.s2 + "' are both " + describe_kind(a.kind) + supported);
    }
    if (a.kind != K::Cone && std::abs(a.radius - b.radius) <= tol)
      fail(d.loc, what + "'" + d.s1 + "' and '" + d.s2 + "' are the same " +
                      (a.kind == K::Sphere ? "sphere" : a.kind == K::Cylinder ? "cylinder" : "torus"));
    id.map = a.kind == K::Sphere     ? Identification::Map::Sphere
             : a.kind == K::Cylinder ? Identification::Map::Cylinder
             : a.kind == K::Cone     ? Identification::Map::Cone
                                     : Identification::Map::Torus;
    id.centre = a.centre;
    id.axis = a.axis;
    id.radius1 = a.radius;
    id.radius2 = b.radius;
    id.major = a.major;
    id.half_angle = a.half_angle;
    id.offset = off.dot(a.axis);
  }

  // A point inside a tlo (at least 1e-6 of its box's diameter from its
  // surfaces) is inserted into the tet mesh; one on a face, edge or
  // interface (tlo -1) becomes a vertex of the surface mesh and, on an
  // edge, of the edge mesh (surface/edge_sizes.h, surface/user_points.h).
  void user_point(const PointDecl& d) {
    const Vec3 p(d.p[0], d.p[1], d.p[2]);
    char at[128];
    std::snprintf(at, sizeof at, "point (%g, %g, %g)", p[0], p[1], p[2]);
    bool boundary = false;
    for (size_t t = 0; t < g_.tlos.size(); ++t) {
      const TopLevelObject& tlo = g_.tlos[t];
      if (g_.inside(tlo.node, p) == Tri::No) continue;
      // Inside if the tree localized to a small box around p is certainly
      // full (section 3.1.1); surfaces near p but off the tlo's boundary
      // (a plane cut away by another part) do not count.
      const double eps = 1e-6 * (tlo.bbox.diameter() + 1e-300);
      if (!localize(g_, g_.nodes, tlo.node, Box::around(p, eps)).full()) {
        boundary = true;
        continue;
      }
      g_.points.push_back({p, static_cast<int>(t), d.loc});
      return;
    }
    if (boundary) {
      g_.points.push_back({p, -1, d.loc});
      return;
    }
    fail(d.loc, std::string(at) + " lies outside every tlo");
  }

  // singular edge|face|point: its solids' surfaces; a face with two names
  // is Netgen 6.2's "singular face TLO SOLID".
  void singular(const SingularDecl& d) {
    SingularEntity s;
    s.kind = d.kind == "edge" ? SingularEntity::Kind::Edge
             : d.kind == "face" ? SingularEntity::Kind::Face : SingularEntity::Kind::Point;
    std::vector<const SingularItem*> names;
    for (const SingularItem& it : d.items)
      if (!it.name.empty()) names.push_back(&it);
    if (names.size() == 2 && s.kind == SingularEntity::Kind::Face) {
      for (size_t k = 0; k < g_.tlos.size() && !s.domain; ++k)
        if (g_.tlos[k].name == names[0]->name) s.domain = static_cast<int>(k) + 1;
      if (!s.domain) fail(names[0]->loc, "'" + names[0]->name + "' is not a tlo (singular face TLO SOLID)");
      names.erase(names.begin());
    }
    for (const SingularItem* n : names) {
      auto it = names_.find(n->name);
      if (it == names_.end()) fail(n->loc, undefined(n->name));
      s.surfaces.push_back(g_.surfaces_of(g_.solids[it->second].node));
    }
    // -tlo=N: only the parts of the entity on the boundary of the N-th tlo
    // (for a face the same as the TLO SOLID form).
    std::optional<int> tlo_n = d.flags.tlo;  // -tlo=N, or the number of -tlo=NAME
    if (d.flags.tlo_name) {
      for (size_t k = 0; k < g_.tlos.size(); ++k)
        if (g_.tlos[k].name == *d.flags.tlo_name) tlo_n = static_cast<int>(k) + 1;
      if (!tlo_n) fail(d.flags.tlo_loc, "singular " + d.kind + ": -tlo='" + *d.flags.tlo_name + "' is not a tlo");
    }
    if (tlo_n) {
      if (*tlo_n > static_cast<int>(g_.tlos.size()))
        fail(d.loc, "singular " + d.kind + ": -tlo=" + std::to_string(*tlo_n) + " names no tlo (the file has " +
                        std::to_string(g_.tlos.size()) + ")");
      if (s.domain && s.domain != *tlo_n)
        fail(d.loc, "singular face: the tlo is given twice, as '" + g_.tlos[size_t(s.domain) - 1].name +
                        "' and as -tlo=" + std::to_string(*tlo_n));
      s.domain = *tlo_n;
    }
    if (d.flags.factor) s.factor = *d.flags.factor;
    if (d.flags.levels) s.levels = *d.flags.levels;
    s.maxh = d.flags.maxh;
    s.loc = d.loc;
    g_.singulars.push_back(std::move(s));
  }

  // A named solid under the current motion: built again from its
  // expression (once per solid and motion), its -bc given to the copies'
  // surfaces that have none, as to its own.
  int moved_solid(int solid) {
    const auto key = std::make_pair(solid, motion_.key());
    auto it = moved_.find(key);
    if (it != moved_.end()) return it->second;
    const int node = expr(ast_.solids[solid].expr);
    if (const auto& bc = ast_.solids[solid].flags.bc)
      for (int s : g_.surfaces_of(node))
        if (g_.surface_bc[s] < 0) g_.surface_bc[s] = *bc;
    moved_.emplace(key, node);
    return node;
  }

  // translate, rotate: the solid under one more motion; multitranslate
  // (v; n; s): s + k v for k = 0..n, united; multirotate (c; angles; n; s):
  // R^k s for k = 0..n-1, R the rotation of rotate (c; angles; s). These
  // copy counts are Netgen 6.2's (measured).
  int transform(const Expr& e) {
    auto v = [&](int k) { return Vec3(e.args[k][0], e.args[k][1], e.args[k][2]); };
    const Motion outer = motion_;
    std::vector<Motion> copies;
    if (e.name == "translate") {
      copies.push_back(Motion::translation(v(0)));
    } else if (e.name == "rotate") {
      copies.push_back(Motion::rotation(v(0), e.args[1][0], e.args[1][1], e.args[1][2]));
    } else if (e.name == "multitranslate") {
      const int n = static_cast<int>(e.args[1][0]);
      for (int k = 0; k <= n; ++k) copies.push_back(k ? Motion::translation(k * v(0)) : Motion());
    } else {
      const int n = static_cast<int>(e.args[2][0]);
      if (n < 1) fail(e.loc, "multirotate: the number of copies n must be at least 1");
      const Motion r = Motion::rotation(v(0), e.args[1][0], e.args[1][1], e.args[1][2]);
      Motion m;
      for (int k = 0; k < n; ++k, m = r.after(m)) copies.push_back(m);
    }
    std::vector<int> nodes;
    const size_t before = g_.nodes.size();
    for (const Motion& m : copies) {
      motion_ = outer.after(m);
      nodes.push_back(expr(e.a));
      // Copies of copies multiply: a bound on what a file may ask for,
      // refused early when the first copy's size shows it will be passed.
      const size_t first = g_.nodes.size() - before;
      if (g_.nodes.size() > kMaxNodes || (nodes.size() == 1 && first * copies.size() > kMaxNodes))
        fail(e.loc, e.name + ": the copies make more than " + std::to_string(kMaxNodes) + " solid nodes");
    }
    motion_ = outer;
    // United pairwise, so the tree grows by log2 of the copies, not by
    // their number (the walks over it are recursive; see Driver::kMaxDepth).
    while (nodes.size() > 1) {
      std::vector<int> next;
      for (size_t k = 0; k + 1 < nodes.size(); k += 2)
        next.push_back(g_.add_node(Node::op(Node::Kind::Or, nodes[k], nodes[k + 1])));
      if (nodes.size() % 2) next.push_back(nodes.back());
      nodes.swap(next);
    }
    return nodes[0];
  }

  // The groups of a primitive under the current motion.
  std::vector<std::vector<double>> moved_args(const std::vector<std::vector<double>>& args,
                                              const char* roles) const {
    std::vector<std::vector<double>> out = args;
    for (size_t k = 0; k < args.size(); ++k) {
      if (roles[k] == 'S') continue;
      const Vec3 x(args[k][0], args[k][1], args[k][2]);
      const Vec3 y = roles[k] == 'P' ? motion_.point(x) : motion_.vector(x);
      out[k] = {y[0], y[1], y[2]};
    }
    return out;
  }

  int leaf(std::unique_ptr<Surface> s) {
    bool flipped = false;
    int idx = g_.add_surface(std::move(s), &flipped);
    return g_.add_node(Node::primitive(idx, flipped));
  }

  // polyhedron (p1; ...;; t1; ...): corners (under the current motion) and
  // 1-based triangles; the solid as its half-space formula (csg/polyhedron.h).
  int polyhedron(const Expr& e) {
    size_t split = 0;
    while (split < e.args.size() && !e.args[split].empty()) ++split;
    const char* form = "polyhedron: expected (x1, y1, z1; x2, y2, z2; ...;; i1, j1, k1; i2, j2, k2; ...)";
    if (split == e.args.size() || split < 4 || e.args.size() - split - 1 < 4) fail(e.loc, form);
    std::vector<Vec3> pts;
    for (size_t k = 0; k < split; ++k) {
      if (e.args[k].size() != 3) fail(e.loc, form);
      Vec3 x(e.args[k][0], e.args[k][1], e.args[k][2]);
      if (!motion_.identity) x = motion_.point(x);
      g_.note_scale(x.cwiseAbs().maxCoeff());
      pts.push_back(x);
    }
    std::vector<std::array<int, 3>> tris;
    for (size_t k = split + 1; k < e.args.size(); ++k) {
      if (e.args[k].size() != 3) fail(e.loc, form);
      std::array<int, 3> t{};
      for (int j = 0; j < 3; ++j) {
        const double v = e.args[k][size_t(j)];
        if (v != std::floor(v) || v < 1 || v > static_cast<double>(pts.size()))
          fail(e.loc, "polyhedron: triangle " + std::to_string(k - split) +
                          " names a point that does not exist (points are numbered from 1 to " +
                          std::to_string(pts.size()) + ")");
        t[size_t(j)] = static_cast<int>(v) - 1;
      }
      tris.push_back(t);
    }
    // Its formula is as deep as twice its planes: within the walks' depth.
    if (tris.size() > 20000) fail(e.loc, "polyhedron: more than 20000 triangles");
    const PolyhedronSolid ps = make_polyhedron(pts, tris);
    if (ps.planes.size() > 400) fail(e.loc, "polyhedron: more than 400 face planes are not supported");
    if (!ps.error.empty()) fail(e.loc, "polyhedron: " + ps.error);
    std::vector<int> behind(ps.planes.size(), -1);
    std::function<int(int)> node = [&](int i) -> int {
      const PolyFormula::Item& it = ps.formula.items[size_t(i)];
      using K = PolyFormula::Item::Kind;
      if (it.kind == K::Behind || it.kind == K::Front) {
        int& b = behind[size_t(it.plane)];
        if (b < 0) b = leaf(make_plane(ps.planes[size_t(it.plane)].p, ps.planes[size_t(it.plane)].n));
        return it.kind == K::Behind ? b : g_.add_node(Node::op(Node::Kind::Not, b));
      }
      const int a = node(it.a), c = node(it.b);
      return g_.add_node(Node::op(it.kind == K::And ? Node::Kind::And : Node::Kind::Or, a, c));
    };
    return node(ps.formula.root);
  }

  // brick (p1; p2; p3; p4): the parallelepiped of corner p1 and its three
  // neighbours, p1 + a u + b v + c w for a, b, c in [0, 1] (u = p2 - p1,
  // v = p3 - p1, w = p4 - p1), as six planes. Either handedness of (u, v, w)
  // gives it: each plane's normal is turned away from the opposite face.
  // (Netgen's orthobrick, a brick of its corners, meshes nothing when they
  // come in a left-handed order, measured on Netgen 6.2, whose parser does
  // not read brick.) The points are already moved.
  int brick(const Expr& e) {
    const Vec3 p1(e.args[0][0], e.args[0][1], e.args[0][2]);
    Vec3 d[3];
    for (int k = 0; k < 3; ++k)
      d[k] = Vec3(e.args[size_t(k) + 1][0], e.args[size_t(k) + 1][1], e.args[size_t(k) + 1][2]) - p1;
    const double vol = d[0].dot(d[1].cross(d[2]));
    const double scale = d[0].norm() * d[1].norm() * d[2].norm();
    if (!(std::abs(vol) > 1e-12 * scale))
      fail(e.loc, "brick: p1, p2, p3 and p4 lie in one plane (the brick has no volume)");
    int node = -1;
    for (int k = 0; k < 3; ++k) {
      // The face spanned by the other two directions, through p1 and
      // through p1 + d[k]; its normal points away from d[k] at p1.
      Vec3 nrm = d[(k + 1) % 3].cross(d[(k + 2) % 3]);
      if (nrm.dot(d[k]) > 0) nrm = -nrm;
      for (int side = 0; side < 2; ++side) {
        const int p = leaf(make_plane(side ? Vec3(p1 + d[k]) : p1, side ? Vec3(-nrm) : nrm));
        node = node < 0 ? p : g_.add_node(Node::op(Node::Kind::And, node, p));
      }
    }
    return node;
  }

  int primitive(const Expr& e0) {
    if (e0.name == "polyhedron") return polyhedron(e0);
    // ellipticcone (a; vl, vs; h, r), as Netgen's manual writes it, is
    // read as Netgen 6.2's (a; vl; vs; h; r).
    Expr reshaped;
    const bool manual_form = e0.name == "ellipticcone" && e0.args.size() == 3 &&
                             e0.args[1].size() == 6 && e0.args[2].size() == 2;
    if (manual_form) {
      reshaped = e0;
      const auto& g = e0.args;
      reshaped.args = {g[0], {g[1][0], g[1][1], g[1][2]}, {g[1][3], g[1][4], g[1][5]}, {g[2][0]}, {g[2][1]}};
    }
    const Expr& e1 = manual_form ? reshaped : e0;
    const Signature& sig = signatures().at(e1.name);
    bool ok = e1.args.size() == sig.groups.size();
    for (size_t k = 0; ok && k < e1.args.size(); ++k) ok = (int)e1.args[k].size() == sig.groups[k];
    if (!ok) {
      std::string got;
      for (size_t k = 0; k < e1.args.size(); ++k)
        got += (k ? "; " : "") + std::to_string(e1.args[k].size());
      fail(e1.loc, "wrong number of arguments for " + e1.name + ": expected " + sig.text +
                       ", got " + got);
    }
    // Under a motion, the moved primitive (orthobrick: its planes below).
    Expr moved;
    const bool move = !motion_.identity && e1.name != "orthobrick";
    if (move) {
      moved = e1;
      moved.args = moved_args(e1.args, sig.roles);
    }
    const Expr& e = move ? moved : e1;
    auto v = [&](int k) { return Vec3(e.args[k][0], e.args[k][1], e.args[k][2]); };
    auto s = [&](int k) { return e.args[k][0]; };
    for (const auto& grp : e.args)
      for (double x : grp) g_.note_scale(std::abs(x));
    const std::string& n = e.name;
    auto positive = [&](double r, const std::string& what) {
      if (!(r > 0)) fail(e.loc, n + ": " + what + " must be positive (zero radius)");
    };
    // A feature length (radius, extent, axis) that double precision cannot
    // resolve: below 1e-12 of the primitive's largest coordinate (sphere(1e300,
    // 0, 0; 1) is lost to rounding) or below 1e-100 (its square, in the
    // quadric, underflows). Such files failed later as "no point found on
    // the surface"; they are input errors.
    double mag = 0;
    for (const auto& grp : e.args)
      for (double x : grp) mag = std::max(mag, std::abs(x));
    auto resolvable = [&](double len, const std::string& what) {
      char buf[160];
      if (len < 1e-100) {
        std::snprintf(buf, sizeof buf, ": %s %.3g is too small (below 1e-100)", what.c_str(), len);
        fail(e.loc, n + buf);
      }
      if (len < 1e-12 * mag) {
        std::snprintf(buf, sizeof buf, ": %s %.3g is below the precision of its coordinates (up to %.3g)",
                      what.c_str(), len, mag);
        fail(e.loc, n + buf);
      }
    };
    if (n == "plane" || n == "plain") {
      if (v(1).norm() == 0) fail(e.loc, n + ": zero normal vector");
      return leaf(make_plane(v(0), v(1)));
    }
    if (n == "sphere") {
      positive(s(1), "radius");
      resolvable(s(1), "radius");
      return leaf(make_sphere(v(0), s(1)));
    }
    if (n == "cylinder") {
      if ((v(1) - v(0)).norm() == 0) fail(e.loc, "cylinder: the two axis points coincide");
      positive(s(2), "radius");
      resolvable(s(2), "radius");
      resolvable((v(1) - v(0)).norm(), "axis length");
      return leaf(make_cylinder(v(0), v(1), s(2)));
    }
    if (n == "cone") {
      if ((v(2) - v(0)).norm() == 0) fail(e.loc, "cone: the two axis points coincide");
      if (s(1) < 0 || s(3) < 0) fail(e.loc, "cone: radii must not be negative");
      if (s(1) == 0 && s(3) == 0) fail(e.loc, "cone: both radii are zero (zero radius)");
      resolvable(std::max(s(1), s(3)), "radius");
      resolvable((v(2) - v(0)).norm(), "axis length");
      return leaf(make_cone(v(0), s(1), v(2), s(3)));
    }
    if (n == "orthobrick") {
      Vec3 lo = v(0), hi = v(1);
      if (!(lo.array() < hi.array()).all())
        fail(e.loc, "orthobrick: needs x1 < x2, y1 < y2 and z1 < z2");
      resolvable((hi - lo).minCoeff(), "side");
      int node = -1;
      for (int k = 0; k < 3; ++k) {
        for (int side = 0; side < 2; ++side) {
          Vec3 nrm = (side ? 1.0 : -1.0) * Vec3::Unit(k);
          Vec3 at = side ? hi : lo;
          if (!motion_.identity) {
            at = motion_.point(at);
            nrm = motion_.vector(nrm);
            g_.note_scale(at.cwiseAbs().maxCoeff());
          }
          int p = leaf(make_plane(at, nrm));
          node = node < 0 ? p : g_.add_node(Node::op(Node::Kind::And, node, p));
        }
      }
      return node;
    }
    if (n == "brick") {
      for (int k = 1; k <= 3; ++k) resolvable((v(k) - v(0)).norm(), "side");
      return brick(e);
    }
    if (n == "ellipsoid" || n == "ellipticcylinder") {
      Mat3 V;
      bool ell = n == "ellipsoid";
      V << v(1), v(2), (ell ? v(3) : v(1).cross(v(2)));
      double scale = v(1).norm() * v(2).norm() * (ell ? v(3).norm() : v(1).norm() * v(2).norm());
      if (!(std::abs(V.determinant()) > 1e-12 * scale))
        fail(e.loc, n + ": the axis vectors are zero or linearly dependent");
      for (int k = 1; k <= (ell ? 3 : 2); ++k) resolvable(v(k).norm(), "axis");
      if (ell) return leaf(make_ellipsoid(v(0), v(1), v(2), v(3)));
      return leaf(make_elliptic_cylinder(v(0), v(1), v(2)));
    }
    if (n == "ellipticcone") {
      // Netgen takes vl as the longer axis and the cone's axis along
      // vl x vs: the order of vl and vs does not matter (measured on
      // Netgen 6.2: swapping them gives the same cone).
      Vec3 vl = v(1), vs = v(2);
      if (vs.norm() > vl.norm()) std::swap(vl, vs);
      if (!(vl.cross(vs).norm() > 1e-12 * vl.norm() * vs.norm()))
        fail(e.loc, "ellipticcone: the axis vectors are zero or parallel");
      resolvable(vs.norm(), "axis");
      if (!(s(3) > 0)) fail(e.loc, "ellipticcone: height h must be positive");
      if (!(s(4) >= 0)) fail(e.loc, "ellipticcone: ratio r must not be negative");
      resolvable(s(3), "height");
      return leaf(make_elliptic_cone(v(0), vl, vs, s(3), s(4)));
    }
    if (n == "torus") {
      if (v(1).norm() == 0) fail(e.loc, "torus: zero axis vector");
      positive(s(2), "major radius");
      positive(s(3), "minor radius");
      if (!(s(3) < s(2))) fail(e.loc, "torus: minor radius must be smaller than major radius");
      resolvable(s(3), "minor radius");
      return leaf(make_torus(v(0), v(1), s(2), s(3)));
    }
    if (n == "revolution") return revolution(e);
    if (n == "extrusion") return extrusion(e);
    fail(e.loc, "unknown primitive '" + n + "'");
  }

  void curve2d(const Curve2dDecl& d) {
    auto it = curves_.find(d.name);
    if (it != curves_.end()) {
      const SourceLoc f = it->second.second;
      fail(d.loc, "redefinition of curve2d '" + d.name + "' (first defined at " +
                      std::to_string(f.line) + ":" + std::to_string(f.col) + ")");
    }
    Curve2d c;
    const std::string err = make_curve2d(d.name, d.groups, &c);
    if (!err.empty()) fail(d.loc, "curve2d '" + d.name + "': " + err);
    for (const Vec2& p : c.points) g_.note_scale(p.cwiseAbs().maxCoeff());
    curves_.emplace(d.name, std::make_pair(std::move(c), d.loc));
  }

  // revolution (p1; p2; curve): one Revolution node, a surface per segment
  // (csg/revolution.h); p1, p2 already moved.
  int revolution(const Expr& e) {
    auto it = curves_.find(e.curve);
    if (it == curves_.end()) {
      std::vector<std::string> names;
      for (const auto& [name, c] : curves_) names.push_back(name);
      const std::string c = closest_word(e.curve, names);
      fail(e.curve_loc, "undefined curve2d '" + e.curve + "'" + (c.empty() ? "" : "; did you mean '" + c + "'?"));
    }
    const Vec3 p1(e.args[0][0], e.args[0][1], e.args[0][2]), p2(e.args[1][0], e.args[1][1], e.args[1][2]);
    if (!((p2 - p1).norm() > 1e-12 * std::max(p1.norm(), p2.norm())))
      fail(e.loc, "revolution: the two axis points coincide");
    const Curve2d& c = it->second.first;
    const std::string err = check_revolution_curve(c);
    if (!err.empty()) fail(e.curve_loc, "revolution: curve2d '" + c.name + "': " + err);
    Revolution r;
    r.p1 = p1;
    r.e = (p2 - p1).normalized();
    r.curve = c;
    const bool clockwise = signed_area(c) < 0;
    revolution_surfaces(&r, c, clockwise, c.name, [&](const std::string& why) {
      fail(e.curve_loc, "revolution: curve2d '" + c.name + "': " + why);
    });
    g_.revolutions.push_back(std::move(r));
    return g_.add_node(Node::revolution(static_cast<int>(g_.revolutions.size()) - 1));
  }

  static std::string chain_name(const std::vector<int>& chains, int id, const std::string& name) {
    std::string segs;
    for (size_t j = 0; j < chains.size(); ++j)
      if (chains[j] == id) segs += (segs.empty() ? "" : ", ") + std::to_string(j + 1);
    return "segments " + segs + " of curve2d '" + name + "'";
  }

  // A surface per segment of a revolution's or straight extrusion's
  // (slide's) curve, made by segment(k, what), but one per chain of
  // segments joined tangentially across different conics, marked
  // box_tested (csg/revolution_chain.h: two surfaces touching along the
  // joint's circle would leave the edge tracing no direction there).
  // `extra`: the surfaces the node adds after the curve's (a slide's caps).
  // A Path node's chains are swept along its path (make_chain_sweep_surface).
  template <class Segment, class Fail>
  void curve_surfaces(Revolution* r, const Curve2d& c, bool slide, bool clockwise, const std::string& name,
                      size_t extra, Segment&& segment, Fail&& on_error) {
    std::string why;
    const std::vector<int> chains = tangent_chains(c, slide, &why);
    if (!why.empty()) on_error(why);
    std::map<int, int> of_chain;
    for (size_t k = 0; k < c.segments.size(); ++k) {
      bool flipped = false;
      if (chains[k] >= 0) {
        auto it = of_chain.find(chains[k]);
        if (it == of_chain.end()) {
          const std::string what = chain_name(chains, chains[k], name);
          const int s = g_.add_surface(
              r->kind == Revolution::Kind::Path
                  ? make_chain_sweep_surface(r->path, c, chains, chains[k], clockwise, what)
                  : make_chain_surface(slide, r->p1, r->e, r->X, r->Y, c, chains, chains[k], clockwise, what),
              &flipped);
          it = of_chain.emplace(chains[k], s).first;
        }
        r->surface.push_back(it->second);
        r->box_tested.resize(c.segments.size() + extra, 0);
        r->box_tested[k] = 1;
        continue;
      }
      const std::string what = "segment " + std::to_string(k + 1) + " of curve2d '" + name + "'";
      r->surface.push_back(g_.add_surface(segment(k, what), &flipped));
    }
  }

  template <class Fail>
  void revolution_surfaces(Revolution* r, const Curve2d& c, bool clockwise, const std::string& name,
                           Fail&& on_error) {
    curve_surfaces(
        r, c, false, clockwise, name, 0,
        [&](size_t k, const std::string& what) {
          return make_revolution_surface(r->p1, r->e, c.segments[k], clockwise, what);
        },
        on_error);
  }

  void curve3d(const Curve3dDecl& d) {
    auto it = curves3d_.find(d.name);
    if (it != curves3d_.end()) {
      const SourceLoc f = it->second.second;
      fail(d.loc, "redefinition of curve3d '" + d.name + "' (first defined at " +
                      std::to_string(f.line) + ":" + std::to_string(f.col) + ")");
    }
    Curve3d c;
    const std::string err = make_curve3d(d.name, d.groups, &c);
    if (!err.empty()) fail(d.loc, "curve3d '" + d.name + "': " + err);
    for (const Vec3& p : c.points) g_.note_scale(p.cwiseAbs().maxCoeff());
    curves3d_.emplace(d.name, std::make_pair(std::move(c), d.loc));
  }

  // extrusion (path; profile; d) (csg/extrusion.h): the union of the
  // path's runs, a straight one a Slide node, arcs of one circle a
  // revolution about its axis (cut to the run's sector unless it is the
  // whole closed circle); d already moved, the path's points moved here.
  int extrusion(const Expr& e) {
    auto undefined = [&](const std::string& kind, const std::string& name, const SourceLoc& at,
                         std::vector<std::string> names) {
      const std::string c = closest_word(name, names);
      fail(at, "undefined " + kind + " '" + name + "'" + (c.empty() ? "" : "; did you mean '" + c + "'?"));
    };
    auto pit = curves3d_.find(e.path);
    if (pit == curves3d_.end()) {
      std::vector<std::string> names;
      for (const auto& [name, c] : curves3d_) names.push_back(name);
      undefined("curve3d", e.path, e.path_loc, names);
    }
    auto cit = curves_.find(e.curve);
    if (cit == curves_.end()) {
      std::vector<std::string> names;
      for (const auto& [name, c] : curves_) names.push_back(name);
      undefined("curve2d", e.curve, e.curve_loc, names);
    }
    const Curve2d& prof = cit->second.first;
    Curve3d path = pit->second.first;
    if (!motion_.identity) {
      for (Vec3& p : path.points) p = motion_.point(p);
      for (CurveSegment3& s : path.segments)
        for (Vec3& p : s.p) p = motion_.point(p);
    }
    const Vec3 d(e.args[0][0], e.args[0][1], e.args[0][2]);
    std::string err = check_closed_chain(prof);
    if (!err.empty()) fail(e.curve_loc, "extrusion: curve2d '" + prof.name + "': " + err);
    std::vector<ExtrusionPath> runs;
    SweepPath sweep;
    TwistPath twisted;
    err = classify_path(path, d, &runs, &sweep, &twisted);
    if (!err.empty()) fail(e.path_loc, "extrusion: curve3d '" + path.name + "': " + err);
    if (!sweep.pieces.empty()) return swept(std::move(sweep), prof, e.curve_loc);
    if (!twisted.pieces.empty()) return swept_twisted(std::move(twisted), prof, e.curve_loc);
    int solid = -1;
    for (const ExtrusionPath& p : runs) {
      const int piece = p.kind == ExtrusionPath::Kind::Straight ? slide(p, prof, e.curve_loc) : turn(p, prof, e.curve_loc);
      solid = solid < 0 ? piece : g_.add_node(Node::op(Node::Kind::Or, solid, piece));
    }
    return solid;
  }

  // A plane path of lines and arcs: one surface per profile segment (or
  // chain of segments joined tangentially) along the whole path
  // (csg/sweep.h). A convex profile is the intersection of its segments'
  // sweeps, a polygon its half planes' formula; any other profile (arcs
  // bulging inward, tangent joints) one Path node (csg/revolution.h), the
  // profile's point test in the path's coordinates.
  int swept(SweepPath path, const Curve2d& prof, const SourceLoc& at) {
    const std::string convex = convex_profile(prof);
    bool lines = true;
    for (const CurveSegment& s : prof.segments) lines = lines && s.line;
    std::string err = fit_profile(&path, prof);
    if (!err.empty()) fail(at, "extrusion: curve2d '" + prof.name + "': " + err);
    auto shared = std::make_shared<const SweepPath>(std::move(path));
    const SurfaceOf surf = [&](const Quadratic2& g, const std::string& what) {
      return make_sweep_surface(shared, g, what);
    };
    const int body = convex.empty() ? swept_convex(surf, prof)
                     : lines        ? swept_polygon(surf, prof, at)
                                    : path_node(shared, prof, at);
    if (shared->closed) return body;
    // An open path: cut by the normal planes at its ends (the tube lies
    // behind both: fit_profile).
    const int caps = g_.add_node(Node::op(Node::Kind::And, leaf(make_plane(shared->start, -shared->start_t)),
                                          leaf(make_plane(shared->end, shared->end_t))));
    return g_.add_node(Node::op(Node::Kind::And, body, caps));
  }

  // A path along which the profile twists (csg/sweep3d.h): the same
  // formulas over its surfaces, cut by the tube about the path within its
  // reach and, for an open path, by the normal planes at its ends.
  int swept_twisted(TwistPath path, const Curve2d& prof, const SourceLoc& at) {
    const std::string convex = convex_profile(prof);
    bool lines = true;
    for (const CurveSegment& s : prof.segments) lines = lines && s.line;
    std::string err = fit_twisted_profile(&path, prof);
    if (err.empty() && !convex.empty() && !lines) err = convex;
    if (!err.empty()) fail(at, "extrusion: curve2d '" + prof.name + "': " + err);
    auto shared = std::make_shared<const TwistPath>(std::move(path));
    const SurfaceOf surf = [&](const Quadratic2& g, const std::string& what) {
      return make_twist_surface(shared, g, what);
    };
    const int body = !convex.empty() ? swept_polygon(surf, prof, at) : swept_convex(surf, prof);
    const int solid = g_.add_node(Node::op(Node::Kind::And, body, leaf(make_twist_tube(shared))));
    if (shared->closed) return solid;
    // Each end's cap: behind its normal plane, or outside the ball about
    // the end (the path may pass behind the plane farther away; the
    // sphere meets the tube only behind the plane, inside the solid).
    auto cap = [&](const Vec3& at, const Vec3& n) {
      const int out = g_.add_node(Node::op(Node::Kind::Not, leaf(make_sphere(at, shared->cap_ball))));
      return g_.add_node(Node::op(Node::Kind::Or, leaf(make_plane(at, n)), out));
    };
    const int caps = g_.add_node(Node::op(Node::Kind::And, cap(shared->start, -shared->start_t),
                                          cap(shared->end, shared->end_t)));
    return g_.add_node(Node::op(Node::Kind::And, solid, caps));
  }

  // The surface g(u, v) = 0 of a region g < 0 of the profile's plane swept
  // along a path.
  using SurfaceOf = std::function<std::unique_ptr<Surface>(const Quadratic2&, const std::string&)>;

  // A convex profile: the intersection of its segments' sweeps.
  int swept_convex(const SurfaceOf& surf, const Curve2d& prof) {
    const bool clockwise = signed_area(prof) < 0;
    int solid = -1;
    for (size_t k = 0; k < prof.segments.size(); ++k) {
      const std::string what = "segment " + std::to_string(k + 1) + " of curve2d '" + prof.name + "'";
      Quadratic2 g = prof.segments[k].implicit();
      if (clockwise) g = g.scaled(-1);
      const int piece = leaf(surf(g, what));
      solid = solid < 0 ? piece : g_.add_node(Node::op(Node::Kind::And, solid, piece));
    }
    return solid;
  }

  // A polygon profile that is not convex: its half planes' formula
  // (csg/sweep.h, polygon_formula), each half plane swept along the path.
  int swept_polygon(const SurfaceOf& surf, const Curve2d& prof, const SourceLoc& at) {
    const PolygonFormula pf = polygon_formula(prof);
    if (!pf.error.empty()) fail(at, "extrusion: curve2d '" + prof.name + "': " + pf.error);
    std::vector<int> behind(pf.lines.size(), -1);
    // A node, or -2 for true and -3 for false (a cap's literals).
    constexpr int kTrue = -2, kFalse = -3;
    std::function<int(int)> node = [&](int i) -> int {
      const PolyFormula::Item& it = pf.formula.items[size_t(i)];
      using K = PolyFormula::Item::Kind;
      if (it.kind == K::Behind || it.kind == K::Front) {
        const int line = pf.line_of[size_t(it.plane)];
        if (line < 0) return it.kind == K::Behind ? kTrue : kFalse;
        int& b = behind[size_t(line)];
        if (b < 0)
          b = leaf(surf(pf.lines[size_t(line)], "line " + std::to_string(line + 1) + " of curve2d '" + prof.name + "'"));
        return it.kind == K::Behind ? b : g_.add_node(Node::op(Node::Kind::Not, b));
      }
      const bool conj = it.kind == K::And;
      const int a = node(it.a), c = node(it.b);
      const int absorb = conj ? kFalse : kTrue, neutral = conj ? kTrue : kFalse;
      if (a == absorb || c == absorb) return absorb;
      if (a == neutral) return c;
      if (c == neutral) return a;
      return g_.add_node(Node::op(conj ? Node::Kind::And : Node::Kind::Or, a, c));
    };
    const int root = node(pf.formula.root);
    if (root < 0) fail(at, "extrusion: curve2d '" + prof.name + "': the profile's formula is empty");
    return root;
  }

  // A profile along a plane path as one node (csg/revolution.h, Kind::
  // Path): its segments' sweeps, one per chain of tangent joints.
  int path_node(std::shared_ptr<const SweepPath> path, const Curve2d& prof, const SourceLoc& at) {
    Revolution r;
    r.kind = Revolution::Kind::Path;
    r.path = path;
    r.Y = path->Y;
    r.curve = prof;
    const bool clockwise = signed_area(prof) < 0;
    curve_surfaces(
        &r, prof, true, clockwise, prof.name, 0,
        [&](size_t k, const std::string& what) {
          return make_sweep_surface(path, prof.segments[k], clockwise, what);
        },
        [&](const std::string& why) { fail(at, "extrusion: curve2d '" + prof.name + "': " + why); });
    // Every part box-tested, not only the chains: a segment's control
    // polygon is a loose bound of where its sweep is (a notch's spans the
    // notch's depth), and where its surface is active off its zero set the
    // extremal system (3) with a cap plane has f3 = 0 along whole curves
    // (the notch's symmetry line: the bisection's boxes doubled per level).
    // The sweeps' distance bounds are sound: (u, v) is 1-Lipschitz.
    r.box_tested.assign(prof.segments.size(), 1);
    g_.revolutions.push_back(std::move(r));
    return g_.add_node(Node::revolution(static_cast<int>(g_.revolutions.size()) - 1));
  }

  // A straight run of an extrusion: one Slide node.
  int slide(const ExtrusionPath& p, const Curve2d& prof, const SourceLoc& at) {
    Revolution r;
    r.kind = Revolution::Kind::Slide;
    r.p1 = p.a;
    r.e = p.t;
    r.X = p.X;
    r.Y = p.Y;
    r.length = p.length;
    r.curve = prof;
    const bool clockwise = signed_area(prof) < 0;
    // Segments joined tangentially across different conics: one surface
    // per chain (csg/revolution_chain.h), as for a revolution.
    curve_surfaces(
        &r, prof, true, clockwise, prof.name, 2,
        [&](size_t k, const std::string& what) {
          return make_slide_surface(p.a, p.X, p.Y, prof.segments[k], clockwise, what);
        },
        [&](const std::string& why) { fail(at, "extrusion: curve2d '" + prof.name + "': " + why); });
    bool flipped = false;
    r.surface.push_back(g_.add_surface(make_plane(p.a, -p.t), &flipped));
    r.surface.push_back(g_.add_surface(make_plane(p.a + p.length * p.t, p.t), &flipped));
    g_.revolutions.push_back(std::move(r));
    return g_.add_node(Node::revolution(static_cast<int>(g_.revolutions.size()) - 1));
  }

  // A run of arcs of one circle: the profile turned about its axis, cut to
  // the run's sector unless it is the whole closed circle.
  int turn(const ExtrusionPath& p, const Curve2d& prof, const SourceLoc& at) {
    Curve2d turned;
    std::string err = profile_about_axis(prof, p, &turned);
    if (err.empty()) err = check_revolution_curve(turned);
    if (!err.empty()) fail(at, "extrusion: curve2d '" + prof.name + "': " + err);
    Revolution r;
    r.p1 = p.c;
    r.e = p.axis;
    r.curve = turned;
    const bool clockwise = signed_area(turned) < 0;
    revolution_surfaces(&r, turned, clockwise, prof.name, [&](const std::string& why) {
      fail(at, "extrusion: curve2d '" + prof.name + "': " + why);
    });
    g_.revolutions.push_back(std::move(r));
    const int ring = g_.add_node(Node::revolution(static_cast<int>(g_.revolutions.size()) - 1));
    if (p.closed) return ring;
    // The sector of the run: behind the half plane at its start (normal
    // n x a0 forward), before the one at its end; below 180 degrees both,
    // above either.
    const Vec3 a1 = Eigen::AngleAxisd(p.angle, p.n) * p.a0;
    const int h0 = leaf(make_plane(p.c, -p.n.cross(p.a0)));
    const int h1 = leaf(make_plane(p.c, p.n.cross(a1)));
    const int sector = g_.add_node(Node::op(p.angle <= M_PI ? Node::Kind::And : Node::Kind::Or, h0, h1));
    return g_.add_node(Node::op(Node::Kind::And, ring, sector));
  }

  static constexpr size_t kMaxNodes = 500000;

  const Ast& ast_;
  std::string file_;
  Geometry g_;
  std::map<std::string, int> names_;
  std::map<std::string, std::pair<Curve2d, SourceLoc>> curves_;  // curve2d by name
  std::map<std::string, std::pair<Curve3d, SourceLoc>> curves3d_;  // curve3d by name
  Motion motion_;  // applied to the primitives being built
  std::map<std::pair<int, std::array<double, 12>>, int> moved_;  // (solid, motion) -> node
};

}  // namespace

Geometry build_geometry(const Ast& ast, const std::string& file_name) {
  return Builder(ast, file_name).run();
}

Geometry parse_string(const std::string& text, const std::string& file_name) {
  Driver drv(file_name);
  drv.scan_and_parse(text);
  return build_geometry(drv.ast, file_name);
}

Geometry parse_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ParseError(path + ":1:1: error: cannot open file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parse_string(ss.str(), path);
}

}  // namespace mg::csg
