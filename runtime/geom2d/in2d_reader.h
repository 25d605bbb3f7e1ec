// Reader for Netgen's 2D geometry files (.in2d). Accepted variants:
//   splinecurves2dv2   keyword sections "points", "segments", "materials"
//                      in any order (the common one)
//   splinecurves2dnew  counted sections: nump, points "nr x y [ref] flags",
//                      numseg, segments, numdomains, materials
//   splinecurves2d     the oldest form: nump, points "x y ref flags",
//                      numseg, segments "... ref flags", no materials
// Segment lines: "left right 2 p1 p2", "left right 3 p1 p2 p3" (p2 the
// control point), "left right 4 p1 p2 p3" (arc around the centre p2),
// "left right bsplinepoints N ORDER x1 y1 ... xN yN",
// "left right discretepoints N x1 y1 ... xN yN", then flags such as
// -bc=N -maxh=H -bcname=NAME (flags may continue on the next line).
// Points with equal coordinates (to 1e-12 of the geometry's size) are one
// vertex; coordinate curves (B-splines, discrete points) end on such a vertex
// or on a new, unnumbered one.
// Every problem is an InputError "file:line:col: error: ...".
#pragma once

#include <string>
#include <string_view>

#include "geom2d/geometry2d.h"

namespace mg::geom2d {

struct ReadOptions {
  // Run check_geometry (closed, oriented boundaries; no crossing curves).
  bool check = true;
};

Geometry2D read_in2d(const std::string& path, const ReadOptions& opt = {});
Geometry2D parse_in2d(std::string_view text, const std::string& file, const ReadOptions& opt = {});

}  // namespace mg::geom2d
