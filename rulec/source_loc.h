// A position in a rule file: 1-based line and column, as diagnostics print it.
#pragma once

namespace rulec {

struct SrcLoc {
  int line = 0;
  int col = 0;
};

}  // namespace rulec
