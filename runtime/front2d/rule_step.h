// One step of the advancing front in reference position (sections 5.1 and
// 5.2), independent of the plane: match every rule, place the new points and
// free-zone corners, test the free zone exactly, score, keep the best.
//
// The caller builds the Environment (points 0,1 = base, face 0 = base) in
// reference coordinates and supplies a Validator that checks a candidate in
// its own (real) coordinates; the plane mesher checks the new triangles
// there with exact predicates.
#pragma once

#include "rules/environment.h"
#include "rules/rule_table.h"

namespace mg::front2d {

struct Candidate {
  int rule = -1;
  rules::Match match;
  double new_points[rules::kMaxNewPoints * 2];  // reference coordinates
  double score = 0;
};

class Validator {
 public:
  virtual ~Validator() = default;
  // True iff the candidate's elements are acceptable in real coordinates.
  virtual bool accept(const rules::Rule& rule, const Candidate& c) = 0;
};

struct StepOptions {
  bool interpret = false;       // table interpreter instead of generated matchers
  double quality_weight = 3.0;  // w in score = penalty + w * sum(1/q - 1)
  // Everything the rule touches (new points, free-zone corners) must lie in
  // the disc of this radius (reference units) around the base midpoint: the
  // environment was gathered for it.
  double reach = 3.0;
  // Reject a match whose worst triangle has shape q below this floor (the
  // caller lowers it with the quality class).
  double min_shape = 0.0;
  // Collect the matches that pass the cheap filters (reach, shape floor),
  // then run the exact free-zone test and the validator in order of
  // increasing score, stopping at the first that passes. The winner is the
  // same as testing each match that beats the best so far in plan order
  // (both give the lowest score, ties to the first in plan order), with
  // fewer exact tests; it assumes the validator has no side effects (the
  // plane mesher's has none).
  bool lazy_tests = false;
};

struct StepStats {
  long long matches = 0;        // matches the matchers delivered
  long long zone_rejects = 0;   // failed the free-zone test
  long long real_rejects = 0;   // failed the validator
};

// Finds the best applicable rule of `set` for quality class `cls`.
// Score (lower is better): rule penalty + w * sum over its triangles of
// (1/q - 1), q = 4 sqrt(3) A / sum l^2 in reference coordinates (1 for the
// equilateral triangle). Ties keep the first in rule/plan order, so the
// result is deterministic and the same for both matcher modes.
bool best_rule(const rules::RuleSet& set, const rules::Environment& env, int cls,
               const StepOptions& opt, Validator& validator, Candidate& best, StepStats& stats);

// The free-zone test of section 5.2, exact on the given coordinates: no
// environment point other than the match's own lies inside or on the convex
// hull of the corrected zone (each part), and no environment face other than
// the rule's front lines meets a part's interior. `zone` holds the corrected
// corners (rule.ncorners()*2).
bool free_zone_clear(const rules::Rule& rule, const rules::Match& m, const double* zone,
                     const rules::Environment& env);

// Shape quality 4 sqrt(3) A / sum l^2 of a triangle (signed by orientation).
double triangle_shape(const double* a, const double* b, const double* c);

}  // namespace mg::front2d
