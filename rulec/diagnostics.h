// Every message rulec prints goes through here, in one format:
//   file:line:col: error: what is wrong
//   file:line:col: note: where the other half is
// followed by the source line and a caret, like a compiler. Errors make the
// run fail; warnings do not.
#pragma once

#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "rulec/source_loc.h"

namespace rulec {

class Diagnostics {
 public:
  Diagnostics(std::string file, std::ostream& out);

  // The source text, for the excerpt under each message (optional).
  void set_source(const std::string& text);

  void error(SrcLoc loc, const std::string& msg);
  void warning(SrcLoc loc, const std::string& msg);
  void note(SrcLoc loc, const std::string& msg);
  // A hint line without a location, after the message it belongs to.
  void hint(const std::string& msg);

  int errors() const { return errors_; }
  int warnings() const { return warnings_; }
  const std::string& file() const { return file_; }

 private:
  void emit(SrcLoc loc, const char* kind, const std::string& msg);

  std::string file_;
  std::ostream& out_;
  std::vector<std::string> lines_;
  // A rule with variants is checked once per variant; say each thing once.
  std::set<std::string> said_;
  int errors_ = 0;
  int warnings_ = 0;
};

}  // namespace rulec
