// What the front step knows of its rule set before any step (issue 18):
// which rules are twins (their matches give the same candidates), and how
// far the rules reach in each quality class (the environment need not
// extend further). Pure functions of the compiled tables (rule_table.h).
#pragma once

#include <vector>

#include "rules/rule_table.h"

namespace mg::front3d {

// Per rule: an earlier rule of no higher penalty that places exactly what
// it places (the same points, front, new points, tets and zone parts: rule
// variants that differ only in tolerances or penalty), or -1.
std::vector<int> rule_twins(const rules::RuleSet& set);

// The box (reference coordinates) that every point a rule of `set` binds in
// quality class c, and every new point and zone corner it places there,
// lies in; false if some rule can reach arbitrarily far.
bool class_reach(const rules::RuleSet& set, int c, double* lo, double* hi);

}  // namespace mg::front3d
