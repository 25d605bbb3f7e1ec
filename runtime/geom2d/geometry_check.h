// Validity checks of a plane geometry, each throwing InputError at the
// segment concerned:
//   check_closed       every domain's curves close into loops (at each vertex
//                      as many of the domain's curves arrive as leave, with
//                      the domain on their left);
//   check_orientation  each domain lies on the left of its boundary (its
//                      signed area, summed over its curves, is positive);
//   check_crossings    no two curves meet except at shared end points
//                      (decided with the exact orient2d on fine polylines).
#pragma once

#include "geom2d/geometry2d.h"

namespace mg::geom2d {

void check_closed(const Geometry2D& g);
void check_orientation(const Geometry2D& g);
void check_crossings(const Geometry2D& g);
void check_geometry(const Geometry2D& g);

// 1/2 of the integral of (x dy - y dx) along the curve: summed over a closed
// counterclockwise loop it is the enclosed area.
double area_contribution(const Curve& c);

// "point 7 (1, 0.5)" or "point (1, 0.5)" for unnumbered ones.
std::string describe_point(const GeomPoint& p);

}  // namespace mg::geom2d
