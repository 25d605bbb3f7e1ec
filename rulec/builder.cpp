#include "rulec/builder.h"

#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "rules/rule_table.h"

namespace rulec {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

struct Scope {
  const std::map<std::string, double>* constants = nullptr;
  const std::map<std::string, double>* params = nullptr;
  const char* variant = nullptr;
};

class RuleBuilder {
 public:
  RuleBuilder(Diagnostics& diag, int dim) : diag_(diag), dim_(dim) {}

  std::optional<double> eval(const ExprPtr& e, const Scope& sc) {
    switch (e->kind) {
      case Expr::Number:
        return e->value;
      case Expr::Name: {
        if (sc.params) {
          auto it = sc.params->find(e->name);
          if (it != sc.params->end()) return it->second;
        }
        auto it = sc.constants->find(e->name);
        if (it != sc.constants->end()) return it->second;
        if (e->name == "pi") return M_PI;
        std::string msg = "unknown name '" + e->name + "'";
        if (sc.variant) msg += " in variant '" + std::string(sc.variant) + "'";
        diag_.error(e->loc, msg);
        diag_.hint("names are constants ('const NAME = ...;'), variant parameters, or pi");
        return std::nullopt;
      }
      case Expr::Neg: {
        auto a = eval(e->a, sc);
        if (!a) return a;
        return -*a;
      }
      case Expr::Call: {
        auto a = eval(e->a, sc);
        if (!a) return a;
        static const std::map<std::string, double (*)(double)> fns = {
            {"sqrt", [](double x) { return std::sqrt(x); }},
            {"sin", [](double x) { return std::sin(x); }},
            {"cos", [](double x) { return std::cos(x); }},
            {"tan", [](double x) { return std::tan(x); }},
            {"asin", [](double x) { return std::asin(x); }},
            {"acos", [](double x) { return std::acos(x); }},
            {"atan", [](double x) { return std::atan(x); }},
            {"abs", [](double x) { return std::fabs(x); }},
            {"deg", [](double x) { return x * M_PI / 180.0; }},
        };
        auto it = fns.find(e->name);
        if (it == fns.end()) {
          diag_.error(e->loc, "unknown function '" + e->name + "'");
          diag_.hint("functions: sqrt sin cos tan asin acos atan abs deg (degrees to radians)");
          return std::nullopt;
        }
        double v = it->second(*a);
        if (!std::isfinite(v)) {
          diag_.error(e->loc, e->name + "(" + fmt(*a) + ") is not a finite number");
          return std::nullopt;
        }
        return v;
      }
      default: {
        auto a = eval(e->a, sc);
        auto b = eval(e->b, sc);
        if (!a || !b) return std::nullopt;
        double v = 0;
        switch (e->kind) {
          case Expr::Add: v = *a + *b; break;
          case Expr::Sub: v = *a - *b; break;
          case Expr::Mul: v = *a * *b; break;
          default:
            if (*b == 0) {
              diag_.error(e->loc, "division by zero");
              return std::nullopt;
            }
            v = *a / *b;
        }
        if (!std::isfinite(v)) {
          diag_.error(e->loc, "the result is not a finite number");
          return std::nullopt;
        }
        return v;
      }
    }
  }

