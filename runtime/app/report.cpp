#include "app/report.h"

#include <charconv>
#include <cmath>
#include <cstdio>

#include <sys/resource.h>

#include "io/atomic_file.h"

namespace mg::app {

std::string json_string(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      out += buf;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string json_number(double v) {
  if (!std::isfinite(v)) return "null";
  // Shortest text that reads back as the same double: figures in the
  // report compare exactly with those of other tools.
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

long long peak_rss_bytes() {
  // VmHWM of /proc/self/status: the peak of this program's own address
  // space. ru_maxrss is the fallback only: it survives exec, so a child of
  // a large process (a Python harness) starts at its parent's size.
  if (std::FILE* f = std::fopen("/proc/self/status", "r")) {
    char line[256];
    long long kib = -1;
    while (std::fgets(line, sizeof line, f))
      if (std::sscanf(line, "VmHWM: %lld kB", &kib) == 1) break;
    std::fclose(f);
    if (kib >= 0) return kib * 1024;
  }
  rusage ru{};
  if (getrusage(RUSAGE_SELF, &ru) != 0) return 0;
  return static_cast<long long>(ru.ru_maxrss) * 1024;  // Linux: kibibytes
}

void Report::put(const std::string& key, std::string json) {
  for (auto& [k, v] : items_)
    if (k == key) {
      v = std::move(json);
      return;
    }
  items_.emplace_back(key, std::move(json));
}

void Report::set(const std::string& key, double v) { put(key, json_number(v)); }
void Report::set(const std::string& key, long long v) { put(key, std::to_string(v)); }
void Report::set(const std::string& key, bool v) { put(key, v ? "true" : "false"); }
void Report::set(const std::string& key, const std::string& v) { put(key, json_string(v)); }
void Report::set_json(const std::string& key, const std::string& json) { put(key, json); }

std::string Report::to_json() const {
  std::string out = "{\n";
  for (size_t i = 0; i < items_.size(); ++i)
    out += "  " + json_string(items_[i].first) + ": " + items_[i].second + (i + 1 < items_.size() ? ",\n" : "\n");
  return out + "}\n";
}

void Report::write(const std::string& path) const {
  io::AtomicFile f(path);
  f.stream() << to_json();
  f.commit();
}

}  // namespace mg::app
