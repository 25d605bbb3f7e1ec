// The match plan of a rule: the order in which a matcher binds the rule's
// points to environment points, walking the front from the base element
// along shared points (section 5.2: lines "must be connected in a given
// way"). Both the interpreter and the generated matchers follow it.
#pragma once

#include "rulec/records.h"

namespace rulec {

// Fills r.plan. Check steps come as soon as a front element has all points
// bound, so that bad candidates are cut early; points on no front element
// are bound last by scanning the environment.
void make_plan(RuleRecord& r);

}  // namespace rulec