  // Builds one variant of a rule. Returns false on error.
  bool build(const RuleDecl& r, const Scope& sc, const std::map<std::string, double>& defaults,
             RuleRecord& out) {
    const int before = diag_.errors();
    out.loc = r.loc;
    out.dim = dim_;
    out.description = r.description;
    out.widen = defaults.count("widen") ? defaults.at("widen") : 0.0;
    out.min_quality = defaults.count("minquality") ? defaults.at("minquality") : 0.0;
    settings(r, sc, out);
    sections(r);
    // Names first, so that references may point forward (newfront before new).
    names_.clear();
    for (const PointDecl& p : r.points) declare(p, static_cast<int>(names_.size()));
    nmapped_ = static_cast<int>(r.points.size());
    for (const PointDecl& p : r.newpoints) declare(p, static_cast<int>(names_.size()));
    nall_ = static_cast<int>(r.points.size() + r.newpoints.size());

    if (nmapped_ < dim_) {
      diag_.error(r.loc, "rule '" + out.name + "' maps " + std::to_string(nmapped_) +
                             " points; the base element alone has " + std::to_string(dim_));
      return false;
    }
    if (nmapped_ > mg::rules::kMaxPoints) {
      diag_.error(r.points[mg::rules::kMaxPoints].loc,
                  "too many mapped points (at most " + std::to_string(mg::rules::kMaxPoints) + ")");
      return false;
    }
    if (nall_ - nmapped_ > mg::rules::kMaxNewPoints) {
      diag_.error(r.newpoints[mg::rules::kMaxNewPoints].loc,
                  "too many new points (at most " + std::to_string(mg::rules::kMaxNewPoints) + ")");
      return false;
    }
    for (const PointDecl& p : r.points) mapped_point(p, sc, out);
    for (const PointDecl& p : r.newpoints) new_point(p, sc, out);
    for (const FrontDecl& f : r.front) front(f, /*is_new=*/false, out.front);
    for (const FrontDecl& f : r.newfront) front(f, /*is_new=*/true, out.newfront);
    for (const ElemDecl& e : r.elements) element(e, out);
    int ncorners = 0;
    for (const ZoneDecl& z : r.zones) {
      Zone zone;
      zone.loc = z.loc;
      for (const PosExpr& c : z.corners) {
        LinearPos lp;
        if (position(c, sc, "free-zone corner", lp)) zone.corners.push_back(lp);
        if (++ncorners == mg::rules::kMaxZoneCorners + 1)
          diag_.error(c.loc, "too many free-zone corners (at most " +
                                 std::to_string(mg::rules::kMaxZoneCorners) + ")");
      }
      out.zones.push_back(std::move(zone));
    }
    if (diag_.errors() == before) base_element(out);
    return diag_.errors() == before;
  }

 private:
  void settings(const RuleDecl& r, const Scope& sc, RuleRecord& out) {
    std::map<std::string, SrcLoc> seen;
    for (const Setting& s : r.settings) {
      if (seen.count(s.key)) {
        diag_.error(s.loc, "'" + s.key + "' given twice in rule '" + r.name + "'");
        diag_.note(seen[s.key], "first given here");
        continue;
      }
      seen[s.key] = s.loc;
      auto v = eval(s.value, sc);
      if (!v) continue;
      if (s.key == "penalty") {
        if (*v < 0) diag_.error(s.value->loc, "penalty must be >= 0, not " + fmt(*v));
        out.penalty = *v;
      } else if (s.key == "widen") {
        if (*v < 0) diag_.error(s.value->loc, "widen must be >= 0, not " + fmt(*v));
        out.widen = *v;
      } else if (s.key == "minclass") {
        if (*v < 1 || *v != std::floor(*v) || *v > 1000)
          diag_.error(s.value->loc, "minclass must be an integer from 1 to 1000, not " + fmt(*v));
        out.min_class = static_cast<int>(*v);
      } else if (s.key == "minquality") {
        if (!(*v > 0 && *v <= 1))
          diag_.error(s.value->loc, "minquality must be in (0, 1], not " + fmt(*v));
        out.min_quality = *v;
      }
    }
    if (!seen.count("penalty")) {
      diag_.error(r.loc, "rule '" + r.name + "' has no penalty");
      diag_.hint("add 'penalty N;': lower penalties are preferred when several rules apply");
    }
  }

  void sections(const RuleDecl& r) {
    std::map<std::string, SrcLoc> seen;
    for (const auto& [name, loc] : r.sections) {
      if (name != "freezone" && seen.count(name)) {
        diag_.error(loc, "second '" + name + "' section in rule '" + r.name + "'");
        diag_.note(seen[name], "first '" + name + "' section is here");
      }
      seen.emplace(name, loc);
    }
    for (const char* need : {"points", "front", "elements", "freezone"})
      if (!seen.count(need)) diag_.error(r.loc, "rule '" + r.name + "' has no '" + need + "' section");
  }

  void declare(const PointDecl& p, int index) {
    names_.push_back(p.name);
    if (p.name.empty()) return;
    for (int i = 0; i < index; ++i)
      if (names_[i] == p.name) {
        diag_.error(p.loc, "redefinition of point '" + p.name + "'");
        return;
      }
  }

