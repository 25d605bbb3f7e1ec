// Second-order elements of a plane (.in2d) mesh (issue 21): the mid node of
// a boundary segment is the point of its curve halfway along the arc
// between the segment's ends; interior edges keep their straight midpoint.
// Then curve::repair_folds keeps every triangle valid.
#pragma once

#include <vector>

#include "curve/fold_repair.h"
#include "geom2d/curve.h"
#include "mesh/high_order.h"

namespace mg::curve {

// Where mesh segment i lies: the curve and the parameters of its ends
// (v[0] at t0, v[1] at t1; null: straight).
struct SegmentOnCurve {
  const geom2d::Curve* curve = nullptr;
  double t0 = 0, t1 = 0;
};

SecondOrder curve_plane_mesh(const Mesh& m, const std::vector<SegmentOnCurve>& segments, CurveStats& st,
                             double min_ratio = kMinJacobianRatio);

}  // namespace mg::curve
