#include "geom2d/geometry2d.h"

#include <cassert>

namespace mg::geom2d {

const Domain& Geometry2D::domain(int nr) const {
  assert(nr >= 1 && nr <= num_domains());
  return domains[nr - 1];
}

int Geometry2D::point_index(int nr) const {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (points[i].number == nr) return static_cast<int>(i);
  return -1;
}

}  // namespace mg::geom2d