  // Resolves a point reference; returns -1 after reporting an error.
  int resolve(const PointRef& ref) {
    if (ref.name.empty()) {
      if (ref.index < 1 || ref.index > nall_) {
        diag_.error(ref.loc, "point index " + std::to_string(ref.index) +
                                 " out of range: the rule has " + std::to_string(nall_) + " points");
        return -1;
      }
      return ref.index - 1;
    }
    for (int i = 0; i < nall_; ++i)
      if (names_[i] == ref.name) return i;
    diag_.error(ref.loc, "unknown point '" + ref.name + "'");
    return -1;
  }

  bool tuple(const std::vector<ExprPtr>& coords, SrcLoc loc, const Scope& sc, const char* what,
             double* out) {
    if (static_cast<int>(coords.size()) != dim_) {
      diag_.error(loc, std::string(what) + " has " + std::to_string(coords.size()) +
                           " coordinates; a dimension " + std::to_string(dim_) + " rule needs " +
                           std::to_string(dim_));
      return false;
    }
    bool ok = true;
    for (int i = 0; i < dim_; ++i) {
      auto v = eval(coords[i], sc);
      if (v) out[i] = *v + 0.0;  // + 0.0: no negative zeros in the tables
      ok &= v.has_value();
    }
    return ok;
  }

  bool matrix(const MatrixLit& m, const Scope& sc, const char* what, double* out) {
    const int rows = static_cast<int>(m.rows.size());
    bool square = rows == dim_;
    for (const auto& row : m.rows) square &= static_cast<int>(row.size()) == dim_;
    if (!square) {
      std::string got = std::to_string(rows) + "x" +
                        std::to_string(m.rows.empty() ? 0 : m.rows[0].size());
      for (const auto& row : m.rows)
        if (row.size() != m.rows[0].size()) got = "ragged";
      diag_.error(m.loc, std::string(what) + " must be " + std::to_string(dim_) + "x" +
                             std::to_string(dim_) + " in a dimension " + std::to_string(dim_) +
                             " rule, not " + got);
      return false;
    }
    bool ok = true;
    for (int i = 0; i < dim_; ++i)
      for (int j = 0; j < dim_; ++j) {
        auto v = eval(m.rows[i][j], sc);
        if (v) out[i * dim_ + j] = *v + 0.0;
        ok &= v.has_value();
      }
    return ok;
  }

  bool position(const PosExpr& p, const Scope& sc, const char* what, LinearPos& out) {
    out.loc = p.loc;
    out.disp.assign(dim_ * nmapped_ * dim_, 0.0);
    bool ok = tuple(p.coords, p.loc, sc, what, out.ref);
    const int cols = nmapped_ * dim_;
    for (const DevTerm& t : p.terms) {
      int q = resolve(t.point);
      if (q < 0) {
        ok = false;
        continue;
      }
      if (q >= nmapped_) {
        diag_.error(t.point.loc, "dev() takes a mapped point; '" + names_[q] +
                                     (names_[q].empty() ? std::to_string(q + 1) : "") +
                                     "' is a new point");
        ok = false;
        continue;
      }
      double m[9] = {0};
      if (t.matrix) {
        if (!matrix(*t.matrix, sc, "a displacement matrix", m)) {
          ok = false;
          continue;
        }
      } else {
        double s = 1.0;
        if (t.scalar) {
          auto v = eval(t.scalar, sc);
          if (!v) {
            ok = false;
            continue;
          }
          s = *v;
        }
        for (int i = 0; i < dim_; ++i) m[i * dim_ + i] = s;
      }
      if (q == 0)
        diag_.warning(t.loc, "dev() of the base's first point is always zero: the transformation "
                             "puts it at the origin");
      const double sign = t.negate ? -1.0 : 1.0;
      for (int i = 0; i < dim_; ++i)
        for (int j = 0; j < dim_; ++j) out.disp[i * cols + q * dim_ + j] += sign * m[i * dim_ + j];
    }
    for (double& d : out.disp) d += 0.0;
    return ok;
  }

