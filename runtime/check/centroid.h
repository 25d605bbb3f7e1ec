// Where a problem is reported: the centroid of an element's points.
#pragma once

#include "mesh/mesh.h"

namespace mg::check {

inline Vec3 centroid(const Mesh& m, const Index* v, int n) {
  Vec3 c{0, 0, 0};
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) c[size_t(k)] += m.point(v[i])[size_t(k)] / n;
  return c;
}

}  // namespace mg::check
