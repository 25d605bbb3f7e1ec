/* Scanner of the rule language. calc++ style: the driver owns the location;
   a bad character throws RuleParser::syntax_error with its location. */
%{
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <string>
#include "rulec/driver.h"
#include "rule_parser.hpp"
%}

%option noyywrap nounput noinput batch never-interactive
%option prefix="rulelex_"

%{
#define YY_USER_ACTION loc.columns(yyleng);
%}

id      [a-zA-Z_][a-zA-Z_0-9]*
int     [0-9]+
exp     [eE][+-]?[0-9]+
float   ([0-9]+\.[0-9]*{exp}?)|(\.[0-9]+{exp}?)|([0-9]+{exp})
blank   [ \t\r]

%%
%{
  rulec::location& loc = drv.location;
  loc.step();
%}
{blank}+    loc.step();
\n+         loc.lines(yyleng); loc.step();
"#".*       loc.step();

"dimension"   return rulec::RuleParser::make_DIMENSION(loc);
"const"       return rulec::RuleParser::make_CONST(loc);
"rule"        return rulec::RuleParser::make_RULE(loc);
"variant"     return rulec::RuleParser::make_VARIANT(loc);
"penalty"     return rulec::RuleParser::make_PENALTY(loc);
"widen"       return rulec::RuleParser::make_WIDEN(loc);
"minclass"    return rulec::RuleParser::make_MINCLASS(loc);
"minquality"  return rulec::RuleParser::make_MINQUALITY(loc);
"points"      return rulec::RuleParser::make_POINTS(loc);
"front"       return rulec::RuleParser::make_FRONT(loc);
"new"         return rulec::RuleParser::make_NEW(loc);
"newfront"    return rulec::RuleParser::make_NEWFRONT(loc);
"elements"    return rulec::RuleParser::make_ELEMENTS(loc);
"freezone"    return rulec::RuleParser::make_FREEZONE(loc);
"tol"         return rulec::RuleParser::make_TOL(loc);
"axes"        return rulec::RuleParser::make_AXES(loc);
"delete"      return rulec::RuleParser::make_DELETE(loc);
"keep"        return rulec::RuleParser::make_KEEP(loc);
"dev"         return rulec::RuleParser::make_DEV(loc);

";"   return rulec::RuleParser::make_SEMI(loc);
","   return rulec::RuleParser::make_COMMA(loc);
"("   return rulec::RuleParser::make_LPAREN(loc);
")"   return rulec::RuleParser::make_RPAREN(loc);
"["   return rulec::RuleParser::make_LBRACKET(loc);
"]"   return rulec::RuleParser::make_RBRACKET(loc);
"{"   return rulec::RuleParser::make_LBRACE(loc);
"}"   return rulec::RuleParser::make_RBRACE(loc);
"="   return rulec::RuleParser::make_ASSIGN(loc);
"+"   return rulec::RuleParser::make_PLUS(loc);
"-"   return rulec::RuleParser::make_MINUS(loc);
"*"   return rulec::RuleParser::make_STAR(loc);
"/"   return rulec::RuleParser::make_SLASH(loc);

{int} {
  errno = 0;
  long n = std::strtol(yytext, nullptr, 10);
  if (errno || n > 1000000000L)
    throw rulec::RuleParser::syntax_error(loc, "integer out of range: " + std::string(yytext));
  return rulec::RuleParser::make_INTEGER(static_cast<int>(n), loc);
}
{float} {
  errno = 0;
  double v = std::strtod(yytext, nullptr);
  if (errno == ERANGE)
    throw rulec::RuleParser::syntax_error(loc, "number out of range: " + std::string(yytext));
  return rulec::RuleParser::make_NUMBER(v, loc);
}
{id}  return rulec::RuleParser::make_IDENT(yytext, loc);
\"[^"\n]*\"  return rulec::RuleParser::make_STRING(std::string(yytext + 1, yyleng - 2), loc);
\"[^"\n]*    throw rulec::RuleParser::syntax_error(loc, "unterminated string");
.     {
  // Bytes outside printable ASCII (binary garbage, NUL) as \xNN, so that
  // the message stays one readable line.
  const unsigned char c = static_cast<unsigned char>(yytext[0]);
  char shown[8];
  std::snprintf(shown, sizeof shown, c >= 0x20 && c < 0x7f ? "%c" : "\\x%02X", c);
  throw rulec::RuleParser::syntax_error(loc, "invalid character '" + std::string(shown) + "'");
}
<<EOF>>  return rulec::RuleParser::make_END(loc);
%%

namespace rulec {

void Driver::scan_begin(const std::string& text) {
  buffer_ = rulelex__scan_bytes(text.data(), static_cast<int>(text.size()));
}

void Driver::scan_end() {
  rulelex__delete_buffer(static_cast<YY_BUFFER_STATE>(buffer_));
  buffer_ = nullptr;
}

}  // namespace rulec
