// The 2D front's search tree over its segments' bounding boxes: the
// alternating digital tree of geom/box_tree.h in two dimensions (section
// 5.1: the environment is found in logarithmic time, the front never
// scanned).
#pragma once

#include "geom/box_tree.h"

namespace mg::front2d {

class BoxTree : public geom::AdtBoxTree<2> {
 public:
  using geom::AdtBoxTree<2>::reset;
  // The domain box [xmin, xmax] x [ymin, ymax].
  void reset(double xmin, double ymin, double xmax, double ymax) {
    const double lo[2] = {xmin, ymin}, hi[2] = {xmax, ymax};
    reset(lo, hi);
  }
};

}  // namespace mg::front2d
