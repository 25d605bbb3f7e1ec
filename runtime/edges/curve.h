// Following the intersection curve of two surfaces (paper section 4.2):
// predictor steps along the tangent grad f1 x grad f2, a Newton corrector
// back onto f1 = f2 = 0, and step-length control comparing the predicted
// deviation from the curve with the actual one.
#pragma once

#include <string>
#include <vector>

#include "csg/surface.h"
#include "edges/edge.h"

namespace mg::edges {

// Newton projection of x0 onto f1 = f2 = 0 with minimum-norm steps (the
// step is normal to the curve), iterated to machine precision: until the
// step stops shrinking below rounding level. False if the Jacobian is
// (numerically) rank-deficient or it does not converge.
bool project_to_edge(const csg::Surface& s1, const csg::Surface& s2, const Vec3& x0, double scale,
                     Vec3* out);

// Unit tangent grad f1 x grad f2 at x (zero where the normals are parallel).
Vec3 curve_tangent(const csg::Surface& s1, const csg::Surface& s2, const Vec3& x);

// A point where the followed curve may end: a special point with the
// outward direction of an edge leaving it (section 4.1: the curve ends at a
// point with the tangent opposite to the one it arrives with).
struct FollowTarget {
  int id = -1;
  Vec3 p = Vec3::Zero();
  Vec3 dir = Vec3::Zero();
};

struct FollowResult {
  bool ok = false;
  std::vector<Vec3> curve;  // from the start point to the target's point
  int target = -1;          // id of the target reached
  int sign = 1;             // the curve runs along sign * (grad f1 x grad f2)
  long steps = 0, rejected = 0;
  std::string error;
};

// Follows the curve of s1, s2 from start in direction dir (unit) until a
// target is reached. max_step bounds the step, scale is the geometry's size
// (tolerances, and the length after which following gives up).
FollowResult follow_curve(const csg::Surface& s1, const csg::Surface& s2, const Vec3& start,
                          const Vec3& dir, const std::vector<FollowTarget>& targets,
                          double max_step, double scale, const EdgeOptions& opt);

// Length of the curve through the polyline's points: per piece the
// Richardson extrapolation of the chord and the two half chords through the
// projected midpoint, exact to O(turn^4) relative.
double curve_length(const csg::Surface& s1, const csg::Surface& s2, const std::vector<Vec3>& poly,
                    double scale, std::vector<double>* piece_lengths);

}  // namespace mg::edges
