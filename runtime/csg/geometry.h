// Index-based CSG model (section 2.1): an array of boundary surfaces, an array
// of solid-tree nodes referring to surfaces and to other nodes by index, the
// named solids and the top-level objects (tlos, one domain each).
#pragma once

#include <array>
#include <cassert>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "csg/ast.h"
#include "csg/box.h"
#include "csg/revolution.h"
#include "csg/surface.h"
#include "csg/tri.h"

namespace mg::csg {

// A node of a solid tree. Primitive: the inside of surface (f < 0), or with
// flip its outside (f > 0) -- a surface used with both orientations (a plane
// given with opposite normals, "not sphere" vs "sphere") is stored once.
// Revolution: the solid Geometry::revolutions[surface] (csg/revolution.h),
// bounded by several surfaces; in a local model a and b are the offset and
// count of its active segments in LocalModel::active, else -1.
struct Node {
  enum class Kind : std::uint8_t { Primitive, And, Or, Not, Revolution };
  Kind kind = Kind::Primitive;
  bool flip = false;
  int surface = -1;
  int a = -1, b = -1;  // children (b unused for Not)

  static Node primitive(int s, bool flip) { return {Kind::Primitive, flip, s, -1, -1}; }
  static Node op(Kind k, int a, int b = -1) { return {k, false, -1, a, b}; }
  static Node revolution(int r, int a = -1, int b = -1) { return {Kind::Revolution, false, r, a, b}; }
};

struct NamedSolid {
  std::string name;
  int node = -1;
  Flags flags;
  SourceLoc loc;
};

// A point the mesh must have as a vertex (the `point` statement): strictly
// inside a tlo (the volume stage inserts it), or on a face, edge or
// interface (tlo -1: the surface stage makes it a vertex of its mesh).
struct UserPoint {
  Vec3 p = Vec3::Zero();
  int tlo = -1;  // index into Geometry::tlos of the tlo holding it; -1: on the boundary
  SourceLoc loc;
};

// A singular edge, face or point (Netgen's marks for hp-refinement): the
// mesh size is graded geometrically towards it (size3d/size_field3d.h).
// Edge: the edges between a surface of solids[0] and one of solids[1];
// point: the vertices on a surface of each of three solids; face: the faces
// on the surfaces of solids[0], bounding tlo `domain` if that is not 0.
struct SingularEntity {
  enum class Kind { Edge, Face, Point };
  Kind kind = Kind::Edge;
  std::vector<std::vector<int>> surfaces;  // per solid named: its surfaces
  int domain = 0;                          // -tlo=N or the face form's TLO: its domain number, else 0
  double factor = 0.5;                     // size ratio of neighbouring layers
  int levels = 3;                          // layers: the finest h is factor^levels h
  std::optional<double> maxh;              // the finest h, if given
  SourceLoc loc;
};

// identify periodic S1 S2 (Netgen's manual: the surface meshes of the two
// faces match node for node): s1 and s2 are parallel planes, and x on s1
// is x + shift on s2. identify closesurfaces S1 S2: two parallel planes,
// two coaxial cylinders, two concentric spheres, two coaxial cones of one
// half-angle, two tori of one core circle or two ellipsoids whose gap is a layer of
// prisms (surface/prism_layer.h): the same matched surface meshes (x on s1
// matched with image(x) on s2), and 2^reflevels prisms across the gap. identify
// closeedges F S1 S2: the edges of F with S1 and of F with S2 are close;
// the strip of F between them gets matching points and one layer of
// elements across (surface/close_edges.h); facet is F's surface then.
struct Identification {
  enum class Kind : std::uint8_t { Periodic, CloseSurfaces, CloseEdges };
  Kind kind = Kind::Periodic;
  int s1 = -1, s2 = -1;  // surface indices
  int facet = -1;        // CloseEdges: the surface of the strip
  Vec3 shift = Vec3::Zero();  // Periodic: the translation from s1 to s2
  std::string name1, name2;   // the solids' names, for messages
  Flags flags;
  SourceLoc loc;  // of the kind word
  int reflevels = 0;  // CloseSurfaces: 2^reflevels layers
  int tlo = -1;       // CloseSurfaces -tlo=: the only tlo that gets prisms (index), -1 any
  // CloseSurfaces between cylinders, spheres, cones or tori: x on s1 is
  // matched with the point of s2 on s1's normal through x (the nearest
  // point of s2 along it, Netgen's close-surface map). Cylinders and
  // spheres: the radial projection about the common axis or centre. Cones
  // (coaxial, one half-angle, the apexes `offset` apart along the axis):
  // the offset surfaces of each other, x moves by the gap along the normal
  // of its generator. Tori (one core circle): the radial projection about
  // the core circle's nearest point. Quadric (two ellipsoids, not
  // concentric spheres): the nearest root of s2's quadric q2 on the line
  // through x along the gradient of s1's q1 (closed form: the line meets a
  // quadric where a quadratic in the line's parameter vanishes); the lines
  // are not s2's normals, so the layer's thickness varies. Shift: x +
  // shift (planes).
  enum class Map : std::uint8_t { Shift, Sphere, Cylinder, Cone, Torus, Quadric };
  Map map = Map::Shift;
  // Sphere, Torus: the centre; Cylinder: a point of the axis; Cone: s1's apex.
  Vec3 centre = Vec3::Zero();
  Vec3 axis = Vec3::UnitZ();        // Cylinder, Cone, Torus: unit direction of the axis
  double radius1 = 0, radius2 = 0;  // Sphere, Cylinder: of s1 and s2; Torus: their minor radii
  double major = 0;                 // Torus: the core circle's radius
  double half_angle = 0;            // Cone: of both, radians
  double offset = 0;                // Cone: s2's apex is centre + offset axis
  std::array<double, 10> q1{}, q2{};  // Quadric: s1's and s2's coefficients (Surface::quadric)

