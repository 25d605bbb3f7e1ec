#include "geom2d/in2d_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "geom2d/geometry_check.h"
#include "geom2d/tokenizer.h"

namespace mg::geom2d {

namespace {

using Kind = Token::Kind;

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

// A segment as written, before curves are built (points may still merge).
struct RawSegment {
  std::string type;              // "2", "3", "4", "bsplinepoints", "discretepoints"
  std::vector<int> pts;          // point indices (into points) for 2/3/4
  std::vector<Token> pt_tokens;  // where each point reference was written
  std::vector<Vec2> coords;      // for coordinate curves
  int order = 0;
  GeomCurve c;                   // domains, flags, loc
};

class Reader {
 public:
  Reader(std::string_view text, const std::string& file) : tk_(text, file) { g_.file = file; }

  Geometry2D run() {
    const Token head = tk_.next();
    if (head.kind == Kind::End) tk_.fail(head, "empty file, expected 'splinecurves2dv2'");
    std::string h = lower(head.text);
    if (h == "splinecurves2dv2") {
      g_.grading = grading();
      read_v2();
    } else if (h == "splinecurves2dnew") {
      g_.grading = grading();
      read_counted(/*numbered=*/true);
    } else if (h == "splinecurves2d") {
      g_.grading = grading();
      read_counted(/*numbered=*/false);
    } else {
      tk_.fail(head, "unknown file type '" + head.text +
                         "', expected 'splinecurves2dv2', 'splinecurves2dnew' or 'splinecurves2d'");
    }
    build();
    return std::move(g_);
  }

 private:
  static std::string lower(std::string s) {
    for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }

  double grading() {
    const Token t = tk_.peek();
    const double v = tk_.number("the grading factor after the file type");
    if (!(v > 0)) tk_.fail(t, "the grading factor must be positive, got " + t.text);
    return v;
  }

  // ---- sections ------------------------------------------------------------

  void read_v2() {
    while (!tk_.at_end()) {
      const Token kw = tk_.next();
      const std::string k = lower(kw.text);
      if (kw.kind != Kind::Word)
        tk_.fail(kw, "expected a keyword (points, segments or materials), got '" + kw.text + "'");
      if (k == "points") {
        while (tk_.peek().kind == Kind::Number) read_point(true);
      } else if (k == "segments") {
        while (tk_.peek().kind == Kind::Number) read_segment(false);
      } else if (k == "materials") {
        while (tk_.peek().kind == Kind::Number) read_material();
      } else {
        tk_.fail(kw, "unknown keyword '" + kw.text + "'");
      }
    }
  }

  void read_counted(bool numbered) {
    const int np = count("the number of points");
    for (int i = 0; i < np; ++i) read_point(numbered);
    const int ns = count("the number of segments");
    for (int i = 0; i < ns; ++i) read_segment(!numbered);
    if (numbered && !tk_.at_end()) {
      const int nd = count("the number of materials");
      for (int i = 0; i < nd; ++i) read_material();
    }
    if (!tk_.at_end()) tk_.fail(tk_.peek(), "unexpected '" + tk_.peek().text + "' after the last section");
  }

  int count(const char* what) {
    const Token t = tk_.peek();
    const int n = tk_.integer(what);
    if (n < 0) tk_.fail(t, std::string(what) + " must not be negative");
    return n;
  }

  // ---- flags ---------------------------------------------------------------

  struct Flag {
    Token tok;
    std::string name;
    std::optional<std::string> value;
  };

  std::optional<Flag> next_flag() {
    if (tk_.peek().kind != Kind::Flag) return std::nullopt;
    Flag f{tk_.next(), "", std::nullopt};
    const std::string body = f.tok.text.substr(1);
    const auto eq = body.find('=');
    f.name = lower(body.substr(0, eq));
    if (eq != std::string::npos) f.value = body.substr(eq + 1);
    return f;
  }

