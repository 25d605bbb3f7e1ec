#include "io/text_reader.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "diag/diagnostic.h"
#include "io/io_error.h"

namespace mg::io {

TextReader TextReader::from_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError("cannot read '" + path + "': no such file or not readable");
  std::ostringstream ss;
  ss << in.rdbuf();
  return TextReader(path, ss.str());
}

TextReader::TextReader(std::string name, std::string text, char comment)
    : name_(std::move(name)), text_(std::move(text)), comment_(comment) {}

void TextReader::skip_space() {
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == '\n') {
      ++line_;
      col_ = 1;
      ++pos_;
    } else if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++col_;
      ++pos_;
    } else if (comment_ && c == comment_) {
      const size_t start = pos_ + 1;
      while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      if (keep_comments_ && start > comments_end_) {  // peek() scans a comment twice
        comments_.push_back(text_.substr(start, pos_ - start));
        comments_end_ = start;
      }
    } else {
      break;
    }
  }
}

std::string_view TextReader::next() {
  skip_space();
  tok_line_ = line_;
  tok_col_ = col_;
  size_t start = pos_;
  while (pos_ < text_.size()) {
    char c = text_[pos_];
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') break;
    ++pos_;
    ++col_;
  }
  return std::string_view(text_).substr(start, pos_ - start);
}

std::string_view TextReader::peek() {
  size_t p = pos_;
  int l = line_, c = col_, tl = tok_line_, tc = tok_col_;
  std::string_view t = next();
  pos_ = p;
  line_ = l;
  col_ = c;
  tok_line_ = tl;
  tok_col_ = tc;
  return t;
}

bool TextReader::at_end() { return peek().empty(); }


void TextReader::fail(const std::string& what) const {
  throw ParseError(name_, tok_line_, tok_col_, diag::printable(what));
}

void TextReader::fail_at(int line, int col, const std::string& what) const {
  throw ParseError(name_, line, col, diag::printable(what));
}

long long TextReader::integer(const char* what) {
  std::string_view t = next();
  if (t.empty()) fail(std::string("unexpected end of file, expected ") + what);
  long long v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail(std::string("expected ") + what + " (an integer), found '" + std::string(t) + "'");
  return v;
}

double TextReader::real(const char* what) {
  std::string_view t = next();
  if (t.empty()) fail(std::string("unexpected end of file, expected ") + what);
  double v = 0;
  auto r = std::from_chars(t.data(), t.data() + t.size(), v);
  if (r.ec != std::errc() || r.ptr != t.data() + t.size())
    fail(std::string("expected ") + what + " (a number), found '" + std::string(t) + "'");
  // from_chars accepts "nan" and "inf"; no mesh file means them.
  if (!std::isfinite(v))
    fail(std::string("expected ") + what + " (a finite number), found '" + std::string(t) + "'");
  return v;
}

long long TextReader::count(const char* what) {
  long long n = integer(what);
  if (n < 0) fail(std::string("negative ") + what + " " + std::to_string(n));
  return n;
}

void TextReader::expect(std::string_view word) {
  std::string_view t = next();
  if (t != word)
    fail("expected '" + std::string(word) + "', found " +
         (t.empty() ? std::string("end of file") : "'" + std::string(t) + "'"));
}

std::string TextReader::rest_of_line() {
  size_t start = pos_;
  while (pos_ < text_.size() && text_[pos_] != '\n') {
    ++pos_;
    ++col_;
  }
  std::string s = text_.substr(start, pos_ - start);
  size_t a = s.find_first_not_of(" \t\r");
  size_t b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace mg::io
