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
  enum class Kind { Cross, Extremal, Degenerate };
  Kind kind = Kind::Cross;
  Vec3 p = Vec3::Zero();
  std::array<int, 3> surfaces{-1, -1, -1};  // third is -1 unless Cross
  int direction = -1;  // Extremal: the coordinate axis (0, 1, 2)
  int tlo = -1;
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
};

struct BisectionStats {
  std::vector<long> boxes_per_level;  // index 0 = level 1
  long newton_runs = 0;               // Kantorovich tests passed
  long rejected_ill_conditioned = 0;  // (box, system) pairs dropped for bad det J
  long unresolved = 0;                // systems still open at max_level
  long duplicates = 0;                // roots found again from a neighbour box
};

// Crosspoints of tlo t: roots of (f1, f2, f3) = 0 (system (1)) for every
// triple of surfaces, on the boundary of the solid where all three matter.
std::vector<SpecialPoint> find_crosspoints(const Geometry& g, int tlo,
                                           const SpecialPointOptions& opt, BisectionStats* stats);

// Extremal points of tlo t: roots of system (3) for every pair of surfaces
// and coordinate direction, with criterion (5) in the bisection and the
// second-order condition (4) at the root.
std::vector<SpecialPoint> find_extremal_points(const Geometry& g, int tlo,
                                               const SpecialPointOptions& opt,
                                               BisectionStats* stats);

// Curvature vector x'' of the curve {f1 = f1(x), f2 = f2(x)} through x, by the
// implicit function theorem; x''[d] is the quantity of condition (4).
Vec3 curve_curvature(const Surface& s1, const Surface& s2, const Vec3& x);

// The root box of the bisections for tlo t: its bounding box, slightly enlarged.
Box search_box(const Geometry& g, int tlo);

}  // namespace mg::csg
