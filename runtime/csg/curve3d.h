// A space curve of Netgen's `curve3d NAME = (np; x1, y1, z1; ...; ns;
// 2, i1, i2; 3, i1, i2, i3; ...);`, the path of an `extrusion`: the same
// structure as curve2d (csg/curve2d.h), np points and ns segments, each a
// line or a rational quadratic spline (ends i1, i3, control point i2) with
// the middle weight w = |P0 P2| / sqrt(2 (|P0 P1|^2 + |P1 P2|^2)).
#pragma once

#include <Eigen/Dense>
#include <array>
#include <string>
#include <vector>

namespace mg::csg {

struct CurveSegment3 {
  std::array<Eigen::Vector3d, 3> p;  // P0, P1 (control; the midpoint for a line), P2
  double w = 1;
  bool line = true;
  std::array<int, 3> index{-1, -1, -1};  // 1-based point numbers as written (index[1] -1 for a line)
};

struct Curve3d {
  std::string name;
  std::vector<Eigen::Vector3d> points;
  std::vector<CurveSegment3> segments;
};

// Builds a curve from the groups of the statement. Returns an empty string
// or what is wrong with it.
std::string make_curve3d(const std::string& name, const std::vector<std::vector<double>>& groups,
                         Curve3d* out);

}  // namespace mg::csg
