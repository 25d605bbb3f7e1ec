// Buffered text output of numbers with std::to_chars: shortest round-trip
// form for doubles (so a written mesh reads back bit for bit) and several
// times faster than iostream formatting on meshes of a million elements.
#pragma once

#include <charconv>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>

namespace mg::io {

class TextOut {
 public:
  explicit TextOut(std::ostream& os) : os_(os) { buf_.reserve(kFlush + 256); }
  ~TextOut() { flush(); }
  TextOut(const TextOut&) = delete;
  TextOut& operator=(const TextOut&) = delete;

  TextOut& operator<<(std::string_view s) { buf_.append(s); maybe_flush(); return *this; }
  TextOut& operator<<(char c) { buf_.push_back(c); return *this; }
  TextOut& operator<<(const char* s) { return *this << std::string_view(s); }
  TextOut& operator<<(const std::string& s) { return *this << std::string_view(s); }
  TextOut& operator<<(int v) { return num(v); }
  TextOut& operator<<(long v) { return num(v); }
  TextOut& operator<<(long long v) { return num(v); }
  TextOut& operator<<(unsigned v) { return num(v); }
  TextOut& operator<<(unsigned long v) { return num(v); }
  TextOut& operator<<(unsigned long long v) { return num(v); }
  TextOut& operator<<(double v) { return num(v); }

  void flush() {
    os_.write(buf_.data(), std::streamsize(buf_.size()));
    buf_.clear();
  }

 private:
  static constexpr size_t kFlush = 1 << 20;
  template <class T>
  TextOut& num(T v) {
    char tmp[32];
    auto r = std::to_chars(tmp, tmp + sizeof tmp, v);
    buf_.append(tmp, r.ptr);
    maybe_flush();
    return *this;
  }
  void maybe_flush() {
    if (buf_.size() >= kFlush) flush();
  }
  std::ostream& os_;
  std::string buf_;
};

}  // namespace mg::io
