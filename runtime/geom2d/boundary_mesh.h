// The subdivided boundary of a plane geometry: the input of the 2D advancing
// front (paper section 5.1: "The input to the mesher are the boundary
// elements"). Every curve is split once; a curve between two domains gives
// the same points to both, so their meshes conform.
#pragma once

#include <memory>
#include <vector>

#include "geom2d/size_field.h"

namespace mg::geom2d {

struct BoundaryPoint {
  Vec2 x;
  int curve = -1;   // a curve through the point (for vertices: the first one)
  double t = 0;     // its parameter on that curve
  int vertex = -1;  // index into Geometry2D::points for curve end points, else -1
};

// One piece of a curve, oriented like the curve (from t0 to t1 > t0).
struct BoundarySegment {
  int p0 = -1, p1 = -1;
  int curve = -1;
  double t0 = 0, t1 = 0;
  int bc = 0;
  int left = 0, right = 0;  // domain numbers
};

// A segment as seen from a domain: from p0 to p1 with the domain on the left.
struct LoopEdge {
  int p0 = -1, p1 = -1;
  int segment = -1;
  bool reversed = false;  // p0, p1 swapped with respect to the segment
};

struct DomainBoundary {
  int domain = 0;   // number (>= 1)
  double maxh = 0;  // min(global maxh, the domain's maxh)
  // Closed loops, each a cycle of edges (loop[i].p1 == loop[i+1].p0); the
  // outer ones counterclockwise (positive area), holes clockwise.
  std::vector<std::vector<LoopEdge>> loops;
};

struct BoundaryMesh {
  std::vector<BoundaryPoint> points;
  std::vector<BoundarySegment> segments;
  std::vector<std::vector<int>> curve_points;  // per curve: its points by increasing t
  std::vector<DomainBoundary> domains;         // domains[d - 1] for domain d
  // The graded size field built from the boundary (all domains).
  std::shared_ptr<PointSourceSizeField> size;

  // h(x) for meshing domain d: the boundary field capped by the domain's maxh.
  CappedSizeField size_field(int domain) const;
};

// Signed area of a loop's polygon (shoelace).
double loop_area(const BoundaryMesh& m, const std::vector<LoopEdge>& loop);

// One domain's boundary as plain arrays, the input form of the plane
// advancing front (front2d::Input): the domain's points renumbered 0..n-1,
// segments as index pairs a -> b with the domain on the left.
struct DomainArrays {
  std::vector<double> xy;          // 2 per point
  std::vector<int> segments;       // 2 per segment
  std::vector<int> bc;             // per segment
  std::vector<int> point_ids;      // per local point: index into BoundaryMesh::points
  std::vector<int> segment_ids;    // per local segment: index into BoundaryMesh::segments
};
DomainArrays domain_arrays(const BoundaryMesh& m, int domain);

}  // namespace mg::geom2d
