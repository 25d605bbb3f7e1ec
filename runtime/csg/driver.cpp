#include "csg/driver.h"

#include <algorithm>
#include <cmath>

#include "csg/keywords.h"
#include "csg/parse_error.h"

namespace mg::csg {

Parser::symbol_type Driver::word(const char* text, const class location& loc) {
  std::string w(text);
  if (last_.kind == Parser::symbol_kind::S_ASSIGN && before_last_.kind == Parser::symbol_kind::S_FLAG &&
      (before_last_.text == "-bcname" || before_last_.text == "-material" || before_last_.text == "-tlo"))
    return Parser::make_WORD(w, loc);
  if (w == "define") {
    in_define = true;
    return Parser::make_DEFINE(loc);
  }
  if (w == "constant") return Parser::make_CONSTANT(loc);
  if (w == "boundingbox") return Parser::make_BOUNDINGBOX(loc);
  if (w == "point") return Parser::make_POINT(loc);
  if (w == "singular") return Parser::make_SINGULAR(loc);
  if (w == "curve2d") return Parser::make_CURVE2D(loc);
  if (w == "curve3d") return Parser::make_CURVE3D(loc);
  if (w == "revolution") return Parser::make_REVOLUTION(loc);
  if (w == "extrusion") return Parser::make_EXTRUSION(loc);
  if (w == "identify") return Parser::make_IDENTIFY(loc);
  if (w == "translate") return Parser::make_TRANSLATE(loc);
  if (w == "rotate") return Parser::make_ROTATE(loc);
  if (w == "multitranslate") return Parser::make_MULTITRANSLATE(loc);
  if (w == "multirotate") return Parser::make_MULTIROTATE(loc);
  if (w == "algebraic3d") return Parser::make_ALGEBRAIC3D(loc);
  if (w == "solid") return Parser::make_SOLID(loc);
  if (w == "tlo") return Parser::make_TLO(loc);
  if (w == "and") return Parser::make_AND(loc);
  if (w == "or") return Parser::make_OR(loc);
  if (w == "not") return Parser::make_NOT(loc);
  if (w == "boundarycondition") return Parser::make_BOUNDARYCONDITION(loc);
  if (w == "boundaryconditionname") return Parser::make_BOUNDARYCONDITIONNAME(loc);
  if (last_.kind == Parser::symbol_kind::S_IDENTIFY) {
    // The kind of an identification, checked here so that an unsupported
    // one is named before the rest of the statement is read.
    if (w == "periodic" || w == "closesurfaces" || w == "closeedges") return Parser::make_NAME(w, loc);
    const std::string c = closest_word(w, {"periodic", "closesurfaces", "closeedges"});
    throw Parser::syntax_error(loc, "unknown identification `" + w + "`" +
                                        (c.empty() ? "" : "; did you mean `" + c + "`?"));
  }
  const Word* k = find_word(w);
  if (!k) return Parser::make_NAME(w, loc);
  // Netgen reserves its words, so a file of its language never uses one
  // as a name: an unsupported word is that construct, named at once.
  if (!k->supported && k->no_meaning)
    throw Parser::syntax_error(loc, "`" + w + "` is not supported: " + k->no_meaning);
  if (!k->supported) throw Parser::syntax_error(loc, "`" + w + "` is not supported yet");
  if (k->role == Word::Role::Solid) return Parser::make_PRIMITIVE(w, loc);
  return Parser::make_NAME(w, loc);  // not reached: every other word is handled above
}

void Driver::define_constant(const std::string& name, double value, const class location& loc) {
  auto [it, fresh] = constants_.try_emplace(name, Constant{value, loc_of(loc.begin)});
  if (!fresh)
    fail(loc, "redefinition of constant `" + name + "` (first defined at " +
                  std::to_string(it->second.loc.line) + ":" + std::to_string(it->second.loc.col) + ")");
}

double Driver::constant(const std::string& name, const class location& loc) const {
  auto it = constants_.find(name);
  if (it != constants_.end()) return it->second.value;
  std::vector<std::string> names;
  for (const auto& [n, c] : constants_) names.push_back(n);
  std::sort(names.begin(), names.end());  // a fixed order for ties
  std::string c = closest_word(name, names);
  fail(loc, "undefined constant `" + name + "`" + (c.empty() ? "" : "; did you mean `" + c + "`?"));
}

void Driver::bounding_box(std::vector<std::vector<double>> args, const class location& loc) {
  if (ast.bounding_box) {
    const SourceLoc f = ast.bounding_box->loc;
    fail(loc, "second boundingbox (the first is at " + std::to_string(f.line) + ":" +
                  std::to_string(f.col) + ")");
  }
  if (args.size() != 2 || args[0].size() != 3 || args[1].size() != 3)
    fail(loc, "boundingbox needs (x1, y1, z1; x2, y2, z2)");
  BoundingBoxDecl b;
  for (int k = 0; k < 3; ++k) {
    b.lo[k] = args[0][k];
    b.hi[k] = args[1][k];
    if (!(b.lo[k] < b.hi[k])) fail(loc, "boundingbox: needs x1 < x2, y1 < y2 and z1 < z2");
  }
  b.loc = loc_of(loc.begin);
  ast.bounding_box = b;
}

void Driver::point(std::vector<std::vector<double>> args, const class location& loc) {
  if (args.size() != 1 || args[0].size() != 3) fail(loc, "point needs (x, y, z)");
  ast.points.push_back({{args[0][0], args[0][1], args[0][2]}, loc_of(loc.begin)});
}

void Driver::singular(const std::string& kind, std::vector<SingularItem> items, Flags flags,
                      const class location& loc, const class location& kind_loc) {
  const int want = kind == "edge" ? 2 : kind == "point" ? 3 : kind == "face" ? 1 : 0;
  if (!want) fail(kind_loc, "singular needs edge, face or point, found `" + kind + "`");
  const char* form = kind == "edge"    ? "singular edge [factor] SOLID1 SOLID2 [-factor=Q] [-levels=N] [-maxh=H] [-tlo=N];"
                     : kind == "point" ? "singular point [factor] SOLID1 SOLID2 SOLID3 [-factor=Q] [-levels=N] [-maxh=H] [-tlo=N];"
                                       : "singular face [factor] [TLO] SOLID [factor] [-factor=Q] [-levels=N] [-maxh=H] [-tlo=N];";
  int names = 0, numbers = 0;
  for (const SingularItem& it : items) {
    if (it.name.empty()) {
      ++numbers;
      if (flags.factor) fail(loc, std::string("singular: the factor is given twice; ") + form);
      flags.factor = it.value;
    } else {
      ++names;
    }
  }
  // A number between the names is no form of Netgen's.
  bool between = false;
  for (size_t i = 1; i + 1 < items.size(); ++i) between |= items[i].name.empty();
  if ((names != want && !(kind == "face" && names == 2)) || numbers > 1 || between)
    fail(loc, std::string("singular ") + kind + ": wrong form; expected " + form);
  if (flags.bc || flags.bcname || flags.material || flags.col || flags.transparent)
    fail(loc, "singular: only -factor, -levels, -maxh and -tlo apply here");
  if (flags.factor && !(*flags.factor > 0 && *flags.factor < 1))
    fail(loc, "singular: the factor must lie between 0 and 1 (the size ratio of neighbouring layers)");
  SingularDecl d;
  d.kind = kind;
  d.items = std::move(items);
  d.flags = std::move(flags);
  d.loc = loc_of(loc.begin);
  ast.singulars.push_back(std::move(d));
}

void Driver::note_token(const Parser::symbol_type& t) {
  before_before_last_kind_ = before_last_.kind;
  before_last_ = std::move(last_);
  last_.kind = t.kind();
  last_.text = t.kind() == Parser::symbol_kind::S_NAME || t.kind() == Parser::symbol_kind::S_FLAG
                   ? t.value.as<std::string>()
                   : std::string();
  last_.loc = t.location;
}

void Driver::syntax_error(const class location& loc, Parser::symbol_kind_type la,
                          const std::vector<Parser::symbol_kind_type>& expected) const {
  using K = Parser::symbol_kind;
  auto expects = [&](Parser::symbol_kind_type k) {
    return std::find(expected.begin(), expected.end(), k) != expected.end();
  };
  auto suggest = [&](const std::string& w, Word::Role role) {
    std::string c = closest_word(w, words_of(role));
    return c.empty() ? c : "; did you mean `" + c + "`?";
  };
  // Bison's list of expected tokens is not used to tell these cases apart:
  // its default reductions (LALR) may have left the state that knew.
  // A name before "(" where a solid starts: a primitive we do not know
  // ("(" never follows a name in the language).
  const auto k2 = before_before_last_kind_;
  if (la == K::S_LPAREN && before_last_.kind == K::S_NAME &&
      (k2 == K::S_ASSIGN || k2 == K::S_AND || k2 == K::S_OR || k2 == K::S_NOT ||
       k2 == K::S_LPAREN || k2 == K::S_SEMI))
    fail(before_last_.loc, "unknown primitive `" + before_last_.text + "`" +
                               suggest(before_last_.text, Word::Role::Solid));
  if (la == K::S_NAME && last_.kind == K::S_NAME) {
    const auto k1 = before_last_.kind;
    // A name where a statement starts, or after an operand (an operator).
    const bool statement = (k1 == K::S_SEMI || k1 == K::S_ALGEBRAIC3D || k1 == K::S_YYEMPTY) &&
                           !expects(K::S_NUMBER);
    if (statement || k1 == K::S_NAME || k1 == K::S_RPAREN) {
      std::string s = suggest(last_.text, statement ? Word::Role::Statement : Word::Role::Operator);
      if (!s.empty())
        fail(loc, std::string(statement ? "unknown keyword `" : "unknown operator `") + last_.text + "`" + s);
    }
  }
  // The transformations and revolution are listed as "primitive" (where
  // one may stand, all may), so that the list stays short enough to print.
  std::vector<std::string> names;
  for (Parser::symbol_kind_type k : expected) {
    const bool moves = k == K::S_TRANSLATE || k == K::S_ROTATE || k == K::S_MULTITRANSLATE ||
                       k == K::S_MULTIROTATE || k == K::S_REVOLUTION ||
                       k == K::S_EXTRUSION;
    std::string n = Parser::symbol_name(moves ? K::S_PRIMITIVE : k);
    if (std::find(names.begin(), names.end(), n) == names.end()) names.push_back(n);
  }
  std::string m = std::string("syntax error, unexpected ") + Parser::symbol_name(la);
  if (names.size() <= 4)
    for (size_t i = 0; i < names.size(); ++i) m += (i ? " or " : ", expecting ") + names[i];
  fail(loc, m);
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

void Driver::curve2d(const std::string& name, std::vector<std::vector<double>> groups,
                     const class location& name_loc) {
  ast.curves.push_back({name, std::move(groups), loc_of(name_loc.begin)});
}

int Driver::revolution(std::vector<std::vector<double>> args, const std::string& curve,
                       const class location& loc, const class location& curve_loc) {
  Expr e;
  e.kind = Expr::Kind::Primitive;
  e.name = "revolution";
  e.args = std::move(args);
  e.curve = curve;
  e.curve_loc = loc_of(curve_loc.begin);
  e.loc = loc_of(loc.begin);
  return added(ast.add(std::move(e)), 1, loc);
}

void Driver::curve3d(const std::string& name, std::vector<std::vector<double>> groups,
                     const class location& name_loc) {
  ast.curves3d.push_back({name, std::move(groups), loc_of(name_loc.begin)});
}

int Driver::extrusion(const std::string& path, const std::string& profile, std::vector<double> d,
                      const class location& loc, const class location& path_loc,
                      const class location& profile_loc) {
  if (d.size() != 3) fail(loc, "wrong number of arguments for extrusion: expected (path; profile; dx, dy, dz)");
  Expr e;
  e.kind = Expr::Kind::Primitive;
  e.name = "extrusion";
  e.args = {std::move(d)};
  e.curve = profile;
  e.curve_loc = loc_of(profile_loc.begin);
  e.path = path;
  e.path_loc = loc_of(path_loc.begin);
  e.loc = loc_of(loc.begin);
  return added(ast.add(std::move(e)), 1, loc);
}

int Driver::transform(const std::string& name, std::vector<std::vector<double>> args, int solid,
                      const class location& loc) {
  // Argument counts here, so that the message names the form.
  const bool rot = name == "rotate" || name == "multirotate";
  const bool multi = name == "multitranslate" || name == "multirotate";
  bool ok = args[0].size() == 3 && (!rot || args[1].size() == 3) &&
            (!multi || args.back().size() == 1);
  if (!ok) {
    const char* form = name == "translate"        ? "(vx, vy, vz; solid)"
                       : name == "rotate"         ? "(cx, cy, cz; alpha, beta, gamma; solid)"
                       : name == "multitranslate" ? "(vx, vy, vz; n; solid)"
                                                  : "(cx, cy, cz; alpha, beta, gamma; n; solid)";
    fail(loc, "wrong number of arguments for " + name + ": expected " + form);
  }
  int levels = 1;  // the builder unites the copies pairwise
  if (multi) {
    const double n = args.back()[0];
    if (n != std::floor(n) || n < 0 || n > 10000)
      fail(loc, name + ": the number of copies n must be an integer from 0 to 10000");
    for (double c = n + 1; c > 1; c = std::ceil(c / 2)) ++levels;
  }
  Expr e;
  e.kind = Expr::Kind::Transform;
  e.name = name;
  e.args = std::move(args);
  e.a = solid;
  e.loc = loc_of(loc.begin);
  return added(ast.add(std::move(e)), levels + depth_[solid], loc);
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
  } else if (flag == "-factor") {
    need_value("-factor=Q");
    f.factor = (*value)[0];
  } else if (flag == "-levels") {
    need_value("-levels=N");
    const double n = (*value)[0];
    if (n != std::floor(n) || n < 1 || n > 30) fail(loc, "-levels needs an integer from 1 to 30");
    f.levels = static_cast<int>(n);
  } else if (flag == "-tlo") {
    need_value("-tlo=N");
    const double n = (*value)[0];
    if (n != std::floor(n) || n < 1 || n > 1e9) fail(loc, "-tlo needs a tlo number (1 for the first tlo)");
    f.tlo = static_cast<int>(n);
    f.tlo_loc = loc_of(loc.begin);
  } else if (flag == "-reflevels") {
    need_value("-reflevels=N");
    const double n = (*value)[0];
    if (n != std::floor(n) || n < 0 || n > 6) fail(loc, "-reflevels needs an integer from 0 to 6");
    f.reflevels = static_cast<int>(n);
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
  } else if (flag == "-tlo") {
    f.tlo_name = value;
    f.tlo_loc = loc_of(loc.begin);
  } else if (flag == "-maxh" || flag == "-bc" || flag == "-reflevels") {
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
  if (flag == "-direction") {
    if (v.size() != 3) fail(loc, "-direction needs three numbers [x,y,z]");
    f.direction = std::array<double, 3>{v[0], v[1], v[2]};
    f.direction_loc = loc_of(loc.begin);
    return;
  }
  if (flag != "-col") {
    if (flag == "-maxh" || flag == "-bc" || flag == "-transparent" || flag == "-bcname" ||
        flag == "-material")
      fail(loc, "flag '" + flag + "' does not take a list");
    fail(loc, "unknown flag '" + flag + "'");
  }
  if (v.size() != 3) fail(loc, "-col needs three numbers [r,g,b]");
  f.col = std::array<double, 3>{v[0], v[1], v[2]};
}

void Driver::identify(const std::string& kind, const std::vector<std::string>& names, const Flags& flags,
                      const class location& kind_loc, const std::vector<class location>& name_locs) {
  IdentifyDecl d;
  d.kind = kind == "periodic"        ? IdentifyDecl::Kind::Periodic
           : kind == "closesurfaces" ? IdentifyDecl::Kind::CloseSurfaces
                                     : IdentifyDecl::Kind::CloseEdges;
  const size_t want = d.kind == IdentifyDecl::Kind::CloseEdges ? 3 : 2;
  if (names.size() != want)
    fail(kind_loc, want == 3 ? "identify closeedges needs three solids: identify closeedges FACET S1 S2;"
                             : "identify " + kind + " needs two solids: identify " + kind + " S1 S2;");
  d.s1 = names[0];
  d.s2 = names[1];
  d.flags = flags;
  d.loc = loc_of(kind_loc.begin);
  d.s1_loc = loc_of(name_locs[0].begin);
  d.s2_loc = loc_of(name_locs[1].begin);
  if (want == 3) {
    d.s3 = names[2];
    d.s3_loc = loc_of(name_locs[2].begin);
  }
  if (flags.maxh || flags.bc || flags.bcname || flags.material || flags.col || flags.transparent || flags.factor ||
      flags.levels)
    fail(kind_loc, "identify " + kind + " takes no flags" +
                       (d.kind == IdentifyDecl::Kind::CloseSurfaces ? " but -reflevels, -tlo and -direction" : ""));
  if (d.kind != IdentifyDecl::Kind::CloseSurfaces && (flags.reflevels || flags.tlo || flags.tlo_name || flags.direction))
    fail(kind_loc, "identify " + kind + " takes no flags (-reflevels, -tlo and -direction are of closesurfaces)");
  ast.identifications.push_back(std::move(d));
}

void Driver::fail(const class location& loc, const std::string& message) const {
  throw ParseError(format_error(file, loc_of(loc.begin), message));
}

}  // namespace mg::csg
