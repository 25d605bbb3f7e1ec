#include "csg/report.h"

#include <sstream>

namespace mg::csg {

namespace {
std::string list(const std::vector<long>& v) {
  std::ostringstream s;
  s << "[";
  for (size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "]";
  return s.str();
}
}  // namespace

std::string special_points_json(const SpecialPoints& sp) {
  std::ostringstream s;
  s << "\"special_points\": {\"crosspoints\": " << sp.count(SpecialPoint::Kind::Cross)
    << ", \"extremal_points\": " << sp.count(SpecialPoint::Kind::Extremal)
    << ", \"degenerate_points\": " << sp.count(SpecialPoint::Kind::Degenerate) << "},\n"
    << "\"boxes_per_level\": {\"crosspoints\": " << list(sp.cross.boxes_per_level)
    << ", \"extremal_points\": " << list(sp.extremal.boxes_per_level)
    << ", \"degenerate_points\": " << list(sp.degenerate.boxes_per_level) << "}";
  return s.str();
}

}  // namespace mg::csg
