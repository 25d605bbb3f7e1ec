#include "rulec/emit_matchers.h"

#include <sstream>
#include <vector>

#include "rulec/emit_common.h"

namespace rulec {
namespace {

using mg::rules::StepKind;

// Emits the nested loops of one rule's plan. `bound` is the static set of
// rule points bound at the current depth.
class PlanWriter {
 public:
  PlanWriter(const RuleRecord& r, std::ostream& os) : r_(r), os_(os), dim_(r.dim) {}

  void run() {
    bound_.assign(r_.npoints(), false);
    line("if (env.dim() != " + std::to_string(dim_) + " || env.npoints() < " + std::to_string(dim_) +
         " || env.nfaces() < 1) return false;");
    line("const double s = 1.0 + " + cpp_double(r_.widen) + " * (cls - 1);");
    line("const double s2 = s * s;");
    line("Match m;");
    line("m.rule = kRule;");
    line("m.npoints = " + std::to_string(r_.npoints()) + ";");
    for (int p = 0; p < dim_; ++p) {
      line("{");
      ++indent_;
      bind(p, std::to_string(p), "return false;");
      --indent_;
      line("}");
    }
    step(0);
    line("return false;");
  }

 private:
  void line(const std::string& s) { os_ << std::string(2 * indent_ + 2, ' ') << s << '\n'; }
  std::string ep(int p) const { return "m.env_point[" + std::to_string(p) + "]"; }

  // Computes the deviations of rule point p bound to environment point
  // `q` (an expression), tests the tolerance, and binds it.
  void bind(int p, const std::string& q, const std::string& fail) {
    const MappedPoint& mp = r_.points[p];
    line("const double* x = env.x(" + q + ");");
    for (int i = 0; i < dim_; ++i)
      line("m.dev[" + std::to_string(p * dim_ + i) + "] = x[" + std::to_string(i) + "] - " +
           cpp_double(mp.ref[i]) + ";");
    if (mp.has_tol) {
      line("double quad = 0.0;");
      for (int i = 0; i < dim_; ++i)
        for (int j = 0; j < dim_; ++j) {
          const double t = mp.tol[i * dim_ + j];
          if (t == 0) continue;
          line("quad += (" + cpp_double(t) + " * m.dev[" + std::to_string(p * dim_ + i) +
               "]) * m.dev[" + std::to_string(p * dim_ + j) + "];");
        }
      line("if (!(quad <= s2)) " + fail);
    }
    line(ep(p) + " = " + q + ";");
    bound_[p] = true;
  }

  std::string unused_test(const std::string& q) const {
    std::string t;
    for (int p = 0; p < r_.npoints(); ++p)
      if (bound_[p]) t += (t.empty() ? "" : " || ") + q + " == " + ep(p);
    return t;
  }

  void step(size_t s) {
    if (s == r_.plan.size()) {
      line("if (sink.on_match(m)) return true;");
      return;
    }
    const mg::rules::PlanStep& st = r_.plan[s];
    const std::string d = std::to_string(s);
    const int* rf = st.kind == StepKind::Point ? nullptr : r_.front[st.face].pts;
    if (st.kind == StepKind::Check) {
      line("do {  // check front element " + std::to_string(st.face + 1));
      ++indent_;
      line("const int a" + d + " = " + ep(rf[0]) + ";");
      line("bool found" + d + " = false;");
      line("for (const int *it = env.incident_begin(a" + d + "), *end = env.incident_end(a" + d +
           "); it != end && !found" + d + "; ++it) {");
      ++indent_;
      line("const int* f = env.face(*it);");
      line("for (int j = 0; j < " + std::to_string(dim_ == 2 ? 1 : dim_) + "; ++j) {");
      ++indent_;
      std::string cond = "f[j] == a" + d;
      for (int k = 1; k < dim_; ++k)
        cond += " && f[(j + " + std::to_string(k) + ") % " + std::to_string(dim_) + "] == " + ep(rf[k]);
      line("if (" + cond + ") found" + d + " = true;");
      --indent_;
      line("}");
      --indent_;
      line("}");
      line("if (!found" + d + ") break;");
      step(s + 1);
      --indent_;
      line("} while (false);");
      return;
    }
    if (st.kind == StepKind::Point) {
      const std::string q = "q" + d;
      line("for (int " + q + " = 0, n" + d + " = env.npoints(); " + q + " < n" + d + "; ++" + q +
           ") {  // free point " + std::to_string(st.point + 1));
      ++indent_;
      const std::string used = unused_test(q);
      if (!used.empty()) line("if (" + used + ") continue;");
      const std::vector<bool> saved = bound_;
      bind(st.point, q, "continue;");
      step(s + 1);
      bound_ = saved;
      --indent_;
      line("}");
      return;
    }
    // Face step: every environment face through the anchor's point.
    const int a = rf[st.anchor];
    const std::string f = "f" + d, j = "j" + d, av = "a" + d;
    line("const int " + av + " = " + ep(a) + ";");
    line("for (const int *it" + d + " = env.incident_begin(" + av + "), *end" + d +
         " = env.incident_end(" + av + "); it" + d + " != end" + d + "; ++it" + d +
         ") {  // walk front element " + std::to_string(st.face + 1));
    ++indent_;
    line("const int* " + f + " = env.face(*it" + d + ");");
    if (dim_ == 2) {  // directed lines: the anchor keeps its position
      line("if (" + f + "[" + std::to_string(st.anchor) + "] != " + av + ") continue;");
      line("const int " + j + " = " + std::to_string(st.anchor) + ";");
    } else
      line("const int " + j + " = " + f + "[0] == " + av + " ? 0 : " + f + "[1] == " + av + " ? 1 : 2;");
    const std::vector<bool> saved = bound_;
    for (int k = 1; k < dim_; ++k) {
      const int rp = rf[(st.anchor + k) % dim_];
      const std::string q = f + "[(" + j + " + " + std::to_string(k) + ") % " + std::to_string(dim_) + "]";
      if (bound_[rp]) {
        line("if (" + q + " != " + ep(rp) + ") continue;");
        continue;
      }
      const std::string qv = "q" + d + "_" + std::to_string(k);
      line("const int " + qv + " = " + q + ";");
      const std::string used = unused_test(qv);
      if (!used.empty()) line("if (" + used + ") continue;");
      line("{");
      ++indent_;
      bind(rp, qv, "continue;");
      --indent_;
      line("}");
    }
    step(s + 1);
    bound_ = saved;
    --indent_;
    line("}");
  }

