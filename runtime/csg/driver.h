// Driver of the CSG parser (calc++ style): owns the file name, the current
// scanner location and the syntax tree being built.
#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "csg/ast.h"
#include "csg_parser.hpp"

namespace mg::csg {

class Driver {
 public:
  explicit Driver(std::string file_name) : file(std::move(file_name)) {}

  // Parses text into ast; throws ParseError on the first error.
  void scan_and_parse(const std::string& text);

  // --- used by the grammar and the scanner ---
  Parser::symbol_type word(const char* text, const class location& loc);
  // define constant name = value; and a constant's value where a number is read.
  void define_constant(const std::string& name, double value, const class location& loc);
  double constant(const std::string& name, const class location& loc) const;
  void bounding_box(std::vector<std::vector<double>> args, const class location& loc);
  void point(std::vector<std::vector<double>> args, const class location& loc);
  void singular(const std::string& kind, std::vector<SingularItem> items, Flags flags,
                const class location& loc, const class location& kind_loc);
  // identify KIND S1 S2 [flags]; or identify closeedges F S1 S2 [flags];
  void identify(const std::string& kind, const std::vector<std::string>& names, const Flags& flags,
                const class location& kind_loc, const std::vector<class location>& name_locs);
  int binary(Expr::Kind kind, int a, int b, const class location& loc);
  int ref(const std::string& name, const class location& loc);
  int primitive(const std::string& name, std::vector<std::vector<double>> args,
                const class location& loc);
  void curve2d(const std::string& name, std::vector<std::vector<double>> groups,
               const class location& name_loc);
  int revolution(std::vector<std::vector<double>> args, const std::string& curve,
                 const class location& loc, const class location& curve_loc);
  void curve3d(const std::string& name, std::vector<std::vector<double>> groups,
               const class location& name_loc);
  // extrusion (path; profile; d): d must be 3 numbers.
  int extrusion(const std::string& path, const std::string& profile, std::vector<double> d,
                const class location& loc, const class location& path_loc,
                const class location& profile_loc);
  int transform(const std::string& name, std::vector<std::vector<double>> args, int solid,
                const class location& loc);
  // value: nullptr for a flag without "=", else its single number.
  void apply_flag(Flags& f, const std::string& flag, const std::vector<double>* value,
                  const class location& loc) const;
  void apply_flag_vector(Flags& f, const std::string& flag, const std::vector<double>& v,
                         const class location& loc) const;
  // -bcname=NAME, -material=NAME.
  void apply_flag_string(Flags& f, const std::string& flag, const std::string& value,
                         const class location& loc) const;
  // boundarycondition (bc set) / boundaryconditionname (name set).
  void bc_statement(const std::string& solid, const std::string& tlo, const double* bc,
                    const std::string& name, const class location& at, const class location& solid_loc,
                    const class location& tlo_loc, const class location& value_loc);
  [[noreturn]] void fail(const class location& loc, const std::string& message) const;
  // Every token the parser reads, so that a syntax error knows the token
  // before its lookahead.
  void note_token(const Parser::symbol_type& t);
  // A syntax error at lookahead la: a mistyped keyword, operator or
  // primitive gets "did you mean", the rest Bison's "unexpected X,
  // expecting A or B" (up to four expected tokens, as Bison words it).
  [[noreturn]] void syntax_error(const class location& loc, Parser::symbol_kind_type la,
                                 const std::vector<Parser::symbol_kind_type>& expected) const;
  static SourceLoc loc_of(const position& p) { return {p.line, p.column}; }

  std::string file;
  class location loc;  // current scanner position
  Ast ast;
  // Scanner state: open parentheses and brackets, and whether a
  // "define" statement is being read (both decide what "-r" is).
  int nesting = 0;
  bool in_define = false;

  // Solid expressions are walked recursively (building, bounding boxes,
  // classification): their height, counting through references to earlier
  // solids, is bounded so that hostile input (100000 nested "not") is an
  // error rather than a stack overflow.
  static constexpr int kMaxDepth = 1000;

 private:
  struct Seen {
    Parser::symbol_kind_type kind = Parser::symbol_kind::S_YYEMPTY;
    std::string text;  // of a name
    class location loc;
  };
  int added(int expr, int depth, const class location& loc);
  int bc_number(double v, const class location& loc) const;
  Seen last_, before_last_;
  Parser::symbol_kind_type before_before_last_kind_ = Parser::symbol_kind::S_YYEMPTY;
  struct Constant {
    double value;
    SourceLoc loc;
  };
  std::unordered_map<std::string, Constant> constants_;
  std::vector<int> depth_;                           // per ast.exprs entry
  std::unordered_map<std::string, int> solid_depth_;  // per solid name
  size_t solids_seen_ = 0;                           // of ast.solids
};

}  // namespace mg::csg
