// Grammar of the rule language (README, "Writing rules"). Bison C++ skeleton
// in the style of Bison's calc++ example: variant values, token
// constructors, locations, detailed errors. The parser only builds the
// syntax tree (rulec/ast.h); meaning is checked by the builder and checker.
%skeleton "lalr1.cc"
%require "3.6"
%header
%define api.namespace {rulec}
%define api.parser.class {RuleParser}
%define api.token.raw
%define api.token.constructor
%define api.value.type variant
%define parse.assert
%define parse.error custom
%define parse.lac full
%locations

%code requires {
#include <string>
#include <vector>
#include "rulec/ast.h"
namespace rulec { class Driver; }
}

%param { rulec::Driver& drv }

%code {
#include <sstream>
#include "rulec/driver.h"
#define yylex rulelex_lex
namespace {
rulec::SrcLoc at(const rulec::location& l) { return {l.begin.line, l.begin.column}; }
// Expressions are trees that the builder walks (and shared_ptr frees)
// recursively: bound their height so that hostile input such as 100000
// nested minus signs is an error, not a stack overflow.
constexpr int kMaxExprDepth = 1000;
rulec::ExprPtr bounded(rulec::ExprPtr e, const rulec::location& l) {
  if (e->depth > kMaxExprDepth)
    throw rulec::RuleParser::syntax_error(
        l, "expression nested too deeply (more than " + std::to_string(kMaxExprDepth) + " levels)");
  return e;
}
}
}

%define api.token.prefix {TOK_}
%token
  END 0       "end of file"
  DIMENSION   "dimension"
  CONST       "const"
  RULE        "rule"
  VARIANT     "variant"
  PENALTY     "penalty"
  WIDEN       "widen"
  MINCLASS    "minclass"
  MINQUALITY  "minquality"
  POINTS      "points"
  FRONT       "front"
  NEW         "new"
  NEWFRONT    "newfront"
  ELEMENTS    "elements"
  FREEZONE    "freezone"
  TOL         "tol"
  AXES        "axes"
  DELETE      "delete"
  KEEP        "keep"
  DEV         "dev"
  SEMI        ";"
  COMMA       ","
  LPAREN      "("
  RPAREN      ")"
  LBRACKET    "["
  RBRACKET    "]"
  LBRACE      "{"
  RBRACE      "}"
  ASSIGN      "="
  PLUS        "+"
  MINUS       "-"
  STAR        "*"
  SLASH       "/"
;
%token <std::string> IDENT "name"
%token <std::string> STRING "string"
%token <double> NUMBER "number"
%token <int> INTEGER "integer"

%nterm <rulec::ExprPtr> expr
%nterm <std::vector<rulec::ExprPtr>> exprs row
%nterm <rulec::MatrixLit> matrix
%nterm <std::vector<std::vector<rulec::ExprPtr>>> rows
%nterm <rulec::PosExpr> pos tuple
%nterm <rulec::DevTerm> devterm
%nterm <rulec::TolSpec> tol axes
%nterm <rulec::PointRef> pref
%nterm <std::vector<rulec::PointRef>> prefs
%nterm <rulec::PointDecl> pointdecl
%nterm <std::vector<rulec::PointDecl>> pointdecls
%nterm <rulec::FrontDecl> frontdecl
%nterm <std::vector<rulec::FrontDecl>> frontdecls
%nterm <std::vector<rulec::ElemDecl>> elemdecls
%nterm <std::vector<rulec::PosExpr>> corners
%nterm <std::vector<rulec::Assignment>> assigns
%nterm <std::vector<rulec::VariantDecl>> variants
%nterm <rulec::RuleDecl> body
%nterm <std::string> setting_kw description

%left "+" "-"
%left "*" "/"
%precedence NEG

%%
%start file;

file:
  %empty
| file item
;

item:
  "dimension" INTEGER ";"
    { if (drv.file.dimension) drv.error(at(@1), "'dimension' given twice");
      drv.file.dimension = $2; drv.file.dim_loc = at(@2); }
| "const" IDENT "=" expr ";"
    { drv.file.constants.push_back({at(@2), $2, $4}); }
| "widen" expr ";"       { drv.file.defaults.push_back({at(@1), "widen", $2}); }
| "minquality" expr ";"  { drv.file.defaults.push_back({at(@1), "minquality", $2}); }
| "rule" IDENT description variants "{" body "}"
    { $6.loc = at(@2); $6.name = $2; $6.description = $3; $6.variants = std::move($4);
      drv.file.rules.push_back(std::move($6)); }
