// Writes NAME_rules.cpp: the constexpr tables of every rule (coordinates,
// tolerance matrices, topology, displacement matrices, match plans) and the
// RuleSet that binds them to the generated matchers of NAME_rules.h.
#pragma once

#include <ostream>
#include <string>

#include "rulec/records.h"

namespace rulec {

class TableEmitter {
 public:
  TableEmitter(const RuleFileRecord& file, std::string set_name)
      : file_(file), name_(std::move(set_name)) {}
  void run(std::ostream& os);

 private:
  void emit_rule_data(std::ostream& os, size_t k);
  const RuleFileRecord& file_;
  std::string name_;
};

}  // namespace rulec
