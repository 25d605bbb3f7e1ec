// The table-driven rule interpreter: the reference the generated matchers
// are held against (tests/rules), and what `mesher --interpret` runs.
//
// It walks a rule's match plan (rule_table.h) recursively. The generated
// matchers unroll exactly the same walk, with the same arithmetic in the
// same order, so both deliver the same matches in the same order with
// bit-identical deviations.
#pragma once

#include "rules/environment.h"
#include "rules/rule_table.h"

namespace mg::rules {

// Enumerates the matches of rule `r` of `set` in `env` for the given quality
// class (>= 1), calling sink.on_match for each, until it returns true.
// Returns true iff the sink stopped the enumeration.
bool interpret_match(const RuleSet& set, int r, const Environment& env, int quality_class,
                     MatchSink& sink);

// New points (nnew*dim) and free-zone corners (ncorners*dim) of a match.
void interpret_place(const Rule& rule, const double* dev, double* new_points, double* zone);

// Tolerance scale of a rule in a quality class: 1 + widen*(class-1).
inline double tolerance_scale(const Rule& rule, int quality_class) {
  return 1.0 + rule.widen * (quality_class - 1);
}

}  // namespace mg::rules
