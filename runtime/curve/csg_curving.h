// Second-order elements of a CSG mesh (issue 21): every mid-edge node of
// an edge that lies in a face is moved onto that face's surface by Newton
// along grad f (section 2: x -= f grad f / |grad f|^2, surface/faces.h); the
// node of an edge segment on a geometric edge, where two surfaces meet, onto
// both by Newton on the system f1 = f2 = 0 with minimum-norm steps, as the
// edge follower does (edges/curve.h); interior edges keep their straight
// midpoint. Then curve::repair_folds keeps every element valid.
#pragma once

#include "csg/geometry.h"
#include "curve/fold_repair.h"
#include "edges/edge.h"
#include "mesh/high_order.h"

namespace mg::curve {

// m: a surface or volume mesh of g made by the surface stage (face
// descriptors carry the surface, segments the edge number into es).
SecondOrder curve_csg_mesh(const csg::Geometry& g, const edges::EdgeSet& es, const Mesh& m, CurveStats& st,
                           double min_ratio = kMinJacobianRatio);

}  // namespace mg::curve
