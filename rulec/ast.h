// The syntax tree of a rule file, as the parser builds it. Numbers are still
// expressions here: a rule with variants is evaluated once per variant by the
// builder (builder.h), which turns the tree into resolved records.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rulec/source_loc.h"

namespace rulec {

struct Expr;
using ExprPtr = std::shared_ptr<const Expr>;

// Scalar expressions: numbers, names of constants or variant parameters,
// arithmetic and a few functions (sqrt, sin, cos, tan, asin, acos, atan, abs)
// and the constant pi.
struct Expr {
  enum Kind { Number, Name, Neg, Add, Sub, Mul, Div, Call } kind;
  SrcLoc loc;
  double value = 0;
  std::string name;   // Name, Call
  ExprPtr a, b;       // operands; Call uses a
  int depth = 1;      // height of this tree; the parser bounds it (rule_parser.y)
};

ExprPtr make_number(double v, SrcLoc loc);
ExprPtr make_name(std::string n, SrcLoc loc);
ExprPtr make_unary(Expr::Kind k, ExprPtr a, SrcLoc loc);
ExprPtr make_binary(Expr::Kind k, ExprPtr a, ExprPtr b, SrcLoc loc);
ExprPtr make_call(std::string fn, ExprPtr a, SrcLoc loc);

// A reference to a point: by name, or by 1-based index (mapped points first,
// then new points, in order of definition).
struct PointRef {
  SrcLoc loc;
  std::string name;  // empty when by index
  int index = 0;     // 1-based, when name is empty
};

// A matrix literal [a, b; c, d] (rows separated by ';').
struct MatrixLit {
  SrcLoc loc;
  std::vector<std::vector<ExprPtr>> rows;
};

// coefficient * dev(p): the coefficient is a scalar (times identity) or a
// matrix; an absent coefficient means 1.
struct DevTerm {
  SrcLoc loc;
  bool negate = false;
  ExprPtr scalar;                     // may be null
  std::optional<MatrixLit> matrix;    // set for a matrix coefficient
  PointRef point;
};

// A position: a coordinate tuple plus a linear function of the deviations.
struct PosExpr {
  SrcLoc loc;
  std::vector<ExprPtr> coords;
  std::vector<DevTerm> terms;
};

// Tolerance region of a mapped point (section 5.2: "an arbitrary orientated
// ellipse"): a radius, a matrix M with {d : d^T M d <= 1}, or axes and radii.
struct TolSpec {
  enum Kind { None, Radius, Matrix, Axes } kind = None;
  SrcLoc loc;
  ExprPtr radius;
  MatrixLit matrix;
  std::vector<std::vector<ExprPtr>> axes;   // directions
  std::vector<ExprPtr> axis_radii;
};

struct PointDecl {
  SrcLoc loc;
  std::string name;   // may be empty (referenced by index)
  PosExpr pos;        // mapped points: coords only
  TolSpec tol;
};

struct FrontDecl {
  SrcLoc loc;
  std::vector<PointRef> pts;
  enum Flag { Unspecified, Delete, Keep } flag = Unspecified;
};

struct ElemDecl {
  SrcLoc loc;
  std::vector<PointRef> pts;
};

struct ZoneDecl {
  SrcLoc loc;
  std::vector<PosExpr> corners;
};

struct Setting {
  SrcLoc loc;
  std::string key;   // penalty, widen, minclass, minquality
  ExprPtr value;
};

struct Assignment {
  SrcLoc loc;
  std::string name;
  ExprPtr value;
};

struct VariantDecl {
  SrcLoc loc;
  std::string name;
  std::vector<Assignment> params;
};

// Which section of a rule body an item came from; the builder reports
// missing and repeated sections.
struct RuleDecl {
  SrcLoc loc;
  std::string name;
  std::string description;
  std::vector<VariantDecl> variants;
  std::vector<Setting> settings;
  std::vector<PointDecl> points;
  std::vector<FrontDecl> front;
  std::vector<PointDecl> newpoints;
  std::vector<FrontDecl> newfront;
  std::vector<ElemDecl> elements;
  std::vector<ZoneDecl> zones;
  std::vector<std::pair<std::string, SrcLoc>> sections;  // in source order
};

struct FileDecl {
  SrcLoc dim_loc;
  int dimension = 0;                    // 0: missing
  std::vector<Assignment> constants;
  std::vector<Setting> defaults;        // file-level widen / minquality
  std::vector<RuleDecl> rules;
};

}  // namespace rulec
