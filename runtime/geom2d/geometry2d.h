// A plane geometry as read from an .in2d file: points, boundary curves with
// the domain numbers on their left and right (0 = outside), and the domains
// (materials). Index based: curves refer to points by index into points.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "geom2d/curve.h"
#include "geom2d/input_error.h"

namespace mg::geom2d {

inline constexpr double kNoMaxh = std::numeric_limits<double>::infinity();

struct GeomPoint {
  Vec2 x;
  double maxh = kNoMaxh;  // local refinement at the point (-maxh=H)
  double ref = 1;         // Netgen's old refinement factor (-ref= or a bare number); kept, unused
  bool hpref = false;
  int number = 0;         // number in the file; 0 for end points of coordinate curves
  SourceLoc loc;
};

struct GeomCurve {
  Curve curve;
  int left = 0, right = 0;  // domain numbers, 0 = outside
  int bc = 0;               // -bc=N, default: number of the segment in the file
  double maxh = kNoMaxh;    // -maxh=H
  std::string bcname;       // -bcname=NAME
  int copy = -1;            // -copy=N (periodic copies; kept, unused)
  double ref = 1;
  bool hpref_left = false, hpref_right = false;
  int v0 = -1, v1 = -1;     // end points (indices into Geometry2D::points)
  SourceLoc loc;            // where the segment line starts
};

struct Domain {
  std::string name = "default";
  double maxh = kNoMaxh;
  bool quad = false, tensor = false;
  int layer = 1;
  bool has_material = false;
  SourceLoc loc;
};

struct Geometry2D {
  std::string file;
  // The number after the header (Netgen's "elto0"); Netgen lets h grow along
  // a curve like dist / elto0, so 1 / grading bounds the slope of h.
  double grading = 1;
  std::vector<GeomPoint> points;
  std::vector<GeomCurve> curves;
  std::vector<Domain> domains;  // domains[d - 1] is domain number d

  int num_domains() const { return static_cast<int>(domains.size()); }
  const Domain& domain(int nr) const;  // nr >= 1
  // Index of the point numbered nr in the file, -1 if there is none.
  int point_index(int nr) const;
};

}  // namespace mg::geom2d
