#include "size3d/meshsize_file.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "csg/parse_error.h"
#include "diag/diagnostic.h"

namespace mg::size3d {
namespace {

// White-space separated tokens with their line and column; '#' comments.
class Tokens {
 public:
  Tokens(const std::string& text, const std::string& file) : text_(text), file_(file) {}

  [[noreturn]] void fail(int line, int col, const std::string& msg) const {
    throw csg::ParseError(diag::format(file_, line, col, msg));
  }
  // False at the end of the text.
  bool next(std::string* tok, int* line, int* col) {
    for (;;) {
      while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) advance();
      if (pos_ < text_.size() && text_[pos_] == '#') {
        while (pos_ < text_.size() && text_[pos_] != '\n') advance();
        continue;
      }
      break;
    }
    if (pos_ >= text_.size()) return false;
    *line = line_;
    *col = col_;
    tok->clear();
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_])) && text_[pos_] != '#') {
      *tok += text_[pos_];
      advance();
    }
    return true;
  }
  double number(const char* what) {
    std::string t;
    int l = 0, c = 0;
    if (!next(&t, &l, &c)) fail(line_, col_, std::string("expected ") + what + ", found the end of the file");
    errno = 0;
    char* end = nullptr;
    const double v = std::strtod(t.c_str(), &end);
    if (errno || end == t.c_str() || *end || !std::isfinite(v))
      fail(l, c, std::string("expected ") + what + " (a number), found '" + diag::printable(t) + "'");
    last_line_ = l;
    last_col_ = c;
    return v;
  }
  long count(const char* what, bool optional, bool* found) {
    std::string t;
    int l = 0, c = 0;
    *found = next(&t, &l, &c);
    if (!*found) {
      if (optional) return 0;
      fail(line_, col_, std::string("expected ") + what + ", found the end of the file");
    }
    errno = 0;
    char* end = nullptr;
    const long long v = std::strtoll(t.c_str(), &end, 10);
    if (errno || end == t.c_str() || *end || v < 0 || v > 100000000)
      fail(l, c, std::string("expected ") + what + " (an integer from 0 to 100000000), found '" +
                     diag::printable(t) + "'");
    return static_cast<long>(v);
  }
  double size() {
    const double h = number("a mesh size h");
    if (!(h > 0)) fail(last_line_, last_col_, "the mesh size h must be > 0");
    return h;
  }
  int line() const { return line_; }
  int col() const { return col_; }

 private:
  void advance() {
    if (text_[pos_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++pos_;
  }
  const std::string& text_;
  const std::string& file_;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  int last_line_ = 1, last_col_ = 1;
};

}  // namespace

MeshSizeFile parse_meshsize_file(const std::string& text, const std::string& file) {
  Tokens in(text, file);
  MeshSizeFile m;
  bool found = false;
  const long np = in.count("the number of points", false, &found);
  m.points.reserve(np);
  for (long i = 0; i < np; ++i) {
    MeshSizeFile::Point p;
    p.p.x() = in.number("x");
    p.p.y() = in.number("y");
    p.p.z() = in.number("z");
    p.h = in.size();
    m.points.push_back(p);
  }
  const long ns = in.count("the number of segments", true, &found);
  m.segments.reserve(ns);
  for (long i = 0; i < ns; ++i) {
    MeshSizeFile::Segment s;
    s.a.x() = in.number("x1");
    s.a.y() = in.number("y1");
    s.a.z() = in.number("z1");
    s.b.x() = in.number("x2");
    s.b.y() = in.number("y2");
    s.b.z() = in.number("z2");
    s.h = in.size();
    m.segments.push_back(s);
  }
  std::string t;
  int l = 0, c = 0;
  if (in.next(&t, &l, &c))
    in.fail(l, c, "unexpected '" + diag::printable(t) + "' after the " + std::to_string(ns) + " segments");
  return m;
}

MeshSizeFile read_meshsize_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw csg::ParseError(diag::format(path, 1, 1, "cannot read the mesh-size file"));
  std::ostringstream s;
  s << f.rdbuf();
  return parse_meshsize_file(s.str(), path);
}

}  // namespace mg::size3d
