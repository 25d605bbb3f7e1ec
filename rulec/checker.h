// Proves, for each rule in reference position, what `rulec --check` promises
// (README, "Rule authors"): indices in range (the builder), elements
// positively oriented and of at least the stated quality, the elements
// exactly filling the region between the deleted and the new front (no hole,
// no overlap), elements and new points inside the free zone, each free-zone
// part convex and containing the base element, no two rules the same.
// Unused points are warnings.
#pragma once

#include "rulec/diagnostics.h"
#include "rulec/records.h"

namespace rulec {

// Returns false if any error was reported.
bool check_rules(const RuleFileRecord& file, Diagnostics& diag);

}  // namespace rulec