  void mapped_point(const PointDecl& p, const Scope& sc, RuleRecord& out) {
    MappedPoint mp;
    mp.loc = p.loc;
    mp.name = p.name;
    tuple(p.pos.coords, p.pos.loc, sc, "a point", mp.ref);
    if (!p.pos.terms.empty())
      diag_.error(p.pos.terms[0].loc,
                  "a mapped point is given by its reference position only; dev() belongs to new "
                  "points and free-zone corners");
    tolerance(p.tol, sc, mp);
    // Without a tolerance a point would match anywhere: only the base
    // element's points, fixed by the transformation, may go without.
    if (p.tol.kind == TolSpec::None && static_cast<int>(out.points.size()) >= dim_) {
      diag_.error(p.loc, "mapped point " + (p.name.empty() ? std::to_string(out.points.size() + 1)
                                                             : "'" + p.name + "'") +
                             " needs a tolerance");
      diag_.hint("add 'tol R' (a circle/sphere), 'tol [matrix]' or 'tol axes (u) r1, (v) r2'");
    }
    out.points.push_back(mp);
  }

  void tolerance(const TolSpec& t, const Scope& sc, MappedPoint& mp) {
    double* m = mp.tol;
    switch (t.kind) {
      case TolSpec::None:
        return;
      case TolSpec::Radius: {
        auto r = eval(t.radius, sc);
        if (!r) return;
        if (!(*r > 0)) {
          diag_.error(t.radius->loc, "tolerance radius must be > 0, not " + fmt(*r));
          return;
        }
        for (int i = 0; i < dim_; ++i) m[i * dim_ + i] = 1.0 / (*r * *r);
        break;
      }
      case TolSpec::Matrix:
        if (!matrix(t.matrix, sc, "a tolerance matrix", m)) return;
        break;
      case TolSpec::Axes: {
        if (static_cast<int>(t.axes.size()) != dim_) {
          diag_.error(t.loc, "tolerance axes: " + std::to_string(t.axes.size()) +
                                 " given, a dimension " + std::to_string(dim_) + " rule needs " +
                                 std::to_string(dim_));
          return;
        }
        double u[3][3];
        for (int a = 0; a < dim_; ++a) {
          if (!tuple(t.axes[a], t.loc, sc, "a tolerance axis", u[a])) return;
          double n = 0;
          for (int i = 0; i < dim_; ++i) n += u[a][i] * u[a][i];
          n = std::sqrt(n);
          if (n == 0) {
            diag_.error(t.loc, "tolerance axis " + std::to_string(a + 1) + " is the zero vector");
            return;
          }
          for (int i = 0; i < dim_; ++i) u[a][i] /= n;
          auto r = eval(t.axis_radii[a], sc);
          if (!r) return;
          if (!(*r > 0)) {
            diag_.error(t.axis_radii[a]->loc, "tolerance radius must be > 0, not " + fmt(*r));
            return;
          }
          for (int b = 0; b < a; ++b) {
            double dot = 0;
            for (int i = 0; i < dim_; ++i) dot += u[a][i] * u[b][i];
            if (std::fabs(dot) > 1e-9) {
              diag_.error(t.loc, "tolerance axes " + std::to_string(b + 1) + " and " +
                                     std::to_string(a + 1) + " are not orthogonal");
              return;
            }
          }
          // M = sum_a u_a u_a^T / r_a^2
          for (int i = 0; i < dim_; ++i)
            for (int j = 0; j < dim_; ++j) m[i * dim_ + j] += u[a][i] * u[a][j] / (*r * *r);
        }
        break;
      }
    }
    // Symmetric positive definite: Sylvester's criterion on leading minors.
    for (int i = 0; i < dim_; ++i)
      for (int j = 0; j < i; ++j)
        if (std::fabs(m[i * dim_ + j] - m[j * dim_ + i]) > 1e-12 * (1 + std::fabs(m[i * dim_ + j]))) {
          diag_.error(t.loc, "tolerance matrix is not symmetric");
          return;
        }
    double d1 = m[0];
    double d2 = dim_ >= 2 ? m[0] * m[dim_ + 1] - m[1] * m[dim_] : 1;
    double d3 = 1;
    if (dim_ == 3)
      d3 = m[0] * (m[4] * m[8] - m[5] * m[7]) - m[1] * (m[3] * m[8] - m[5] * m[6]) +
           m[2] * (m[3] * m[7] - m[4] * m[6]);
    if (!(d1 > 0 && d2 > 0 && d3 > 0)) {
      diag_.error(t.loc, "tolerance matrix is not positive definite");
      diag_.hint("the region is {d : d^T M d <= 1}; M must describe an ellipse (ellipsoid)");
      return;
    }
    for (int i = 0; i < dim_ * dim_; ++i) m[i] += 0.0;
    mp.has_tol = true;
  }