  double flag_number(const Flag& f) {
    double v;
    if (!f.value || !parse_double(*f.value, v))
      tk_.fail(f.tok, "bad number in flag '" + f.tok.text + "'");
    return v;
  }
  int flag_int(const Flag& f) {
    int v;
    if (!f.value || !parse_int(*f.value, v)) tk_.fail(f.tok, "bad integer in flag '" + f.tok.text + "'");
    return v;
  }
  double flag_maxh(const Flag& f) {
    const double v = flag_number(f);
    if (!(v > 0)) tk_.fail(f.tok, "maxh must be positive, got " + *f.value);
    return v;
  }
  [[noreturn]] void unknown_flag(const Flag& f, const char* of) {
    tk_.fail(f.tok, "unknown flag '" + f.tok.text + "' for " + of);
  }

  // An old-style refinement factor: a bare number on the same line.
  std::optional<double> same_line_number() {
    if (tk_.peek().kind == Kind::Number && tk_.next_on_same_line()) return tk_.number("a refinement factor");
    return std::nullopt;
  }

  // ---- entries -------------------------------------------------------------

  void read_point(bool numbered) {
    GeomPoint p;
    const Token first = tk_.peek();
    p.loc = tk_.loc(first);
    if (numbered) {
      p.number = tk_.integer("a point number");
      if (p.number < 1) tk_.fail(first, "point numbers start at 1, got " + first.text);
      auto it = number_.find(p.number);
      if (it != number_.end()) {
        const SourceLoc& o = g_.points[it->second].loc;
        tk_.fail(first, "point " + first.text + " is defined twice (first at line " +
                            std::to_string(o.line) + ")");
      }
    } else {
      p.number = static_cast<int>(g_.points.size()) + 1;
    }
    p.x.x() = tk_.number("the x coordinate of a point");
    p.x.y() = tk_.number("the y coordinate of a point");
    if (!numbered) p.ref = tk_.number("the refinement factor of a point");
    else if (auto r = same_line_number()) p.ref = *r;
    while (auto f = next_flag()) {
      if (f->name == "maxh") p.maxh = flag_maxh(*f);
      else if (f->name == "ref") p.ref = flag_number(*f);
      else if (f->name == "hpref") p.hpref = true;
      else unknown_flag(*f, "a point");
    }
    number_[p.number] = static_cast<int>(g_.points.size());
    g_.points.push_back(std::move(p));
  }

  int point_ref() {
    const Token t = tk_.peek();
    const int nr = tk_.integer("a point number");
    auto it = number_.find(nr);
    if (it == number_.end()) tk_.fail(t, "point " + t.text + " does not exist");
    return it->second;
  }

  int domain_number(const char* what) {
    const Token t = tk_.peek();
    const int d = tk_.integer(what);
    if (d < 0) tk_.fail(t, std::string(what) + " must not be negative, got " + t.text);
    return d;
  }

  void read_segment(bool ref_required) {
    RawSegment s;
    const Token first = tk_.peek();
    s.c.loc = tk_.loc(first);
    s.c.left = domain_number("the left domain number");
    s.c.right = domain_number("the right domain number");
    const Token type = tk_.next();
    s.type = lower(type.text);
    auto pts = [&](int n) {
      for (int i = 0; i < n; ++i) {
        s.pt_tokens.push_back(tk_.peek());
        s.pts.push_back(point_ref());
      }
    };
    auto coords = [&](int n) {
      for (int i = 0; i < n; ++i) {
        Vec2 x;
        x.x() = tk_.number("an x coordinate");
        x.y() = tk_.number("a y coordinate");
        s.coords.push_back(x);
      }
    };
    if (s.type == "2") {
      pts(2);
    } else if (s.type == "3" || s.type == "4") {
      pts(3);
    } else if (s.type == "bsplinepoints") {
      const Token nt = tk_.peek();
      const int n = tk_.integer("the number of B-spline points");
      const Token ot = tk_.peek();
      s.order = tk_.integer("the B-spline order");
      if (s.order < 2 || s.order > 8) tk_.fail(ot, "B-spline order must be between 2 and 8, got " + ot.text);
      if (n < s.order) tk_.fail(nt, "a B-spline of order " + ot.text + " needs at least " + ot.text + " points, got " + nt.text);
      coords(n);
    } else if (s.type == "discretepoints") {
      const Token nt = tk_.peek();
      const int n = tk_.integer("the number of discrete points");
      if (n < 2) tk_.fail(nt, "discretepoints needs at least 2 points, got " + nt.text);
      coords(n);
    } else {
      tk_.fail(type, "unknown segment type '" + type.text +
                         "', expected 2, 3, 4, bsplinepoints or discretepoints");
    }
    if (ref_required) s.c.ref = tk_.number("the refinement factor of a segment");
    else if (auto r = same_line_number()) s.c.ref = *r;
    s.c.bc = static_cast<int>(raw_.size()) + 1;
    while (auto f = next_flag()) {
      if (f->name == "bc") s.c.bc = flag_int(*f);
      else if (f->name == "maxh") s.c.maxh = flag_maxh(*f);
      else if (f->name == "ref") s.c.ref = flag_number(*f);
      else if (f->name == "bcname" && f->value) s.c.bcname = *f->value;
      else if (f->name == "copy") s.c.copy = flag_int(*f);
      else if (f->name == "hpref") s.c.hpref_left = s.c.hpref_right = true;
      else if (f->name == "hprefleft") s.c.hpref_left = true;
      else if (f->name == "hprefright") s.c.hpref_right = true;
      else unknown_flag(*f, "a segment");
    }
    if (s.c.left == s.c.right)
      tk_.fail(first, "segment has domain " + std::to_string(s.c.left) + " on both sides");
    raw_.push_back(std::move(s));
  }

