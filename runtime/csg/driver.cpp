#include "csg/driver.h"

#include <algorithm>
#include <cmath>
#include <unordered_set>

#include "csg/parse_error.h"

namespace mg::csg {

namespace {
const std::unordered_set<std::string> kPrimitives = {
    "plane", "plain", "sphere", "cylinder", "cone", "orthobrick",
    "ellipsoid", "ellipticcylinder", "torus"};
}

Parser::symbol_type Driver::word(const char* text, const class location& loc) const {
  std::string w(text);
  if (w == "algebraic3d") return Parser::make_ALGEBRAIC3D(loc);
  if (w == "solid") return Parser::make_SOLID(loc);
  if (w == "tlo") return Parser::make_TLO(loc);
  if (w == "and") return Parser::make_AND(loc);
  if (w == "or") return Parser::make_OR(loc);
  if (w == "not") return Parser::make_NOT(loc);
  if (w == "boundarycondition") return Parser::make_BOUNDARYCONDITION(loc);
  if (w == "boundaryconditionname") return Parser::make_BOUNDARYCONDITIONNAME(loc);
  if (kPrimitives.count(w)) return Parser::make_PRIMITIVE(w, loc);
  return Parser::make_NAME(w, loc);
}

int Driver::binary(Expr::Kind kind, int a, int b, const class location& loc) {
  Expr e;
  e.kind = kind;
  e.a = a;
  e.b = b;
  e.loc = loc_of(loc.begin);
  const int d = 1 + std::max(depth_[a], b >= 0 ? depth_[b] : 0);
  return added(ast.add(std::move(e)), d, loc);
}

int Driver::ref(const std::string& name, const class location& loc) {
  Expr e;
  e.kind = Expr::Kind::Ref;
  e.name = name;
  e.loc = loc_of(loc.begin);
  // Solids declared since the last reference (the grammar appends them).
  for (; solids_seen_ < ast.solids.size(); ++solids_seen_) {
    const SolidDecl& s = ast.solids[solids_seen_];
    solid_depth_[s.name] = depth_[s.expr];
  }
  auto it = solid_depth_.find(name);  // unknown names: the builder's error
  return added(ast.add(std::move(e)), it == solid_depth_.end() ? 1 : it->second, loc);
}

int Driver::primitive(const std::string& name, std::vector<std::vector<double>> args,
                      const class location& loc) {
  Expr e;
  e.kind = Expr::Kind::Primitive;
  e.name = name;
  e.args = std::move(args);
  e.loc = loc_of(loc.begin);
  return added(ast.add(std::move(e)), 1, loc);
}

int Driver::added(int expr, int depth, const class location& loc) {
  if (depth > kMaxDepth)
    throw Parser::syntax_error(loc, "solid expression nested too deeply (more than " +
                                        std::to_string(kMaxDepth) + " levels)");
  depth_.resize(ast.exprs.size());
  depth_[expr] = depth;
  return expr;
}

void Driver::apply_flag(Flags& f, const std::string& flag, const std::vector<double>* value,
                        const class location& loc) const {
  auto need_value = [&](const char* form) {
    if (!value) fail(loc, "flag '" + flag + "' needs a value: " + form);
  };
  if (flag == "-maxh") {
    need_value("-maxh=H");
    if (!((*value)[0] > 0)) fail(loc, "-maxh must be positive");
    f.maxh = (*value)[0];
  } else if (flag == "-bc") {
    need_value("-bc=N");
    f.bc = bc_number((*value)[0], loc);
  } else if (flag == "-bcname" || flag == "-material") {
    fail(loc, "flag '" + flag + "' needs a name: " + flag + "=NAME");
  } else if (flag == "-transparent") {
    if (value) fail(loc, "flag '-transparent' takes no value");
    f.transparent = true;
  } else if (flag == "-col") {
    fail(loc, "flag '-col' needs a colour: -col=[r,g,b]");
  } else {
    fail(loc, "unknown flag '" + flag + "'");
  }
}

int Driver::bc_number(double v, const class location& loc) const {
  if (v != std::floor(v) || v < 0 || v > 1e9) fail(loc, "-bc needs a non-negative integer");
  return static_cast<int>(v);
}

void Driver::apply_flag_string(Flags& f, const std::string& flag, const std::string& value,
                               const class location& loc) const {
  if (flag == "-bcname") {
    f.bcname = value;
    f.bcname_loc = loc_of(loc.begin);
  } else if (flag == "-material") {
    f.material = value;
  } else if (flag == "-maxh" || flag == "-bc") {
    fail(loc, "flag '" + flag + "' needs a number, found '" + value + "'");
  } else if (flag == "-col") {
    fail(loc, "flag '-col' needs a colour: -col=[r,g,b]");
  } else if (flag == "-transparent") {
    fail(loc, "flag '-transparent' takes no value");
  } else {
    fail(loc, "unknown flag '" + flag + "'");
  }
}

void Driver::bc_statement(const std::string& solid, const std::string& tlo, const double* bc,
                          const std::string& name, const class location& at,
                          const class location& solid_loc, const class location& tlo_loc,
                          const class location& value_loc) {
  BcStatement b;
  b.solid = solid;
  b.tlo = tlo;
  if (bc) {
    if (*bc != std::floor(*bc) || *bc < 0 || *bc > 1e9)
      fail(value_loc, "boundarycondition needs a non-negative integer bc number");
    b.bc = static_cast<int>(*bc);
  }
  b.name = name;
  b.loc = loc_of(at.begin);
  b.solid_loc = loc_of(solid_loc.begin);
  b.tlo_loc = loc_of(tlo_loc.begin);
  ast.bc_statements.push_back(std::move(b));
}

void Driver::apply_flag_vector(Flags& f, const std::string& flag, const std::vector<double>& v,
                               const class location& loc) const {
  if (flag != "-col") {
    if (flag == "-maxh" || flag == "-bc" || flag == "-transparent" || flag == "-bcname" ||
        flag == "-material")
      fail(loc, "flag '" + flag + "' does not take a list");
    fail(loc, "unknown flag '" + flag + "'");
  }
  if (v.size() != 3) fail(loc, "-col needs three numbers [r,g,b]");
  f.col = std::array<double, 3>{v[0], v[1], v[2]};
}

void Driver::fail(const class location& loc, const std::string& message) const {
  throw ParseError(format_error(file, loc_of(loc.begin), message));
}

}  // namespace mg::csg
