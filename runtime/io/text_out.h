// Buffered text output of numbers with std::to_chars: shortest round-trip
// form for doubles (so a written mesh reads back bit for bit) and several
// times faster than iostream formatting on meshes of a million elements.
#pragma once

#include <charconv>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/parallel_for.h"

namespace mg::io {

class TextOut {
 public:
  explicit TextOut(std::ostream& os) : os_(&os) { buf_.reserve(kFlush + 256); }
  // Into a string only (str()): a block of put_lines.
  TextOut() = default;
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
    if (!os_) return;
    os_->write(buf_.data(), std::streamsize(buf_.size()));
    buf_.clear();
  }
  const std::string& str() const { return buf_; }
  // Text formatted elsewhere, after what is buffered.
  void write_raw(std::string_view s) {
    flush();
    os_->write(s.data(), std::streamsize(s.size()));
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
    if (os_ && buf_.size() >= kFlush) flush();
  }
  std::ostream* os_ = nullptr;
  std::string buf_;
};

// put(out, i) for i in [0, n): the lines of a mesh's items, formatted side
// by side on `threads` in fixed blocks of items and written in block order
// (issue 18), so the bytes are the same for any thread count.
template <class F>
void put_lines(TextOut& o, long long n, int threads, F&& put) {
  constexpr long long kBlock = 1 << 14;
  const long long nb = num_blocks(n, kBlock);
  if (threads <= 1 || nb <= 1) {
    for (long long i = 0; i < n; ++i) put(o, i);
    return;
  }
  // A few blocks per thread at a time: the text of a million tets is ~40 MB.
  const long long round = 4LL * threads;
  for (long long b0 = 0; b0 < nb; b0 += round) {
    const long long b1 = std::min(nb, b0 + round);
    std::vector<TextOut> blocks(size_t(b1 - b0));
    parallel_for(b1 - b0, threads, [&](long long k) {
      TextOut& out = blocks[size_t(k)];
      for (long long i = (b0 + k) * kBlock, e = std::min(n, i + kBlock); i < e; ++i) put(out, i);
    });
    for (const TextOut& b : blocks) o.write_raw(b.str());
  }
}

}  // namespace mg::io
