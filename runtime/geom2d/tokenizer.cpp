#include "geom2d/tokenizer.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace mg::geom2d {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_alpha(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; }

Token::Kind classify(std::string_view s) {
  const char c0 = s[0];
  const char c1 = s.size() > 1 ? s[1] : '\0';
  if (c0 == '-' && is_alpha(c1)) return Token::Kind::Flag;
  if (is_digit(c0) || ((c0 == '-' || c0 == '+' || c0 == '.') && (is_digit(c1) || c1 == '.')))
    return Token::Kind::Number;
  return Token::Kind::Word;
}

}  // namespace

bool parse_double(std::string_view s, double& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end && std::isfinite(out);
}

bool parse_int(std::string_view s, int& out) {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  auto [p, ec] = std::from_chars(s.data(), end, out);
  return ec == std::errc() && p == end;
}

Tokenizer::Tokenizer(std::string_view text, std::string file) : file_(std::move(file)) {
  int line = 1, col = 1;
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (text.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // UTF-8 byte order mark
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      col = 1;
      ++i;
    } else if (is_space(c)) {
      ++col;
      ++i;
    } else if (c == '#') {
      while (i < n && text[i] != '\n') ++i;
    } else {
      const std::size_t start = i;
      const int start_col = col;
      while (i < n && !is_space(text[i]) && text[i] != '#') {
        ++i;
        ++col;
      }
      std::string_view s = text.substr(start, i - start);
      tokens_.push_back(Token{classify(s), std::string(s), line, start_col});
    }
  }
  tokens_.push_back(Token{Token::Kind::End, "", line, col});
}

Token Tokenizer::next() {
  Token t = tokens_[pos_];
  if (pos_ + 1 < tokens_.size()) ++pos_;
  return t;
}

bool Tokenizer::next_on_same_line() const {
  return pos_ > 0 && tokens_[pos_].kind != Token::Kind::End &&
         tokens_[pos_].line == tokens_[pos_ - 1].line;
}

void Tokenizer::fail(const Token& t, const std::string& what) const { throw InputError(loc(t), what); }

double Tokenizer::number(const char* what) {
  const Token t = next();
  if (t.kind == Token::Kind::End) fail(t, std::string("unexpected end of file, expected ") + what);
  double v;
  if (t.kind != Token::Kind::Number || !parse_double(t.text, v))
    fail(t, std::string("bad number '") + t.text + "', expected " + what);
  return v;
}

int Tokenizer::integer(const char* what) {
  const Token t = next();
  if (t.kind == Token::Kind::End) fail(t, std::string("unexpected end of file, expected ") + what);
  int v;
  if (t.kind != Token::Kind::Number || !parse_int(t.text, v))
    fail(t, std::string("bad integer '") + t.text + "', expected " + what);
  return v;
}

}  // namespace mg::geom2d