;

description:
  %empty  { $$ = ""; }
| STRING  { $$ = $1; }
;

variants:
  %empty { }
| variants "variant" IDENT "{" assigns "}"
    { $$ = std::move($1); $$.push_back({at(@3), $3, std::move($5)}); }
;

assigns:
  %empty { }
| assigns IDENT "=" expr ";"  { $$ = std::move($1); $$.push_back({at(@2), $2, $4}); }
;

body:
  %empty { }
| body setting_kw expr ";"
    { $$ = std::move($1); $$.settings.push_back({at(@2), $2, $3}); }
| body "points" "{" pointdecls "}"
    { $$ = std::move($1); $$.sections.push_back({"points", at(@2)});
      for (auto& p : $4) $$.points.push_back(std::move(p)); }
| body "front" "{" frontdecls "}"
    { $$ = std::move($1); $$.sections.push_back({"front", at(@2)});
      for (auto& f : $4) $$.front.push_back(std::move(f)); }
| body "new" "{" pointdecls "}"
    { $$ = std::move($1); $$.sections.push_back({"new", at(@2)});
      for (auto& p : $4) $$.newpoints.push_back(std::move(p)); }
| body "newfront" "{" frontdecls "}"
    { $$ = std::move($1); $$.sections.push_back({"newfront", at(@2)});
      for (auto& f : $4) $$.newfront.push_back(std::move(f)); }
| body "elements" "{" elemdecls "}"
    { $$ = std::move($1); $$.sections.push_back({"elements", at(@2)});
      for (auto& e : $4) $$.elements.push_back(std::move(e)); }
| body "freezone" "{" corners "}"
    { $$ = std::move($1); $$.sections.push_back({"freezone", at(@2)});
      $$.zones.push_back({at(@2), std::move($4)}); }
;

setting_kw:
  "penalty"    { $$ = "penalty"; }
| "widen"      { $$ = "widen"; }
| "minclass"   { $$ = "minclass"; }
| "minquality" { $$ = "minquality"; }
;

pointdecls:
  %empty { }
| pointdecls pointdecl  { $$ = std::move($1); $$.push_back(std::move($2)); }
;

pointdecl:
  IDENT "=" pos tol ";"  { $$.loc = at(@1); $$.name = $1; $$.pos = std::move($3); $$.tol = std::move($4); }
| pos tol ";"            { $$.loc = at(@1); $$.pos = std::move($1); $$.tol = std::move($2); }
;

tol:
  %empty             { }
| "tol" expr         { $$.kind = rulec::TolSpec::Radius; $$.loc = at(@1); $$.radius = $2; }
| "tol" matrix       { $$.kind = rulec::TolSpec::Matrix; $$.loc = at(@1); $$.matrix = std::move($2); }
| "tol" "axes" axes  { $$ = std::move($3); $$.kind = rulec::TolSpec::Axes; $$.loc = at(@1); }
;

axes:
  tuple expr           { $$.axes.push_back($1.coords); $$.axis_radii.push_back($2); }
| axes "," tuple expr  { $$ = std::move($1); $$.axes.push_back($3.coords); $$.axis_radii.push_back($4); }
;

pos:
  tuple                  { $$ = std::move($1); }
| pos "+" devterm        { $$ = std::move($1); $$.terms.push_back(std::move($3)); }
| pos "-" devterm        { $$ = std::move($1); $3.negate = true; $$.terms.push_back(std::move($3)); }
;

tuple:
  "(" exprs ")"  { $$.loc = at(@1); $$.coords = std::move($2); }
;

exprs:
  expr            { $$.push_back($1); }
| exprs "," expr  { $$ = std::move($1); $$.push_back($3); }
;

devterm:
  "dev" "(" pref ")"               { $$.loc = at(@1); $$.point = $3; }
| expr "*" "dev" "(" pref ")"      { $$.loc = at(@1); $$.scalar = $1; $$.point = $5; }
| matrix "*" "dev" "(" pref ")"    { $$.loc = at(@1); $$.matrix = std::move($1); $$.point = $5; }
;

matrix:
  "[" rows "]"  { $$.loc = at(@1); $$.rows = std::move($2); }
;