  // The partner on s2 of x on s1 (exactly on s2 for the round maps, to
  // rounding, even when x is off s1 by rounding).
  Vec3 image(const Vec3& x) const {
    if (map == Map::Shift) return x + shift;
    if (map == Map::Quadric) {
      const Vec3 n = quadric_gradient(q1, x).normalized();
      return x + line_root(q2, x, n) * n;
    }
    if (map == Map::Cone) {
      // In x's meridian half-plane (z along the axis from s1's apex, rho
      // from the axis) s2's generator is the parallel of s1's through
      // (offset, 0); x moves along their normal n onto it.
      const Vec3 y = x - centre;
      const double z = y.dot(axis);
      const Vec3 e = (y - z * axis).normalized();
      const Vec3 n = cone_normal(z, e);
      return x + ((offset * axis - y).dot(n)) * n;
    }
    Vec3 y = x - centre;
    Vec3 along = Vec3::Zero();
    if (map == Map::Cylinder || map == Map::Torus) {
      along = y.dot(axis) * axis;
      y -= along;
    }
    if (map == Map::Torus) {
      const Vec3 k = centre + (major / y.norm()) * y;  // the core circle's point nearest x
      const Vec3 w = x - k;
      return k + (radius2 / w.norm()) * w;
    }
    return centre + along + (radius2 / y.norm()) * y;
  }
  // From s1 towards s2 along the line through x that image() follows (x
  // on s1, on s2 or between): the prisms' direction there.
  Vec3 direction(const Vec3& x) const {
    if (map == Map::Shift) return shift;
    if (map == Map::Quadric) {
      const Vec3 n = quadric_gradient(q1, x).normalized();
      return (line_root(q2, x, n) - line_root(q1, x, n)) * n;
    }
    Vec3 y = x - centre;
    if (map == Map::Cone) {
      const double z = y.dot(axis);
      const Vec3 n = cone_normal(z, (y - z * axis).normalized());
      return (offset * axis.dot(n)) * n;
    }
    if (map == Map::Cylinder || map == Map::Torus) y -= y.dot(axis) * axis;
    if (map == Map::Torus) {
      const Vec3 w = x - (centre + (major / y.norm()) * y);
      return ((radius2 - radius1) / w.norm()) * w;
    }
    return ((radius2 - radius1) / y.norm()) * y;
  }

