// The independent reference of the random CSG suite: a solid's volume from
// the library's own inside tests, never from a mesh.
//
// An octree over the tlo's box: a cell the interval box test (each
// surface's sound box_test, combined by the tables of section 2.3) proves
// inside counts whole, one proven outside counts nothing, and a cell still
// undecided at the depth limit gets k seeded uniform samples of the exact
// point test. The estimate is unbiased and its error is a sum of
// independent leaf errors, each of variance vol^2 p (1 - p) / k <=
// vol^2 / (4 k): sigma = sqrt(sum vol^2 / (4 k)) bounds its standard
// deviation whatever the surfaces are (no curvature assumption), and the
// undecided leaves bound it absolutely: lower <= V <= upper.
#pragma once

#include <vector>

#include "csg/geometry.h"

namespace mg::random_csg {

struct VolumeEstimate {
  double value = 0;          // unbiased estimate
  double sigma = 0;          // bound on its standard deviation
  double lower = 0, upper = 0;  // proven: inside cells, inside + undecided cells
  long long undecided = 0;   // undecided leaves
  std::vector<csg::Vec3> boundary_cells;  // centres of the undecided leaves (when asked)
  double leaf_size = 0;      // edge of a leaf cell (largest axis)
};

// Interval test of a whole box against the solid tree below node: Yes only
// if the box is inside, No only if outside.
csg::Tri box_inside(const csg::Geometry& g, int node, const csg::Box& b);

// Octree volume of the solid at root within box (which must contain it):
// depth levels of bisection, k samples per undecided leaf, seeded.
VolumeEstimate csg_volume(const csg::Geometry& g, int root, const csg::Box& box, int depth,
                          unsigned seed, int k, bool keep_boundary_cells = false);

}  // namespace mg::random_csg
