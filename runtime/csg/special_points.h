// Special points of a CSG geometry (section 3): crosspoints, where three
// surfaces meet (3.1), and extremal points of edges in the coordinate
// directions (3.2). Both come from an octree bisection of the tlo's
// bounding box with localization (3.1.1), finished by Newton's method once
// the Kantorovich test (Theorem 1) guarantees a unique root near the box.
//
// Interface for edge following (section 4): each SpecialPoint knows its
// surfaces, its kind (crosspoints are unconditional, extremal points
// conditional, 4.1) and the unit tangents of the edges leaving it.
#pragma once

#include <array>
#include <vector>

#include "csg/geometry.h"
#include "csg/localize.h"

namespace mg::csg {

struct SpecialPoint {
  enum class Kind { Cross, Extremal, Degenerate, Apex };
  Kind kind = Kind::Cross;
  Vec3 p = Vec3::Zero();
  std::array<int, 3> surfaces{-1, -1, -1};  // third is -1 unless Cross; Apex: the one surface
  int direction = -1;  // Extremal: the coordinate axis (0, 1, 2), or 3 (extremal_direction)
  int tlo = -1;
  int vertex = -1;  // index into SpecialPoints::vertices (merged positions)
  // Unit tangents of the edges through p along which the edge lies on the
  // solid's boundary (pairs of the surfaces above).
  std::vector<Vec3> tangents;
  bool unconditional() const { return kind != Kind::Extremal; }
};

struct SpecialPointOptions {
  int max_level = 22;        // deepest bisection level (level 1 = the bbox)
  double cond_eps = 1e-4;    // reject Jacobians whose normalized |det| stays below
  double curvature_k = 1e-6; // k of the second-order condition (4)
  // Extremal points: drop boxes where the two surfaces' normals stay within
  // this sine of each other (near-tangent surfaces, see special_points.cpp).
  double tangent_eps = 5e-2;
  // A straight stretch of an edge whose tangent makes a smaller sine than
  // this with the plane normal to an axis counts as extremal along its
  // length in that axis (see find_extremal_points).
  double stretch_eps = 1e-3;
  // Safety net for ill-posed inputs (surfaces tangent along a curve, ...):
  // a level with more boxes ends the search, counted as unresolved.
  long max_boxes_per_level = 50000;
};

struct BisectionStats {
  std::vector<long> boxes_per_level;  // index 0 = level 1
  long newton_runs = 0;               // Kantorovich tests passed
  long rejected_ill_conditioned = 0;  // (box, system) pairs dropped for bad det J
  long unresolved = 0;                // systems still open at max_level
  long duplicates = 0;                // roots found again from a neighbour box
  long touching = 0;                  // crosspoints of dependent normals (one curve touching a surface)
  bool truncated = false;             // max_boxes_per_level was hit
};

// Crosspoints of tlo t: roots of (f1, f2, f3) = 0 (system (1)) for every
// triple of surfaces, on the boundary of the solid where all three matter.
std::vector<SpecialPoint> find_crosspoints(const Geometry& g, int tlo,
                                           const SpecialPointOptions& opt, BisectionStats* stats);

// Extremal points of tlo t: roots of system (3) for every pair of surfaces
// and coordinate direction, with criterion (5) in the bisection and the
// second-order condition (4) at the root. A closed edge with a straight
// stretch normal to an axis (a rounded rectangle's side along y: each
// point of it is extremal in x) has no isolated extremal point there, and
// where the stretch runs into an arc the root is not regular, so along an
// edge of such stretches and arcs (a rounded rectangle with its sides
// along the axes) no axis gives a point. Each pair of surfaces whose edge
// is extremal along stretches in all three axes (straight stretches
// normal to the axis, or the whole edge in a plane normal to it: the
// rounded rectangle's sides along x and y in the end plane z = 0) is
// searched once more in direction 3 (extremal_direction), which no line
// of rational direction is normal to. A closed piece without isolated
// extremal points in the axes has such stretches in all three itself.
std::vector<SpecialPoint> find_extremal_points(const Geometry& g, int tlo,
                                               const SpecialPointOptions& opt,
                                               BisectionStats* stats);

// The unit direction of an extremal point's direction index: the axes for
// 0, 1, 2; for 3, (1, sqrt 2, sqrt 3) / sqrt 6 (1, sqrt 2, sqrt 3 are
// linearly independent over the rationals, so t . e = 0 has no rational
// solution t != 0).
Vec3 extremal_direction(int d);

// Degenerated points (section 3.3, system (6)): points of f1 = f2 = 0 where
// the normals are colinear, for every pair of surfaces; found as critical
// points of f2 on the surface f1 = 0 (grad f2 = mu grad f1, f1 = 0) with
// f2 = 0, by bisection and Newton with the Kantorovich test in (x, mu).
// Their tangents come from the quadratic form (7).
std::vector<SpecialPoint> find_degenerate_points(const Geometry& g, int tlo,
                                                 const SpecialPointOptions& opt,
                                                 BisectionStats* stats);

// Tangent lines at a degenerated point p of surfaces s1, s2 from (7):
// none if C = A - B is definite, one if semidefinite, two if indefinite.
// Unit vectors, one per line (sign arbitrary).
std::vector<Vec3> degenerate_tangent_lines(const Surface& s1, const Surface& s2, const Vec3& p);

// The `tlo` argument of the searches here is an index of
// Geometry::point_object: the tlos, then the sheets' solids (surface tlos).
//
// All special points of all tlos and sheets with their tangents. Points at the same
// position share a vertex (merged), each keeping its own tangents; the same
// point found for two tlos is kept once.
struct SpecialPoints {
  std::vector<SpecialPoint> points;
  std::vector<Vec3> vertices;
  BisectionStats cross, extremal, degenerate;  // summed over the tlos
  long count(SpecialPoint::Kind k) const {
    long n = 0;
    for (const auto& p : points) n += p.kind == k;
    return n;
  }
};
SpecialPoints find_special_points(const Geometry& g, const SpecialPointOptions& opt = {});

// Directions t (unit) at the point p of the edge of surfaces s1, s2 along
// which the edge lies on the boundary of tlo's solid: +-(grad f1 x grad f2),
// each kept if a point a short step along it, projected back onto the
// curve f1 = f2 = 0, still has both surfaces in its local model.
std::vector<Vec3> edge_directions(const Geometry& g, int tlo, int s1, int s2, const Vec3& p);

// Newton projection of x onto the curve f1 = f2 = 0 (minimum-norm steps).
bool project_to_curve(const Surface& s1, const Surface& s2, const Vec3& x, double tol, Vec3* out);

// Curvature vector x'' of the curve {f1 = f1(x), f2 = f2(x)} through x, by the
// implicit function theorem; x''[d] is the quantity of condition (4).
Vec3 curve_curvature(const Surface& s1, const Surface& s2, const Vec3& x);

// Points where three or more surfaces meet but the crosspoint search of
// system (1) cannot converge because two of them touch there with colinear
// normals (section 3.3: a cylinder's end disc touching a box face at the
// cylinder's line of contact with the box's top): at every special point
// of tlo t, each pair of surfaces through it whose normals are not colinear
// and whose curve lies on the boundary there (edge_directions) but has no
// special point of that pair at p yet, gets one (kind Degenerate: an
// unconditional start of that pair's edges), so the edge of that pair is split at p and the edges meeting there
// share the vertex. Appended to `points` (vertex -1, merged by the caller).
void add_touching_crosspoints(const Geometry& g, int tlo, std::vector<SpecialPoint>& points);

// Singular points of the surfaces (section 3; Surface::apexes: a cone's
// apex, where grad f = 0) on the boundary of tlo t: the surface survives the
// localization to a tiny box around it. Kind Apex, surfaces {s, -1, -1}, no
// tangents (no edge of the cone leaves it unless a second surface cuts
// through the apex; the faces close onto it: surface/faces.h).
std::vector<SpecialPoint> find_apex_points(const Geometry& g, int tlo);

// The root box of the bisections for tlo t: its bounding box, slightly enlarged.
Box search_box(const Geometry& g, int tlo);

}  // namespace mg::csg
