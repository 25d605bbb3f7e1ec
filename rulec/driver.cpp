#include "rulec/driver.h"

namespace rulec {

bool Driver::parse(const std::string& text) {
  file = FileDecl{};
  file_name_ = diag_.file();
  location.initialize(&file_name_);
  const int before = diag_.errors();
  scan_begin(text);
  RuleParser parser(*this);
  int rc = 1;
  try {
    rc = parser.parse();
  } catch (...) {
    scan_end();
    throw;
  }
  scan_end();
  return rc == 0 && diag_.errors() == before;
}

}  // namespace rulec