  void new_point(const PointDecl& p, const Scope& sc, RuleRecord& out) {
    NewPoint np;
    np.loc = p.loc;
    np.name = p.name;
    position(p.pos, sc, "a new point", np.pos);
    if (p.tol.kind != TolSpec::None)
      diag_.error(p.tol.loc, "a new point has no tolerance; tolerances belong to mapped points");
    out.newpoints.push_back(np);
  }

  bool distinct(const std::vector<PointRef>& refs, const int* idx, int n) {
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < i; ++j)
        if (idx[i] == idx[j]) {
          diag_.error(refs[i].loc, "point used twice in one " +
                                       std::string(n == dim_ ? (dim_ == 2 ? "line" : "face")
                                                             : "element"));
          return false;
        }
    return true;
  }

  void front(const FrontDecl& f, bool is_new, std::vector<FrontElem>& out) {
    const char* what = dim_ == 2 ? "front line" : "front face";
    if (static_cast<int>(f.pts.size()) != dim_) {
      diag_.error(f.loc, std::string("a ") + what + " has " + std::to_string(dim_) +
                             " points, not " + std::to_string(f.pts.size()));
      return;
    }
    FrontElem fe;
    fe.loc = f.loc;
    bool ok = true;
    for (int i = 0; i < dim_; ++i) {
      fe.pts[i] = resolve(f.pts[i]);
      ok &= fe.pts[i] >= 0;
      if (!is_new && fe.pts[i] >= nmapped_) {
        diag_.error(f.pts[i].loc, std::string("the old ") + what +
                                      " refers to a new point; old front elements connect mapped points");
        ok = false;
      }
    }
    if (!ok || !distinct(f.pts, fe.pts, dim_)) return;
    if (is_new && f.flag != FrontDecl::Unspecified) {
      diag_.error(f.loc, "'delete' and 'keep' mark old front elements; new ones take neither");
      return;
    }
    if (!is_new && f.flag == FrontDecl::Unspecified) {
      diag_.error(f.loc, std::string("say whether this ") + what + " is deleted or kept");
      diag_.hint("end it with 'delete' (the rule consumes it) or 'keep' (a catalyst)");
      return;
    }
    fe.deleted = f.flag != FrontDecl::Keep;
    out.push_back(fe);
  }

  void element(const ElemDecl& e, RuleRecord& out) {
    if (static_cast<int>(e.pts.size()) != dim_ + 1) {
      diag_.error(e.loc, std::string("a ") + (dim_ == 2 ? "triangle" : "tetrahedron") + " has " +
                             std::to_string(dim_ + 1) + " points, not " +
                             std::to_string(e.pts.size()));
      return;
    }
    Element el;
    el.loc = e.loc;
    for (int i = 0; i <= dim_; ++i)
      if ((el.pts[i] = resolve(e.pts[i])) < 0) return;
    if (distinct(e.pts, el.pts, dim_ + 1)) out.elements.push_back(el);
  }