  // Quadric: q's value and gradient at x (xx yy zz xy xz yz x y z 1).
  static double quadric_value(const std::array<double, 10>& q, const Vec3& x) {
    return q[0] * x.x() * x.x() + q[1] * x.y() * x.y() + q[2] * x.z() * x.z() + q[3] * x.x() * x.y() +
           q[4] * x.x() * x.z() + q[5] * x.y() * x.z() + q[6] * x.x() + q[7] * x.y() + q[8] * x.z() + q[9];
  }
  static Vec3 quadric_gradient(const std::array<double, 10>& q, const Vec3& x) {
    return Vec3(2 * q[0] * x.x() + q[3] * x.y() + q[4] * x.z() + q[6],
                2 * q[1] * x.y() + q[3] * x.x() + q[5] * x.z() + q[7],
                2 * q[2] * x.z() + q[4] * x.x() + q[5] * x.y() + q[8]);
  }
  // The t of smallest |t| with q (x + t n) = 0, a quadratic a t^2 + b t +
  // c (NaN if the line misses the surface).
  static double line_root(const std::array<double, 10>& q, const Vec3& x, const Vec3& n) {
    const double c = quadric_value(q, x), b = quadric_gradient(q, x).dot(n);
    const double a = quadric_value(q, x + n) - b - c;
    if (a == 0) return -c / b;
    const double disc = b * b - 4 * a * c;
    if (disc < 0) return std::nan("");
    const double h = -0.5 * (b + std::copysign(std::sqrt(disc), b));  // the roots are h / a and c / h
    if (h == 0) return 0;
    const double t1 = h / a, t2 = c / h;
    return std::abs(t1) < std::abs(t2) ? t1 : t2;
  }
  // Cone: the unit normal, away from the axis, of the generator of the
  // nappe at axial coordinate z (its sign) in the half-plane of e.
  Vec3 cone_normal(double z, const Vec3& e) const {
    const double s = z >= 0 ? 1 : -1;
    return -s * std::sin(half_angle) * axis + std::cos(half_angle) * e;
  }
};

struct TopLevelObject {
  std::string name;
  int solid = -1;  // index into Geometry::solids
  int node = -1;   // root node of its tree
  Flags flags;
  Box bbox;        // finite box containing the solid
  SourceLoc loc;
};

// A surface tlo, `tlo SOLID SURFACE;` (Netgen's manual: the part of
// SURFACE inside SOLID is meshed as a surface): a sheet. Where it lies in a
// volume tlo it is an internal face of that domain (the same domain on both
// sides, the tets conforming to it on both), elsewhere a surface mesh alone.
// The special points of section 3 are searched as for a tlo on the solid
// region and (inside of surface), whose boundary holds the sheet's free
// edges (the curves of surface and SOLID's boundary), and on that solid
// and each volume tlo (Geometry::sheet_points): there the sheet's curves
// meet the tlo's faces.
struct SheetObject {
  std::string name, surface_name;
  int solid = -1;    // index into Geometry::solids of SOLID
  int region = -1;   // root node of SOLID's tree
  int surface = -1;  // the one surface of SURFACE
  Flags flags;       // -bc, -bcname, -col
  SourceLoc loc, surface_loc;
};

class Geometry {
 public:
  // Adds a surface, or finds an identical one already stored (same_surface
  // with its default tolerance; of several, the first stored). Returns its
  // index; *flipped is set if the stored one has the opposite inside.
  // Quadrics are found through a hash of their rounded coefficients (the
  // neighbouring cells within the tolerance are probed too), so n surfaces
  // cost O(n), not O(n^2).
  int add_surface(std::unique_ptr<Surface> s, bool* flipped);
  int add_node(const Node& n) {
    nodes.push_back(n);
    return static_cast<int>(nodes.size()) - 1;
  }

