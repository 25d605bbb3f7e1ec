// Tokenizer for Netgen's 2D spline geometry files (.in2d).
// The format is whitespace separated; '#' starts a comment to the end of the
// line. Tokens are numbers ("1", "-0.5", "2.5e-3"), words ("points",
// material names) and flags ("-bc=3", "-maxh=0.1", "-hpref"). A token that
// starts with '-' followed by a letter is a flag, otherwise '-' begins a
// number. Line and column (1-based) are kept for error messages.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "geom2d/input_error.h"

namespace mg::geom2d {

struct Token {
  enum class Kind { Number, Word, Flag, End };
  Kind kind = Kind::End;
  std::string text;
  int line = 0;
  int col = 0;
};

class Tokenizer {
 public:
  Tokenizer(std::string_view text, std::string file);

  const Token& peek() const { return tokens_[pos_]; }
  Token next();
  bool at_end() const { return peek().kind == Token::Kind::End; }
  // True if the next token is on the same line as the previous one.
  bool next_on_same_line() const;

  SourceLoc loc(const Token& t) const { return {file_, t.line, t.col}; }
  const std::string& file() const { return file_; }

  [[noreturn]] void fail(const Token& t, const std::string& what) const;

  // Reads a number token and converts it; errors name the token.
  double number(const char* what);
  int integer(const char* what);

 private:
  std::vector<Token> tokens_;
  std::size_t pos_ = 0;
  std::string file_;
};

// Strict conversions used by the tokenizer and for flag values: the whole
// text must be a finite number (resp. an integer). Return false otherwise.
bool parse_double(std::string_view s, double& out);
bool parse_int(std::string_view s, int& out);

}  // namespace mg::geom2d
