#include "rulec/diagnostics.h"

#include <ostream>

namespace rulec {

Diagnostics::Diagnostics(std::string file, std::ostream& out) : file_(std::move(file)), out_(out) {}

void Diagnostics::set_source(const std::string& text) {
  lines_.clear();
  std::string cur;
  for (char c : text) {
    if (c == '\n') {
      lines_.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  lines_.push_back(cur);
}

void Diagnostics::emit(SrcLoc loc, const char* kind, const std::string& msg) {
  const std::string key = std::to_string(loc.line) + ":" + std::to_string(loc.col) + kind + msg;
  if (!said_.insert(key).second) return;
  out_ << file_;
  if (loc.line > 0) out_ << ':' << loc.line << ':' << loc.col;
  out_ << ": " << kind << ": " << msg << '\n';
  if (loc.line > 0 && loc.line <= static_cast<int>(lines_.size())) {
    const std::string& l = lines_[loc.line - 1];
    out_ << "  " << l << '\n' << "  ";
    for (int i = 1; i < loc.col && i <= static_cast<int>(l.size()); ++i)
      out_ << (l[i - 1] == '\t' ? '\t' : ' ');
    out_ << "^\n";
  }
}

void Diagnostics::error(SrcLoc loc, const std::string& msg) {
  ++errors_;
  emit(loc, "error", msg);
}

void Diagnostics::warning(SrcLoc loc, const std::string& msg) {
  ++warnings_;
  emit(loc, "warning", msg);
}

void Diagnostics::note(SrcLoc loc, const std::string& msg) { emit(loc, "note", msg); }

void Diagnostics::hint(const std::string& msg) { out_ << "  hint: " << msg << '\n'; }

}  // namespace rulec
