// The mesh size h at a point, for the edge-length term h/l + l/h of the
// improvement functionals (paper, section 7). An alias redeclared with the
// same type elsewhere in mg::improve (surface_improve.h) is legal C++.
#pragma once

#include <functional>

#include "mesh/mesh.h"

namespace mg::improve {

using SizeAt = std::function<double(const Vec3& p)>;

}  // namespace mg::improve
