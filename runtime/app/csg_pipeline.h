// CSG geometry (.geo, algebraic3d) through the stages that exist (issue 4):
// special points (paper section 3) and edges (section 4), stopping after
// --stage points or --stage edges. Writes the -o .vtu files (special points
// as vertex cells, edge segments as line cells) and fills the report.
#pragma once

#include "app/options.h"
#include "app/report.h"
#include "csg/geometry.h"
#include "mesh/high_order.h"
#include "mesh/mesh.h"

namespace mg::app {

// Returns the exit status: 0 done, 1 an edge could not be followed, 2 bad
// usage (no output, an output that is not .vtu). Throws csg::ParseError
// for a bad geometry file and io::IoError for an unwritable output.
int run_csg(const Options& o, Report& rep);

// The same for a library caller: g, if given, is the geometry (o.input only
// names it in messages); the surface or volume mesh is moved to `keep`
// after the checks and the -o files (which are then optional), and with
// --order 2 its curved nodes to `keep_so` if given. Throws Cancelled when
// o.control cancelled the run.
int run_csg(const Options& o, const csg::Geometry* g, Report& rep, Mesh* keep, SecondOrder* keep_so = nullptr);

}  // namespace mg::app
