// Proves, for each rule in reference position, what `rulec --check` promises
// (README, "Rule authors"): indices in range (the builder), elements
// positively oriented and of at least the stated quality, the elements
// exactly filling the region between the deleted and the new front (no hole,
// no overlap), elements and new points inside the free zone, each free-zone
// part convex and containing the base element, no two rules the same. Then
// orientation, free-zone cover and overlap again over the whole tolerance
// region of class `proof_class` (region_checker.h). Unused points are
// warnings.
#pragma once

#include "rulec/diagnostics.h"
#include "rulec/records.h"
#include "rulec/region_checker.h"

namespace rulec {

// Returns false if any error was reported.
// `region_errors`: report failures of the region proofs as errors (--check)
// rather than warnings (see check_region).
// `max_boxes`: the region proofs' budget (region_checker.h).
bool check_rules(const RuleFileRecord& file, Diagnostics& diag, bool region_errors = true,
                 int proof_class = kDefaultProofClass, long max_boxes = kDefaultMaxBoxes);

}  // namespace rulec
