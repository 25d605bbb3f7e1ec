// --order 2 in the program (issue 21): the curving of runtime/curve run as a
// stage of its own, the mesher's check of its result (every element's
// Jacobian positive at its test points) and its lines in the summary and
// the report ("second_order").
#pragma once

#include <string>

#include "app/options.h"
#include "app/report.h"
#include "app/summary.h"
#include "curve/csg_curving.h"
#include "curve/fold_repair.h"
#include "mesh/high_order.h"

namespace mg::app {

// Empty if the curved mesh passes: every element's smallest Jacobian ratio
// (mesh/high_order.h) positive; else what failed. Recomputed from so, not
// taken from the curving's counters.
std::string check_second_order(const Mesh& m, const SecondOrder& so);

// "  second order: ..." lines for the text summary.
std::string second_order_text(const Mesh& m, const curve::CurveStats& st);

inline void report_second_order(const curve::CurveStats& st, Report& rep) {
  rep.set_json("second_order", st.to_json());
}

// The "second order" stage of a CSG run (surface or volume) with
// --order 2: curves m into so (stats in cs), checks it before anything is
// written, reports it. Empty if it passed (or o.order is 1); else what
// failed, for "second order: ...".
std::string csg_second_order_stage(const Options& o, const csg::Geometry& g, const edges::EdgeSet& es, const Mesh& m,
                                   StageTimes& times, Report& rep, SecondOrder& so, curve::CurveStats& cs);

}  // namespace mg::app
