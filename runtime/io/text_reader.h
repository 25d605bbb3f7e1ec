// Whitespace-separated tokens of a text mesh file, with their 1-based line
// and column, so that every reader reports "file:line:col: error: ...".
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace mg::io {

class TextReader {
 public:
  // Reads the whole file; throws IoError naming the path if it cannot.
  static TextReader from_file(const std::string& path);
  TextReader(std::string name, std::string text, char comment = 0);

  void set_comment(char c) { comment_ = c; }
  // Collect the text of every comment skipped from now on (after the
  // comment character, up to the end of its line).
  void keep_comments() { keep_comments_ = true; }
  const std::vector<std::string>& comments() const { return comments_; }
  // Next token, or empty at the end of the file.
  std::string_view next();
  std::string_view peek();
  bool at_end();
  // Next token as a number; error naming what was expected otherwise.
  long long integer(const char* what);
  double real(const char* what);
  // A count of following items: an integer >= 0.
  long long count(const char* what);
  // Next token must equal `word`.
  void expect(std::string_view word);
  // The rest of the current line (after the last token read), trimmed.
  std::string rest_of_line();

  // Position of the last token returned by next().
  int line() const { return tok_line_; }
  int col() const { return tok_col_; }
  const std::string& name() const { return name_; }
  // Throws ParseError at the last token (or at the end of the file).
  [[noreturn]] void fail(const std::string& what) const;
  [[noreturn]] void fail_at(int line, int col, const std::string& what) const;

 private:
  void skip_space();
  std::string name_, text_;
  char comment_;
  bool keep_comments_ = false;
  std::vector<std::string> comments_;
  size_t comments_end_ = 0;
  size_t pos_ = 0;
  int line_ = 1, col_ = 1;
  int tok_line_ = 1, tok_col_ = 1;
};

}  // namespace mg::io
