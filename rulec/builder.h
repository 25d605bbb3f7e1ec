// Turns a parsed rule file into resolved records: evaluates every expression
// once per rule variant, resolves point references and checks everything
// that is a matter of form (sizes, names, sections). Geometry is the
// checker's job (checker.h).
#pragma once

#include "rulec/ast.h"
#include "rulec/diagnostics.h"
#include "rulec/records.h"

namespace rulec {

// Returns false if any error was reported; `out` then holds the rules that
// were built without error.
bool build_records(const FileDecl& file, Diagnostics& diag, RuleFileRecord& out);

}  // namespace rulec
