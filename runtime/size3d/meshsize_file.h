// Netgen's mesh-size file (its -meshsizefile; `mesher --meshsize-file FILE`):
// local h asked for at points and along segments, graded into the size
// field like every other source (size_field3d.h).
//
//   N                      number of points
//   x y z h                N lines
//   M                      number of segments (may be missing when 0)
//   x1 y1 z1 x2 y2 z2 h    M lines
//
// Numbers are separated by white space (line breaks are not significant);
// '#' starts a comment to the end of the line.
#pragma once

#include <string>
#include <vector>

#include "csg/geometry.h"

namespace mg::size3d {

struct MeshSizeFile {
  struct Point {
    csg::Vec3 p;
    double h;
  };
  struct Segment {
    csg::Vec3 a, b;
    double h;
  };
  std::vector<Point> points;
  std::vector<Segment> segments;
  bool empty() const { return points.empty() && segments.empty(); }
};

// Parses text (named `file` in messages); throws csg::ParseError
// "file:line:col: error: ..." at the first bad token (not a number, a count
// that is not a non-negative integer, h <= 0, a missing value, text after
// the last segment).
MeshSizeFile parse_meshsize_file(const std::string& text, const std::string& file);
// Reads and parses a file; a file that cannot be read is "file:1:1: error: cannot read".
MeshSizeFile read_meshsize_file(const std::string& path);

}  // namespace mg::size3d
