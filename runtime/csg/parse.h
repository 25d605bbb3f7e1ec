// Reading CSG geometry files (algebraic3d language, paper section 5.3).
//
//   algebraic3d
//   solid NAME = EXPR [flags];     EXPR: or < and < not, parentheses,
//   tlo NAME [flags];              names of earlier solids, primitives,
//   define constant NAME = NUM;    transformations
//   boundingbox (x1, y1, z1; x2, y2, z2);
//   point (x, y, z);
//   # comment
//
// Primitives: plane/plain (p; n) with outward normal n, sphere (c; r),
// cylinder (a; b; r), cone (a; ra; b; rb), orthobrick (lo; hi),
// ellipsoid (c; v1; v2; v3), ellipticcylinder (a; v1; v2), torus (c; n; R; r),
// ellipticcone (a; vl; vs; h; r). Transformations: translate (v; EXPR),
// rotate (c; angles; EXPR), multitranslate (v; n; EXPR),
// multirotate (c; angles; n; EXPR) (csg/motion.h).
// Flags: -maxh=H, -bc=N (boundary condition of the solid's surfaces; a
// surface keeps the bc of the first solid defining one for it), -col=[r,g,b],
// -transparent. Numbers may use constants, + - * / and parentheses.
// A file must have at least one tlo; each tlo must be bounded. Netgen's
// other words are errors naming them (csg/keywords.h).
#pragma once

#include <string>

#include "csg/geometry.h"
#include "csg/parse_error.h"

namespace mg::csg {

// Both throw ParseError("file:line:col: error: ...") on bad input.
Geometry parse_file(const std::string& path);
Geometry parse_string(const std::string& text, const std::string& file_name);

// The semantic half: turns a syntax tree into a Geometry.
Geometry build_geometry(const Ast& ast, const std::string& file_name);

}  // namespace mg::csg
