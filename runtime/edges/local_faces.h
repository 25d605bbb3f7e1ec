// The faces around a point of an intersection curve (section 4.2: a curve
// is an edge only where it really bounds the solid). Near a regular point p
// of f1 = f2 = 0 the two surfaces cut space into four quadrants (sign f1,
// sign f2); each quadrant lies in one domain (tlo index + 1) or outside (0).
// A half-surface between two quadrants of different domains is a face; the
// curve is an edge iff two surfaces carry a face there (otherwise only one
// surface matters and it continues smoothly across the curve).
//
// A third surface through p with its normal colinear to one of the two
// (section 3.3: a sphere on a cylinder's end touches the cylinder along the
// end circle) agrees with it to first order, so the quadrant samples cannot
// tell which of them a half-face lies on. That is decided at distance
// `probe` along the half, where the two are apart by their difference in
// curvature: the face is on the one across which the domain changes.
#pragma once

#include <array>
#include <vector>

#include "csg/geometry.h"
#include "edges/edge.h"

namespace mg::edges {

// Domain number at x: 1 + index of the first tlo containing x, 0 if none.
int domain_at(const csg::Geometry& g, const Vec3& x);

struct LocalFaces {
  bool regular = false;               // normals not parallel at p
  int s1 = -1, s2 = -1;
  std::array<int, 4> label{0, 0, 0, 0};  // quadrant 2*(f1>0) + (f2>0) -> domain
  std::vector<EdgeFace> faces;
  bool tangent = false;  // some face lies on a third, tangent surface
  bool is_edge() const;
  // The surfaces carrying the faces (sorted, unique).
  std::vector<int> face_surfaces() const;
};

// The quadrants are sampled at distance eps from p (eps small against the
// distance to other surfaces, large against p's distance from the curve);
// probe > eps (0: no test for tangent surfaces).
LocalFaces local_faces(const csg::Geometry& g, int s1, int s2, const Vec3& p, double eps,
                       double probe);

}  // namespace mg::edges