  int num_surfaces() const { return static_cast<int>(surfaces_.size()); }
  const Surface& surface(int i) const {
    assert(i >= 0 && i < num_surfaces());
    return *surfaces_[i];
  }
  const Node& node(int i) const {
    assert(i >= 0 && i < static_cast<int>(nodes.size()));
    return nodes[i];
  }

  // Exact-sign point test of a tree: Yes inside, No outside, Maybe if some
  // deciding f is exactly 0. Each node once (csg/dag_eval.h: a DAG).
  Tri inside(int root, const Vec3& x) const;
  // Surfaces referenced by the tree below root (sorted, unique).
  std::vector<int> surfaces_of(int root) const;
  // A box containing the solid by interval rules on the tree (And
  // intersects, Or unites, complements are unbounded); may be infinite.
  // Each node is evaluated once: the tree is a DAG (solids refer to solids),
  // and s_k = s_{k-1} and s_{k-1} would otherwise take 2^k steps.
  Box interval_bbox(int root) const;
  // Largest absolute coordinate or length among the primitives' data.
  double scale() const { return scale_; }
  void note_scale(double v) { scale_ = std::max(scale_, v); }

  // The bc number and name of the face on `surface` between domain_in and
  // domain_out (Netgen's rules): the surface's -bc (else surface + 1) and
  // -bcname, then the boundarycondition statements naming the surface and
  // one of the two domains, in file order. name_loc: where the name was
  // given (for messages).
  struct FaceBc {
    int bc = 0;
    std::string name;
    SourceLoc name_loc;
  };
  FaceBc face_bc(int surface, int domain_in, int domain_out) const;

  // A boundarycondition / boundaryconditionname statement, resolved.
  struct BcChange {
    std::vector<int> surfaces;  // sorted
    int domain = 0;             // the tlo's domain number
    std::optional<int> bc;      // set: the bc number, else the name
    std::string name;
    SourceLoc loc;
  };

  std::vector<Node> nodes;
  std::vector<int> surface_bc;  // boundary condition per surface, -1 = none
  std::vector<std::string> surface_bcname;  // -bcname per surface, "" = none
  std::vector<SourceLoc> surface_bcname_loc;
  std::vector<BcChange> bc_changes;
  std::vector<NamedSolid> solids;
  std::vector<TopLevelObject> tlos;
  std::vector<SheetObject> sheets;  // the surface tlos, in file order
  // The solids searched for the sheets' special points (SheetObject).
  std::vector<TopLevelObject> sheet_points;
  // The objects searched for special points (section 3): the tlos, then
  // sheet_points; k indexes tlos first.
  int num_point_objects() const { return static_cast<int>(tlos.size() + sheet_points.size()); }
  const TopLevelObject& point_object(int k) const {
    const size_t n = tlos.size(), i = static_cast<size_t>(k);
    return i < n ? tlos[i] : sheet_points[i - n];
  }
  // The box of all tlos and sheets (empty box if there are none).
  Box objects_box() const;
  std::string file;
  // The file's boundingbox, if it has one: where a tlo that interval rules
  // do not bound is examined (csg/bounding_box.h).
  std::optional<Box> bounding_box;
  std::vector<UserPoint> points;
  std::vector<SingularEntity> singulars;
  std::vector<Revolution> revolutions;  // of the Revolution nodes
  std::vector<Identification> identifications;  // in file order; number k + 1 in .vol

 private:
  // Index of add_surface: quadric coefficients rounded to cells of
  // kCell, cell -> surfaces in it; surfaces without finite, moderate
  // coefficients (and non-quadrics) are compared one by one.
  using CellKey = std::array<std::int64_t, 10>;
  struct CellHash {
    std::size_t operator()(const CellKey& k) const {
      std::uint64_t h = 1469598103934665603ull;
      for (std::int64_t v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
      return static_cast<std::size_t>(h ^ (h >> 29));
    }
  };
  std::unordered_map<CellKey, std::vector<int>, CellHash> quadric_cells_;
  std::vector<int> unindexed_;

  std::vector<std::unique_ptr<Surface>> surfaces_;
  double scale_ = 0;
};

}  // namespace mg::csg