  void read_material() {
    const Token t = tk_.peek();
    const int nr = tk_.integer("a domain number");
    if (nr < 1) tk_.fail(t, "domain numbers of materials start at 1, got " + t.text);
    const Token name = tk_.next();
    if (name.kind == Kind::End || name.kind == Kind::Flag)
      tk_.fail(name, "expected the material name of domain " + t.text);
    Domain& d = domain(nr);
    if (d.has_material) tk_.fail(t, "material of domain " + t.text + " is defined twice");
    d.has_material = true;
    d.name = name.text;
    d.loc = tk_.loc(t);
    while (auto f = next_flag()) {
      if (f->name == "maxh") d.maxh = flag_maxh(*f);
      else if (f->name == "quad") d.quad = true;
      else if (f->name == "tensor") d.tensor = true;
      else if (f->name == "layer") d.layer = flag_int(*f);
      else unknown_flag(*f, "a material");
    }
  }

  Domain& domain(int nr) {
    if (static_cast<int>(g_.domains.size()) < nr) g_.domains.resize(nr);
    return g_.domains[nr - 1];
  }

  // ---- curves --------------------------------------------------------------

  void build() {
    // Points at the same place are one vertex: merge within a tolerance
    // relative to the size of the geometry.
    Vec2 lo(0, 0), hi(0, 0);
    bool first = true;
    auto grow = [&](const Vec2& x) {
      if (first) lo = hi = x, first = false;
      lo = lo.cwiseMin(x);
      hi = hi.cwiseMax(x);
    };
    for (const GeomPoint& p : g_.points) grow(p.x);
    for (const RawSegment& s : raw_)
      for (const Vec2& x : s.coords) grow(x);
    const double tol = 1e-12 * std::max((hi - lo).norm(), 1e-300);

    // Each point, in file order, is merged into the earliest point within
    // tol ("the point defined first in the file stays"). A hash grid of cell
    // tol finds the candidates in O(1): the former x-sorted sweep was
    // quadratic for points on one vertical line.
    struct CellHash {
      std::size_t operator()(const std::pair<long long, long long>& c) const {
        return std::hash<long long>()(c.first * 0x9E3779B97F4A7C15ULL ^ c.second);
      }
    };
    std::unordered_map<std::pair<long long, long long>, std::vector<int>, CellHash> grid;
    auto cell = [&](const Vec2& x) {
      return std::make_pair(static_cast<long long>(std::floor((x.x() - lo.x()) / tol)),
                            static_cast<long long>(std::floor((x.y() - lo.y()) / tol)));
    };
    // The earliest canonical point within tol of x, or -1.
    auto near = [&](const Vec2& x) {
      const auto c = cell(x);
      int best = -1;
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy) {
          auto it = grid.find({c.first + dx, c.second + dy});
          if (it == grid.end()) continue;
          for (int j : it->second)
            if ((g_.points[j].x - x).norm() <= tol && (best < 0 || j < best)) best = j;
        }
      return best;
    };
    std::vector<int> canon(g_.points.size());
    for (std::size_t i = 0; i < canon.size(); ++i) {
      const int j = near(g_.points[i].x);
      if (j >= 0) {
        canon[i] = j;
        g_.points[j].maxh = std::min(g_.points[j].maxh, g_.points[i].maxh);
      } else {
        canon[i] = static_cast<int>(i);
        grid[cell(g_.points[i].x)].push_back(static_cast<int>(i));
      }
    }
    auto vertex_at = [&](const Vec2& x, const SourceLoc& loc) {
      const int j = near(x);
      if (j >= 0) return j;
      GeomPoint p;
      p.x = x;
      p.loc = loc;
      g_.points.push_back(p);
      const int id = static_cast<int>(g_.points.size()) - 1;
      grid[cell(x)].push_back(id);
      return id;
    };

