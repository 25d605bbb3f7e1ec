#include "front2d/local_frame.h"

#include <cassert>
#include <cmath>

namespace mg::front2d {

void SimilarityMap::set(const double* a, const double* b, double h) {
  assert(h > 0);
  o_[0] = a[0];
  o_[1] = a[1];
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::hypot(dx, dy);
  assert(len > 0);
  u_[0] = dx / len;
  u_[1] = dy / len;
  h_ = h;
}

}  // namespace mg::front2d
