// Newton onto an implicit surface, shared by the size field's face samples
// and its singular sources.
#pragma once

#include "csg/geometry.h"

namespace mg::size3d {

// Newton on f along grad f (x -= f grad f / |grad f|^2), at most 12 steps;
// true once a step is at most tol, false on a zero gradient or no
// convergence (x is then wherever the steps left it).
inline bool project_to_surface(const csg::Surface& s, csg::Vec3& x, double tol) {
  for (int it = 0; it < 12; ++it) {
    const csg::Vec3 gr = s.gradient(x);
    const double g2 = gr.squaredNorm();
    if (!(g2 > 0)) return false;
    const csg::Vec3 step = s.value(x) / g2 * gr;
    x -= step;
    if (step.norm() <= tol) return true;
  }
  return false;
}

}  // namespace mg::size3d
