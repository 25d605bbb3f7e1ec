// Edges of a CSG geometry (paper section 4): pieces of intersection curves
// of two surfaces that bound some domain, between special points, followed
// numerically (4.2) and subdivided into segments of about the local h.
#pragma once

#include <array>
#include <cassert>
#include <string>
#include <vector>

#include "csg/box.h"

namespace mg::edges {

using csg::Vec3;

// One face meeting the edge: the half of surface `surface` on the side
// `other_sign` (sign of the other surface's f) of the edge, with the domain
// numbers (tlo index + 1, 0 = outside) where f < 0 (in) and f > 0 (out).
// A face may lie on a third surface tangent to one of the edge's two along
// the edge (section 3.3, colinear normals: a sphere on a cylinder's end):
// then `tangent_to` is the index (0 or 1) into Edge::surfaces of the surface
// it stands in for, and `flipped` says its normal is opposite to that one's.
struct EdgeFace {
  int surface = -1;
  int other_sign = 0;
  int domain_in = 0;
  int domain_out = 0;
  int tangent_to = -1;
  bool flipped = false;
  // A sheet's face (a surface tlo, csg::SheetObject): the index into
  // Geometry::sheets, domain_in == domain_out the domain it lies in; -1 for
  // a face between two domains.
  int sheet = -1;
};

struct Edge {
  std::array<int, 2> surfaces{-1, -1};  // s1 < s2
  // Index into EdgeSet::vertices of the start and end point; equal for a
  // closed edge. The curve runs from start to end along `sign` * (grad f1 x grad f2).
  int start = -1, end = -1;
  int sign = 1;
  bool closed = false;
  std::vector<EdgeFace> faces;  // 2 for an edge of one domain, 3-4 if shared
  std::vector<Vec3> curve;      // the followed polyline (on the curve to ~1e-14)
  double length = 0;
  // Subdivision (section 4): points[0] and points.back() are the vertices'
  // positions, the others projected onto the curve; h at each point.
  std::vector<Vec3> points;
  std::vector<double> h;
  // At least this many pieces (2 for a curved edge that shares both ends
  // with another edge: edges/find_edges.cpp, split_digons).
  int min_pieces = 1;
  // The domains on either side of the edge (sorted, unique, 0 = outside excluded).
  std::vector<int> domains() const;
  // Does the edge (start -> end) run counterclockwise around face f, seen
  // against the normal grad f of f's surface (from its domain_out side),
  // i.e. with the face on its left? For the surface stage, which walks each
  // face's boundary counterclockwise.
  bool runs_ccw(const EdgeFace& f) const;
};

struct EdgeSet {
  std::vector<Vec3> vertices;  // = csg::SpecialPoints::vertices
  std::vector<Edge> edges;
  std::vector<std::string> problems;  // edges that could not be followed
  long follow_steps = 0;              // accepted curve-following steps
  long rejected_steps = 0;            // steps halved by the step-length control
  double total_length() const {
    double s = 0;
    for (const Edge& e : edges) s += e.length;
    return s;
  }
  long num_segments() const {
    long n = 0;
    for (const Edge& e : edges) n += static_cast<long>(e.points.size()) - 1;
    return n;
  }
};

// Default chordal error (SizeRules::chord_tol = chordal_error * global h, see
// edges/subdivide.h and size3d/size_field3d.h), also `mesher --chordal-error`.
inline constexpr double kDefaultChordalError = 0.02;

// Default torus factor (`mesher --torus-factor`): a torus's radius rule is
// h <= r / (curvature safety * factor). README, "Tori": with r / 2 a tube
// loses 3 % of its volume (r / 4: 0.8 %); Netgen 6.2 sizes a torus at
// r^2 / (2 safety) (its Torus::HesseNorm is 4 / r^2, a unit error: our r / 4
// at r = 1, finer below), 3-11x finer than r / 2 on the random models' tori,
// which is why seeds 31, 48, 104 stay under a third of its tets (README
// "Tori": scaled to r = 1 they are at 1.65-1.83x). Since the surface
// front's fixes of issue 19 (README "Tori") 2, 2.5 and 3 mesh all 17 torus
// models of the random suite; 2 is
// the default: it keeps the shipped examples' meshes, takes 6 of those
// models into 3x of Netgen's tets (10 outside at 1, 4 at 2) at under 2x its
// time, while 2.5 cost torus.geo 8 degrees of min dihedral. 1: as any surface.
inline constexpr double kDefaultTorusFactor = 2.0;

struct EdgeOptions {
  double maxh = 0;               // global h; 0 = the geometry's diameter
  double curvature_safety = 2;   // h <= radius of curvature / curvature_safety
  // On a torus the radius rule's safety is curvature_safety * torus_factor
  // (SizeRules::surface_safety; see kDefaultTorusFactor).
  double torus_factor = kDefaultTorusFactor;
  double chordal_error = kDefaultChordalError;  // h <= sqrt(8 radius chordal_error maxh); 0: off
  // Segments per edge (Netgen's segmentsperedge): h on an edge at most its
  // length / n, so that a short edge gets about n segments; 0: off.
  double segments_per_edge = 0;
  // Curve following: largest turn of the tangent in one step (radians)
  // and largest step relative to h.
  double max_turn = 0.1;
  double max_step_over_h = 0.25;
};

}  // namespace mg::edges
