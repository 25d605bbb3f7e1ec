// Writes NAME_rules.h: per rule, an inlined matcher that walks the rule's
// match plan with the loops unrolled and every constant in place, and the
// code that places new points and free-zone corners for a match. The
// arithmetic is the interpreter's (runtime/rules/interpreter.cpp), term by
// term in the same order, so both give bit-identical deviations; zero terms
// are left out, which changes nothing for finite coordinates.
#pragma once

#include <ostream>
#include <string>

#include "rulec/records.h"

namespace rulec {

class MatcherEmitter {
 public:
  MatcherEmitter(const RuleFileRecord& file, std::string set_name)
      : file_(file), name_(std::move(set_name)) {}
  void run(std::ostream& os);

 private:
  void emit_matcher(std::ostream& os, size_t k);
  void emit_placer(std::ostream& os, size_t k);
  const RuleFileRecord& file_;
  std::string name_;
};

}  // namespace rulec
