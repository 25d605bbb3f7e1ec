// Element quality statistics of a mesh, for the summary, the report and
// `mesher --check` (issues 5-7).
#pragma once

#include <array>
#include <string>

#include "mesh/mesh.h"

namespace mg::check {

// Ten equal bins over [lo, hi]; the value hi falls into the last bin.
struct Histogram {
  double lo = 0, hi = 1;
  std::array<long long, 10> count{};
  void add(double x);
  // One line per bin: "  [ 0.0, 7.1)    12  ####".
  std::string to_string(const char* unit) const;
};

struct TetQuality {
  long long tets = 0;
  double volume = 0, min_volume = 0;        // sum and smallest tet volume
  double min_dihedral = 0, max_dihedral = 0; // degrees
  double radius_ratio_min = 0, radius_ratio_mean = 0;  // 3 r_in / R_circ
  double pct_min_dihedral_below_20 = 0;     // percent of tets
  Histogram min_dihedral_hist;              // of each tet's minimum dihedral angle
};

struct TriangleQuality {
  long long triangles = 0;
  double area = 0;
  double min_angle = 0, max_angle = 0;      // degrees
  double quality_min = 0, quality_mean = 0; // 4 sqrt(3) A / sum l^2
  double pct_min_angle_below_20 = 0;
  Histogram min_angle_hist;                 // of each triangle's minimum angle
};

// Histogram range: [0, acos(1/3)] (the regular tet's dihedral angle, the
// largest possible minimum) for tets, [0, 60] for triangles. `threads`: the
// tets' figures side by side; the result is the same for any count.
TetQuality tet_mesh_quality(const Mesh& m, int threads = 1);
TriangleQuality triangle_mesh_quality(const Mesh& m);

std::string to_string(const TetQuality& q);
std::string to_string(const TriangleQuality& q);
// JSON objects for --report, with issue 6's field names: {"tets", "volume",
// "min_dihedral", "max_dihedral", "radius_ratio_min", "radius_ratio_mean",
// "pct_min_dihedral_below_20", "min_dihedral_histogram": {"lo", "hi",
// "count": [10]}}; triangles likewise ("min_angle", ...).
std::string to_json(const TetQuality& q);
std::string to_json(const TriangleQuality& q);

}  // namespace mg::check
