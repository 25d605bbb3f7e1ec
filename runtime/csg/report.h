// JSON fragments of the CSG stage for the program's --report file (issue 4):
//   "special_points": {"crosspoints": n, "extremal_points": n, "degenerate_points": n},
//   "boxes_per_level": {"crosspoints": [...], "extremal_points": [...], "degenerate_points": [...]}
#pragma once

#include <string>

#include "csg/special_points.h"

namespace mg::csg {

// The two members above, comma-separated, without enclosing braces, so the
// caller can splice them into its report object.
std::string special_points_json(const SpecialPoints& sp);

}  // namespace mg::csg
