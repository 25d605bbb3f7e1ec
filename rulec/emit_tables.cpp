#include "rulec/emit_tables.h"

#include <vector>

#include "rulec/emit_common.h"

namespace rulec {
namespace {

template <class T, class F>
void array(std::ostream& os, const char* type, const std::string& name, const std::vector<T>& v,
           F&& format) {
  if (v.empty()) return;
  os << "constexpr " << type << " " << name << "[] = {";
  for (size_t i = 0; i < v.size(); ++i) {
    if (i % 8 == 0) os << "\n    ";
    os << format(v[i]) << (i + 1 < v.size() ? ", " : ",");
  }
  os << "\n};\n";
}

void doubles(std::ostream& os, const std::string& name, const std::vector<double>& v) {
  array(os, "double", name, v, [](double d) { return cpp_double(d); });
}

void bytes(std::ostream& os, const std::string& name, const std::vector<int>& v) {
  array(os, "std::uint8_t", name, v, [](int d) { return std::to_string(d); });
}

std::string ptr(const std::string& name, bool nonempty) { return nonempty ? name : "nullptr"; }

std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

}  // namespace

void TableEmitter::emit_rule_data(std::ostream& os, size_t k) {
  const RuleRecord& r = file_.rules[k];
  const int dim = r.dim;
  const std::string p = "r" + std::to_string(k) + "_";
  std::vector<double> ref, tol, new_ref, new_disp, zone_ref, zone_disp;
  std::vector<int> has_tol, front, deleted, newfront, elems, zone_first;
  for (const MappedPoint& m : r.points) {
    ref.insert(ref.end(), m.ref, m.ref + dim);
    has_tol.push_back(m.has_tol);
    tol.insert(tol.end(), m.tol, m.tol + dim * dim);
  }
  for (const FrontElem& f : r.front) {
    front.insert(front.end(), f.pts, f.pts + dim);
    deleted.push_back(f.deleted);
  }
  for (const NewPoint& n : r.newpoints) {
    new_ref.insert(new_ref.end(), n.pos.ref, n.pos.ref + dim);
    new_disp.insert(new_disp.end(), n.pos.disp.begin(), n.pos.disp.end());
  }
  for (const FrontElem& f : r.newfront) newfront.insert(newfront.end(), f.pts, f.pts + dim);
  for (const Element& e : r.elements) elems.insert(elems.end(), e.pts, e.pts + dim + 1);
  zone_first.push_back(0);
  for (const Zone& z : r.zones) {
    for (const LinearPos& c : z.corners) {
      zone_ref.insert(zone_ref.end(), c.ref, c.ref + dim);
      zone_disp.insert(zone_disp.end(), c.disp.begin(), c.disp.end());
    }
    zone_first.push_back(zone_first.back() + static_cast<int>(z.corners.size()));
  }
  os << "\n// " << r.name << (r.description.empty() ? "" : ": " + r.description) << " ("
     << short_source(file_.path) << ":" << r.loc.line << ")\n";
  doubles(os, p + "ref", ref);
  bytes(os, p + "has_tol", has_tol);
  doubles(os, p + "tol", tol);
  bytes(os, p + "front", front);
  bytes(os, p + "deleted", deleted);
  doubles(os, p + "new_ref", new_ref);
  doubles(os, p + "new_disp", new_disp);
  bytes(os, p + "newfront", newfront);
  bytes(os, p + "elems", elems);
  array(os, "std::uint16_t", p + "zone_first", zone_first, [](int d) { return std::to_string(d); });
  doubles(os, p + "zone_ref", zone_ref);
  doubles(os, p + "zone_disp", zone_disp);
  if (!r.plan.empty()) {
    static const char* kinds[] = {"StepKind::Face", "StepKind::Check", "StepKind::Point"};
    os << "constexpr PlanStep " << p << "plan[] = {\n";
    for (const auto& s : r.plan)
      os << "    {" << kinds[static_cast<int>(s.kind)] << ", " << int(s.face) << ", "
         << int(s.anchor) << ", " << int(s.point) << "},\n";
    os << "};\n";
  }
}

void TableEmitter::run(std::ostream& os) {
  const std::string ns = set_namespace(name_);
  os << banner(file_.path, ("Rule tables of the rule set '" + name_ + "'.").c_str());
  os << "#include \"rules/" << name_ << "_rules.h\"\n\n";
  os << "namespace mg::rules::" << ns << " {\nnamespace {\n";
  for (size_t k = 0; k < file_.rules.size(); ++k) emit_rule_data(os, k);
  os << "\n}  // namespace\n\n";
  os << "const Rule rules[kNumRules] = {\n";
  for (size_t k = 0; k < file_.rules.size(); ++k) {
    const RuleRecord& r = file_.rules[k];
    const std::string p = "r" + std::to_string(k) + "_";
    auto cnt = [](size_t n) { return std::to_string(n); };
    os << "    {" << quoted(r.name) << ", " << r.dim << ", " << cpp_double(r.penalty) << ", "
       << cpp_double(r.widen) << ", " << r.min_class << ", " << cpp_double(r.min_quality) << ",\n"
       << "     " << cnt(r.points.size()) << ", " << p << "ref, " << p << "has_tol, " << p << "tol,\n"
       << "     " << cnt(r.front.size()) << ", " << p << "front, " << p << "deleted,\n"
       << "     " << cnt(r.newpoints.size()) << ", " << ptr(p + "new_ref", !r.newpoints.empty()) << ", "
       << ptr(p + "new_disp", !r.newpoints.empty()) << ",\n"
       << "     " << cnt(r.newfront.size()) << ", " << ptr(p + "newfront", !r.newfront.empty()) << ",\n"
       << "     " << cnt(r.elements.size()) << ", " << ptr(p + "elems", !r.elements.empty()) << ",\n"
       << "     " << cnt(r.zones.size()) << ", " << p << "zone_first, " << p << "zone_ref, " << p
       << "zone_disp,\n"
       << "     " << cnt(r.plan.size()) << ", " << ptr(p + "plan", !r.plan.empty()) << "},\n";
  }
  os << "};\n\n";
  os << "namespace {\n";
  for (size_t k = 0; k < file_.rules.size(); ++k)
    os << "bool match_fn_" << k << "(const Environment& env, int cls, MatchSink& sink) {\n"
       << "  return match_" << k << "(env, cls, sink);\n}\n";
  os << "}  // namespace\n\n";
  os << "const MatchFn matchers[kNumRules] = {";
  for (size_t k = 0; k < file_.rules.size(); ++k) os << (k % 6 ? " " : "\n    ") << "match_fn_" << k << ",";
  os << "\n};\n\n";
  os << "const PlaceFn placers[kNumRules] = {";
  for (size_t k = 0; k < file_.rules.size(); ++k) os << (k % 6 ? " " : "\n    ") << "place_" << k << ",";
  os << "\n};\n\n";
  os << "const RuleSet rule_set = {" << quoted(name_) << ", " << quoted(short_source(file_.path))
     << ", " << file_.dim << ", kNumRules, rules, matchers, placers};\n\n";
  os << "}  // namespace mg::rules::" << ns << "\n";
}

}  // namespace rulec
