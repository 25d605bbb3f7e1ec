/* Scanner of the CSG geometry language (see csg_parser.y). Reentrant, with
   prefix csg so it can live beside the rule-language scanner. */
%{
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include "csg_parser.hpp"
#include "csg/driver.h"

#define YY_DECL mg::csg::Parser::symbol_type csglex(mg::csg::Driver& drv, yyscan_t yyscanner)
// Advance the location by the matched text before every action.
#define YY_USER_ACTION drv.loc.columns(yyleng);
using mg::csg::Parser;
%}

%option noyywrap nounput noinput batch reentrant never-interactive
%option prefix="csg"
%option nounistd

ID     [a-zA-Z_][a-zA-Z_0-9]*
DIGITS [0-9]+
EXP    [eE][+-]?{DIGITS}

%%
%{
  drv.loc.step();
  auto& loc = drv.loc;
%}
[ \t\r]+        { loc.step(); }
\n+             { loc.lines(yyleng); loc.step(); }
"#".*           { loc.step(); }

"("             { ++drv.nesting; return Parser::make_LPAREN(loc); }
")"             { --drv.nesting; return Parser::make_RPAREN(loc); }
"["             { ++drv.nesting; return Parser::make_LBRACKET(loc); }
"]"             { --drv.nesting; return Parser::make_RBRACKET(loc); }
";"             { if (drv.nesting <= 0) drv.in_define = false; return Parser::make_SEMI(loc); }
","             return Parser::make_COMMA(loc);
"="             return Parser::make_ASSIGN(loc);
"+"             return Parser::make_PLUS(loc);
"*"             return Parser::make_STAR(loc);
"/"             return Parser::make_SLASH(loc);
"-"{ID}         {
                  // Where a number is read (inside parentheses or brackets,
                  // and in "define constant x = a-b;"), "-r" is minus r.
                  if (drv.nesting > 0 || drv.in_define) {
                    yyless(1);
                    loc.end = loc.begin;
                    loc.columns(1);
                    return Parser::make_MINUS(loc);
                  }
                  return Parser::make_FLAG(std::string(yytext), loc);
                }
"-"             return Parser::make_MINUS(loc);

({DIGITS}("."[0-9]*)?|"."{DIGITS}){EXP}? {
                  // Overflow would be inf (1e999); underflow gives 0 or a
                  // denormal, which the primitives' own checks judge.
                  const double v = std::strtod(yytext, nullptr);
                  if (std::isinf(v))
                    throw Parser::syntax_error(loc, "number out of range: " + std::string(yytext));
                  return Parser::make_NUMBER(v, loc);
                }

{ID}            { return drv.word(yytext, loc); }

.               {
                  // Bytes outside printable ASCII (binary garbage, NUL) as
                  // \xNN, so that the message stays one readable line.
                  const unsigned char c = static_cast<unsigned char>(yytext[0]);
                  char shown[8];
                  std::snprintf(shown, sizeof shown, c >= 0x20 && c < 0x7f ? "%c" : "\\x%02X", c);
                  throw Parser::syntax_error(loc, "invalid character '" + std::string(shown) + "'");
                }
<<EOF>>         { drv.ast.end = drv.loc_of(loc.begin); return Parser::make_END(loc); }
%%

namespace mg::csg {

void Driver::scan_and_parse(const std::string& text) {
  yyscan_t scanner;
  csglex_init(&scanner);
  YY_BUFFER_STATE buf = csg_scan_bytes(text.data(), static_cast<int>(text.size()), scanner);
  struct Cleanup {
    yyscan_t s;
    YY_BUFFER_STATE b;
    ~Cleanup() { csg_delete_buffer(b, s); csglex_destroy(s); }
  } cleanup{scanner, buf};
  loc.initialize(&file);
  Parser parser(*this, scanner);
  parser.parse();
}

}  // namespace mg::csg