  // The base element (section 5.2): the first front element, made of the
  // first dim points, in reference position, deleted.
  void base_element(RuleRecord& out) {
    static const double base[3][3] = {{0, 0, 0}, {1, 0, 0}, {0.5, 0.86602540378443864676, 0}};
    for (int p = 0; p < dim_; ++p)
      for (int i = 0; i < dim_; ++i)
        if (std::fabs(out.points[p].ref[i] - base[p][i]) > 1e-12) {
          std::string pos = "(0, 0)";
          if (dim_ == 2 && p == 1) pos = "(1, 0)";
          if (dim_ == 3) pos = p == 0 ? "(0, 0, 0)" : p == 1 ? "(1, 0, 0)" : "(0.5, sqrt(3)/2, 0)";
          diag_.error(out.points[p].loc, "base point " + std::to_string(p + 1) +
                                             " must be at its reference position " + pos);
          return;
        }
    bool ok = !out.front.empty() && out.front[0].deleted;
    for (int i = 0; ok && i < dim_; ++i) ok = out.front[0].pts[i] == i;
    if (!ok) {
      SrcLoc at = out.front.empty() ? out.loc : out.front[0].loc;
      diag_.error(at, std::string("the first front element must be the base ") +
                          (dim_ == 2 ? "line: the first 2 points, in order, marked delete"
                                     : "face: the first 3 points, in order, marked delete"));
    }
  }

  Diagnostics& diag_;
  int dim_;
  std::vector<std::string> names_;
  int nmapped_ = 0;
  int nall_ = 0;
};

}  // namespace

bool build_records(const FileDecl& file, Diagnostics& diag, RuleFileRecord& out) {
  const int before = diag.errors();
  out.dim = file.dimension;
  if (file.dimension == 0) {
    diag.error({1, 1}, "missing 'dimension 2;' or 'dimension 3;'");
    return false;
  }
  if (file.dimension != 2 && file.dimension != 3) {
    diag.error(file.dim_loc, "dimension must be 2 (triangles) or 3 (tetrahedra), not " +
                                 std::to_string(file.dimension));
    return false;
  }
  RuleBuilder b(diag, file.dimension);
  std::map<std::string, double> constants;
  std::map<std::string, SrcLoc> const_loc;
  Scope global;
  global.constants = &constants;
  for (const Assignment& c : file.constants) {
    if (constants.count(c.name) || c.name == "pi") {
      diag.error(c.loc, "redefinition of constant '" + c.name + "'");
      if (const_loc.count(c.name)) diag.note(const_loc[c.name], "previous definition is here");
      continue;
    }
    if (auto v = b.eval(c.value, global)) {
      constants[c.name] = *v;
      const_loc[c.name] = c.loc;
    }
  }
  std::map<std::string, double> defaults;
  for (const Setting& s : file.defaults)
    if (auto v = b.eval(s.value, global)) defaults[s.key] = *v;

  std::map<std::string, SrcLoc> rule_loc;
  for (const RuleDecl& r : file.rules) {
    std::vector<const VariantDecl*> variants;
    for (const VariantDecl& v : r.variants) variants.push_back(&v);
    if (variants.empty()) variants.push_back(nullptr);
    std::set<std::string> variant_names;
    for (const VariantDecl* v : variants) {
      std::map<std::string, double> params;
      Scope sc = global;
      std::string name = r.name;
      if (v) {
        name += "." + v->name;
        if (!variant_names.insert(v->name).second) {
          diag.error(v->loc, "variant '" + v->name + "' given twice in rule '" + r.name + "'");
          continue;
        }
        bool ok = true;
        for (const Assignment& a : v->params) {
          if (constants.count(a.name)) {
            diag.error(a.loc, "variant parameter '" + a.name + "' hides the constant of that name");
            diag.note(const_loc[a.name], "the constant is defined here");
            ok = false;
          } else if (params.count(a.name)) {
            diag.error(a.loc, "parameter '" + a.name + "' given twice in variant '" + v->name + "'");
            ok = false;
          } else if (auto val = b.eval(a.value, global)) {
            params[a.name] = *val;
          } else {
            ok = false;
          }
        }
        if (!ok) continue;
        sc.params = &params;
        sc.variant = v->name.c_str();
      }
      if (rule_loc.count(name)) {
        diag.error(v ? v->loc : r.loc, "redefinition of rule '" + name + "'");
        diag.note(rule_loc[name], "previous definition is here");
        continue;
      }
      rule_loc[name] = v ? v->loc : r.loc;
      RuleRecord rec;
      rec.name = name;
      if (b.build(r, sc, defaults, rec)) out.rules.push_back(std::move(rec));
    }
  }
  return diag.errors() == before;
}

}  // namespace rulec
