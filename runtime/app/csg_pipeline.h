// CSG geometry (.geo, algebraic3d) through the stages that exist (issue 4):
// special points (paper section 3) and edges (section 4), stopping after
// --stage points or --stage edges. Writes the -o .vtu files (special points
// as vertex cells, edge segments as line cells) and fills the report.
#pragma once

#include "app/options.h"
#include "app/report.h"

namespace mg::app {

// Returns the exit status: 0 done, 1 an edge could not be followed, 2 bad
// usage (no output, an output that is not .vtu). Throws csg::ParseError
// for a bad geometry file and io::IoError for an unwritable output.
int run_csg(const Options& o, Report& rep);

}  // namespace mg::app
