// Grammar of the CSG geometry language (algebraic3d, paper section 5.3).
// Style of Bison's calc++ example: C++ LALR(1) parser with variant values,
// a driver owning the file name and the syntax tree, and a reentrant Flex
// scanner (grammar/csg_lexer.l). Namespace mg::csg so that this parser and
// the rule-language parser can be linked into one program.
%skeleton "lalr1.cc"
%require "3.6"
%header
%define api.namespace {mg::csg}
%define api.parser.class {Parser}
%define api.token.raw
%define api.token.constructor
%define api.value.type variant
%define parse.assert
%define parse.error custom
%locations

%code requires {
#include <string>
#include <vector>
#include "csg/ast.h"
namespace mg::csg { class Driver; }
}

%param { mg::csg::Driver& drv } { void* scanner }

%code {
#include <cmath>
#include "csg/driver.h"
// The reentrant scanner of csg_lexer.l (prefix csg).
mg::csg::Parser::symbol_type csglex(mg::csg::Driver& drv, void* scanner);
namespace {
// The driver remembers the last two tokens for its syntax-error messages
// (a name before "(" is a mistyped primitive).
mg::csg::Parser::symbol_type next_token(mg::csg::Driver& drv, void* scanner) {
  mg::csg::Parser::symbol_type t = csglex(drv, scanner);
  drv.note_token(t);
  return t;
}
// Arithmetic in arguments must stay finite (1e300 * 1e300 is no size).
double finite(double v, const mg::csg::location& l) {
  if (!std::isfinite(v)) throw mg::csg::Parser::syntax_error(l, "number out of range (the result is not finite)");
  return v;
}
}
#define yylex next_token
}

%token END 0 "end of file"
%token ALGEBRAIC3D "algebraic3d" SOLID "solid" TLO "tlo" DEFINE "define" CONSTANT "constant"
%token BOUNDINGBOX "boundingbox" POINT "point" SINGULAR "singular" CURVE2D "curve2d" CURVE3D "curve3d" IDENTIFY "identify"
%token BOUNDARYCONDITION "boundarycondition" BOUNDARYCONDITIONNAME "boundaryconditionname"
%token AND "and" OR "or" NOT "not"
%token LPAREN "(" RPAREN ")" LBRACKET "[" RBRACKET "]"
%token SEMI ";" COMMA "," ASSIGN "="
%token PLUS "+" MINUS "-" STAR "*" SLASH "/"
%token <std::string> NAME "name" PRIMITIVE "primitive" FLAG "flag"
// The value of a string flag (-bcname=inlet, -material=steel): the driver
// gives any word right after "-bcname =" or "-material =" this kind, so it
// is never read as a constant (a num) nor as a keyword.
%token <std::string> WORD "word"
%token <double> NUMBER "number"
// After "primitive": syntax errors list them as primitives, in its place.
%token TRANSLATE "translate" ROTATE "rotate" MULTITRANSLATE "multitranslate" MULTIROTATE "multirotate"
%token REVOLUTION "revolution" EXTRUSION "extrusion"

%nterm <int> expr
%nterm <double> num
%nterm <std::vector<double>> numlist
%nterm <std::vector<std::vector<double>>> arggroups
%nterm <mg::csg::Flags> flags
%nterm <std::string> word sing_kind
%nterm <std::vector<mg::csg::SingularItem>> sing_items

%left OR
%left AND
%precedence NOT
%left PLUS MINUS
%left STAR SLASH
%precedence UMINUS

%start file

%%

file: "algebraic3d" statements;

statements: %empty | statements statement | statements bc_statement;

statement:
  "solid" NAME "=" expr flags ";" {
    drv.ast.solids.push_back({$2, $4, $5, drv.loc_of(@2.begin)});
  }
| "tlo" NAME flags ";" {
    drv.ast.tlos.push_back({$2, $3, drv.loc_of(@2.begin), "", {}});
  }
// A surface tlo: the part of the second solid's one surface inside the first.
| "tlo" NAME NAME flags ";" {
    drv.ast.tlos.push_back({$2, $4, drv.loc_of(@2.begin), $3, drv.loc_of(@3.begin)});
  }
| "define" "constant" NAME "=" num ";" { drv.define_constant($3, $5, @3); }
| "boundingbox" "(" arggroups ")" ";" { drv.bounding_box(std::move($3), @1); }
| "point" "(" arggroups ")" ";" { drv.point(std::move($3), @1); }
| "singular" sing_kind sing_items flags ";" { drv.singular($2, std::move($3), std::move($4), @1, @2); }
| "curve2d" NAME "=" "(" arggroups ")" ";" { drv.curve2d($2, std::move($5), @2); }
| "curve3d" NAME "=" "(" arggroups ")" ";" { drv.curve3d($2, std::move($5), @2); }
// identify periodic S1 S2; / identify closesurfaces S1 S2; (the kind is a
// name: the driver checks it and says which kinds we read).
| "identify" NAME NAME NAME flags ";" { drv.identify($2, {$3, $4}, $5, @2, {@3, @4}); }
// identify closeedges FACET S1 S2;
| "identify" NAME NAME NAME NAME flags ";" { drv.identify($2, {$3, $4, $5}, $6, @2, {@3, @4, @5}); }
;