rows:
  row           { $$.push_back(std::move($1)); }
| rows ";" row  { $$ = std::move($1); $$.push_back(std::move($3)); }
;

row:
  expr          { $$.push_back($1); }
| row "," expr  { $$ = std::move($1); $$.push_back($3); }
;

frontdecls:
  %empty { }
| frontdecls frontdecl  { $$ = std::move($1); $$.push_back(std::move($2)); }
;

frontdecl:
  prefs ";"           { $$.loc = at(@1); $$.pts = std::move($1); }
| prefs "delete" ";"  { $$.loc = at(@1); $$.pts = std::move($1); $$.flag = rulec::FrontDecl::Delete; }
| prefs "keep" ";"    { $$.loc = at(@1); $$.pts = std::move($1); $$.flag = rulec::FrontDecl::Keep; }
;

elemdecls:
  %empty { }
| elemdecls prefs ";"  { $$ = std::move($1); $$.push_back({at(@2), std::move($2)}); }
;

prefs:
  pref        { $$.push_back($1); }
| prefs pref  { $$ = std::move($1); $$.push_back($2); }
;

pref:
  IDENT    { $$.loc = at(@1); $$.name = $1; }
| INTEGER  { $$.loc = at(@1); $$.index = $1; }
;

corners:
  %empty { }
| corners pos ";"  { $$ = std::move($1); $$.push_back(std::move($2)); }
;

expr:
  NUMBER               { $$ = rulec::make_number($1, at(@1)); }
| INTEGER              { $$ = rulec::make_number($1, at(@1)); }
| IDENT                { $$ = rulec::make_name($1, at(@1)); }
| IDENT "(" expr ")"   { $$ = bounded(rulec::make_call($1, $3, at(@1)), @1); }
| "(" expr ")"         { $$ = $2; }
| expr "+" expr        { $$ = bounded(rulec::make_binary(rulec::Expr::Add, $1, $3, at(@2)), @2); }
| expr "-" expr        { $$ = bounded(rulec::make_binary(rulec::Expr::Sub, $1, $3, at(@2)), @2); }
| expr "*" expr        { $$ = bounded(rulec::make_binary(rulec::Expr::Mul, $1, $3, at(@2)), @2); }
| expr "/" expr        { $$ = bounded(rulec::make_binary(rulec::Expr::Div, $1, $3, at(@2)), @2); }
| "-" expr %prec NEG   { $$ = bounded(rulec::make_unary(rulec::Expr::Neg, $2, at(@1)), @1); }
;
%%

// "unexpected name 'oops', expecting ';'" — Bison's detailed message plus
// the offending token's text, which is what a rule author looks for.
void rulec::RuleParser::report_syntax_error(const context& ctx) const {
  // Keywords and punctuation in quotes; token classes (name, number) bare.
  auto show = [](symbol_kind_type k) {
    const std::string n = symbol_name(k);
    const bool word_class = k == symbol_kind::S_IDENT || k == symbol_kind::S_STRING ||
                            k == symbol_kind::S_NUMBER || k == symbol_kind::S_INTEGER ||
                            k == symbol_kind::S_YYEOF;
    return word_class ? n : "'" + n + "'";
  };
  std::string msg = "syntax error";
  const symbol_kind_type tok = ctx.token();
  if (tok != symbol_kind::S_YYEMPTY) {
    msg += ", unexpected ";
    msg += show(tok);
    const symbol_type& la = ctx.lookahead();
    if (tok == symbol_kind::S_IDENT || tok == symbol_kind::S_STRING)
      msg += " '" + la.value.as<std::string>() + "'";
    else if (tok == symbol_kind::S_NUMBER || tok == symbol_kind::S_INTEGER) {
      std::ostringstream os;
      if (tok == symbol_kind::S_NUMBER) os << la.value.as<double>(); else os << la.value.as<int>();
      msg += " " + os.str();
    }
  }
  enum { kMax = 5 };
  symbol_kind_type expected[kMax];
  const int n = ctx.expected_tokens(expected, kMax);
  for (int i = 0; i < n; ++i) msg += std::string(i == 0 ? ", expecting " : " or ") + show(expected[i]);
  drv.error({ctx.location().begin.line, ctx.location().begin.column}, msg);
}

void rulec::RuleParser::error(const location_type& l, const std::string& m) {
  drv.error({l.begin.line, l.begin.column}, m);
}