  const RuleRecord& r_;
  std::ostream& os_;
  int dim_;
  int indent_ = 0;
  std::vector<bool> bound_;
};

void emit_linear(std::ostream& os, const LinearPos& lp, int dim, int ncols, const std::string& out,
                 int row0) {
  for (int i = 0; i < dim; ++i) {
    std::string e = cpp_double(lp.ref[i]);
    for (int c = 0; c < ncols; ++c) {
      const double v = lp.disp[i * ncols + c];
      if (v != 0) e += " + " + cpp_double(v) + " * dev[" + std::to_string(c) + "]";
    }
    os << "  " << out << "[" << row0 + i << "] = " << e << ";\n";
  }
}

}  // namespace

void MatcherEmitter::emit_matcher(std::ostream& os, size_t k) {
  const RuleRecord& r = file_.rules[k];
  os << "\n// " << r.name << (r.description.empty() ? "" : ": " + r.description) << " ("
     << short_source(file_.path) << ":" << r.loc.line << ")\n";
  os << "template <class Sink>\ninline bool match_" << k
     << "(const Environment& env, int cls, Sink& sink) {\n";
  os << "  constexpr int kRule = " << k << ";\n";
  if (r.min_class > 1) os << "  if (cls < " << r.min_class << ") return false;\n";
  PlanWriter(r, os).run();
  os << "}\n";
}

void MatcherEmitter::emit_placer(std::ostream& os, size_t k) {
  const RuleRecord& r = file_.rules[k];
  const int dim = r.dim, ncols = r.npoints() * dim;
  os << "\ninline void place_" << k << "(const double* dev, double* new_points, double* zone) {\n";
  if (r.newpoints.empty()) os << "  (void)new_points;\n";
  bool any_dev = false;
  for (const NewPoint& n : r.newpoints)
    for (double v : n.pos.disp) any_dev |= v != 0;
  for (const Zone& z : r.zones)
    for (const LinearPos& c : z.corners)
      for (double v : c.disp) any_dev |= v != 0;
  if (!any_dev) os << "  (void)dev;\n";
  int row = 0;
  for (const NewPoint& n : r.newpoints) {
    emit_linear(os, n.pos, dim, ncols, "new_points", row);
    row += dim;
  }
  row = 0;
  for (const Zone& z : r.zones)
    for (const LinearPos& c : z.corners) {
      emit_linear(os, c, dim, ncols, "zone", row);
      row += dim;
    }
  os << "}\n";
}

void MatcherEmitter::run(std::ostream& os) {
  const std::string ns = set_namespace(name_);
  os << banner(file_.path, ("Matchers of the rule set '" + name_ + "'.").c_str());
  os << "#pragma once\n\n#include \"rules/environment.h\"\n#include \"rules/rule_table.h\"\n\n";
  os << "namespace mg::rules::" << ns << " {\n\n";
  os << "inline constexpr int kNumRules = " << file_.rules.size() << ";\n";
  os << "inline constexpr int kDim = " << file_.dim << ";\n";
  os << "extern const Rule rules[kNumRules];\n";
  os << "extern const MatchFn matchers[kNumRules];\n";
  os << "extern const PlaceFn placers[kNumRules];\n";
  os << "extern const RuleSet rule_set;\n";
  for (size_t k = 0; k < file_.rules.size(); ++k) {
    emit_matcher(os, k);
    emit_placer(os, k);
  }
  os << "\n// Tries every rule in turn (rule order, then plan order) for the\n"
        "// quality class; returns true iff the sink stopped the enumeration.\n";
  os << "template <class Sink>\ninline bool match_all(const Environment& env, int cls, Sink& sink) {\n";
  for (size_t k = 0; k < file_.rules.size(); ++k)
    os << "  if (match_" << k << "(env, cls, sink)) return true;\n";
  os << "  return false;\n}\n\n";
  os << "}  // namespace mg::rules::" << ns << "\n";
}

}  // namespace rulec