    for (RawSegment& s : raw_) {
      GeomCurve c = s.c;
      for (int& i : s.pts) i = canon[i];
      auto X = [&](int k) { return g_.points[s.pts[k]].x; };
      const SourceLoc& at = c.loc;
      if (s.type == "2") {
        c.v0 = s.pts[0];
        c.v1 = s.pts[1];
        c.curve = Curve::line(X(0), X(1));
      } else if (s.type == "3") {
        c.v0 = s.pts[0];
        c.v1 = s.pts[2];
        if (s.pts[1] == s.pts[0] || s.pts[1] == s.pts[2])
          tk_.fail(s.pt_tokens[1], "the control point of a spline must differ from its end points");
        c.curve = Curve::spline3(X(0), X(1), X(2));
      } else if (s.type == "4") {
        c.v0 = s.pts[0];
        c.v1 = s.pts[2];
        const double r1 = (X(0) - X(1)).norm(), r3 = (X(2) - X(1)).norm();
        if (r1 == 0) tk_.fail(s.pt_tokens[1], "the centre of an arc must differ from its start point");
        if (std::abs(r1 - r3) > 1e-8 * r1)
          tk_.fail(s.pt_tokens[2], "the end point of an arc is at distance " + fmt(r3) +
                                       " from the centre, the start point at " + fmt(r1));
        // the end is put on the circle exactly; the vertex keeps its coordinates
        c.curve = Curve::circle_arc(X(0), X(1), X(2));
      } else {
        c.v0 = vertex_at(s.coords.front(), at);
        c.v1 = vertex_at(s.coords.back(), at);
        // snap the ends to the vertices so that curves join bit for bit
        s.coords.front() = g_.points[c.v0].x;
        s.coords.back() = g_.points[c.v1].x;
        c.curve = s.type == "bsplinepoints" ? Curve::bspline(s.coords, s.order) : Curve::polyline(s.coords);
      }
      if (c.v0 == c.v1 && c.curve.kind() != CurveKind::BSpline && c.curve.kind() != CurveKind::Polyline)
        throw InputError(at, "segment starts and ends at the same point");
      if (c.v0 == c.v1 && c.curve.length() == 0) throw InputError(at, "segment has zero length");
      for (int d : {c.left, c.right})
        if (d > 0) domain(d);
      g_.curves.push_back(std::move(c));
    }
    if (g_.curves.empty()) throw InputError({g_.file, 1, 1}, "the geometry has no segments");
  }

  Tokenizer tk_;
  Geometry2D g_;
  std::map<int, int> number_;  // point number -> index
  std::vector<RawSegment> raw_;
};

}  // namespace

Geometry2D parse_in2d(std::string_view text, const std::string& file, const ReadOptions& opt) {
  Geometry2D g = Reader(text, file).run();
  if (opt.check) check_geometry(g);
  return g;
}

Geometry2D read_in2d(const std::string& path, const ReadOptions& opt) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 1, 1}, "cannot open the file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_in2d(ss.str(), path, opt);
}

}  // namespace mg::geom2d