// singular edge|face|point: names and at most one literal factor, in any
// order here (the driver checks the forms).
sing_kind: NAME { $$ = $1; } | "point" { $$ = "point"; };
sing_items:
  %empty { }
| sing_items NAME   { $$ = std::move($1); $$.push_back({$2, 0.0, drv.loc_of(@2.begin)}); }
| sing_items NUMBER { $$ = std::move($1); $$.push_back({"", $2, drv.loc_of(@2.begin)}); }
;

// Netgen's boundary conditions of the faces between a solid and a tlo.
bc_statement:
  "boundarycondition" NAME NAME num ";" {
    drv.bc_statement($2, $3, &$4, "", @1, @2, @3, @4);
  }
| "boundaryconditionname" NAME NAME word ";" {
    drv.bc_statement($2, $3, nullptr, $4, @1, @2, @3, @4);
  }
;

expr:
  expr "or" expr   { $$ = drv.binary(Expr::Kind::Or, $1, $3, @2); }
| expr "and" expr  { $$ = drv.binary(Expr::Kind::And, $1, $3, @2); }
| "not" expr       { $$ = drv.binary(Expr::Kind::Not, $2, -1, @1); }
| "(" expr ")"     { $$ = $2; }
| NAME             { $$ = drv.ref($1, @1); }
| PRIMITIVE "(" arggroups ")" { $$ = drv.primitive($1, std::move($3), @1); }
// polyhedron (p1; p2; ...;; t1; t2; ...): the two lists apart by an empty
// group in the arguments.
| PRIMITIVE "(" arggroups ";" ";" arggroups ")" {
    std::vector<std::vector<double>> a = std::move($3);
    a.emplace_back();
    for (auto& g : $6) a.push_back(std::move(g));
    $$ = drv.primitive($1, std::move(a), @1);
  }
// Copies of a solid (Netgen's forms): the groups before the solid are
// fixed in number, so a name after the last ";" is always a solid.
| "translate" "(" numlist ";" expr ")" { $$ = drv.transform("translate", {$3}, $5, @1); }
| "rotate" "(" numlist ";" numlist ";" expr ")" { $$ = drv.transform("rotate", {$3, $5}, $7, @1); }
| "multitranslate" "(" numlist ";" numlist ";" expr ")" {
    $$ = drv.transform("multitranslate", {$3, $5}, $7, @1);
  }
| "multirotate" "(" numlist ";" numlist ";" numlist ";" expr ")" {
    $$ = drv.transform("multirotate", {$3, $5, $7}, $9, @1);
  }
// revolution (p1; p2; curve): the curve2d's name last.
| "revolution" "(" numlist ";" numlist ";" NAME ")" {
    $$ = drv.revolution({$3, $5}, $7, @1, @7);
  }
// extrusion (path; profile; d): a curve3d, a curve2d, a vector.
| "extrusion" "(" NAME ";" NAME ";" numlist ")" {
    $$ = drv.extrusion($3, $5, $7, @1, @3, @5);
  }
;

arggroups:
  numlist               { $$.push_back(std::move($1)); }
| arggroups ";" numlist { $$ = std::move($1); $$.push_back(std::move($3)); }
;

numlist:
  num             { $$.push_back($1); }
| numlist "," num { $$ = std::move($1); $$.push_back($3); }
;

// Simple arithmetic in arguments: + - * / and unary minus, and constants.
num:
  NUMBER                 { $$ = $1; }
| NAME                   { $$ = drv.constant($1, @1); }
| "(" num ")"            { $$ = $2; }
| "-" num %prec UMINUS   { $$ = -$2; }
| "+" num %prec UMINUS   { $$ = $2; }
| num "+" num            { $$ = finite($1 + $3, @2); }
| num "-" num            { $$ = finite($1 - $3, @2); }
| num "*" num            { $$ = finite($1 * $3, @2); }
| num "/" num            {
    if ($3 == 0.0) throw syntax_error(@2, "division by zero");
    $$ = finite($1 / $3, @2);
  }
;

flags:
  %empty { }
| flags FLAG {
    $$ = std::move($1); drv.apply_flag($$, $2, nullptr, @2);
  }
| flags FLAG "=" num {
    $$ = std::move($1); std::vector<double> v{$4}; drv.apply_flag($$, $2, &v, @2);
  }
| flags FLAG "=" "[" numlist "]" {
    $$ = std::move($1); drv.apply_flag_vector($$, $2, $5, @2);
  }
| flags FLAG "=" WORD {
    $$ = std::move($1); drv.apply_flag_string($$, $2, $4, @2);
  }
;

// A name as the value of boundaryconditionname: an identifier, also one
// that is a primitive's keyword (cylinder).
word: NAME { $$ = $1; } | PRIMITIVE { $$ = $1; };

%%

void mg::csg::Parser::error(const location_type& l, const std::string& m) {
  drv.fail(l, m);
}

void mg::csg::Parser::report_syntax_error(const context& ctx) const {
  std::vector<symbol_kind_type> expected(symbol_kind::YYNTOKENS);
  expected.resize(ctx.expected_tokens(expected.data(), static_cast<int>(expected.size())));
  drv.syntax_error(ctx.location(), ctx.token(), expected);
}
