// The parsing driver (Bison calc++ style): owns the file name, the location
// the scanner advances, and the syntax tree the parser builds.
#pragma once

#include <string>

#include "rule_parser.hpp"
#include "rulec/ast.h"
#include "rulec/diagnostics.h"

#define YY_DECL rulec::RuleParser::symbol_type rulelex_lex(rulec::Driver& drv)
YY_DECL;

namespace rulec {

class Driver {
 public:
  explicit Driver(Diagnostics& diag) : diag_(diag) {}

  // Parses `text` (the contents of diag.file()). Returns false after a
  // syntax error (already reported); `file` then holds what was read.
  bool parse(const std::string& text);

  void error(SrcLoc loc, const std::string& msg) { diag_.error(loc, msg); }

  FileDecl file;
  ::rulec::location location;

 private:
  friend RuleParser::symbol_type(::rulelex_lex)(Driver& drv);
  void scan_begin(const std::string& text);
  void scan_end();

  Diagnostics& diag_;
  std::string file_name_;
  void* buffer_ = nullptr;
};

}  // namespace rulec
