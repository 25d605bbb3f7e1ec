// The --report JSON (issue 7): one object whose keys each stage adds, in
// the order they are added, written also when meshing fails (then with
// "ok": false and the error).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mg::app {

class Report {
 public:
  void set(const std::string& key, double v);
  void set(const std::string& key, long long v);
  void set(const std::string& key, int v) { set(key, static_cast<long long>(v)); }
  void set(const std::string& key, bool v);
  void set(const std::string& key, const std::string& v);
  void set(const std::string& key, const char* v) { set(key, std::string(v)); }
  // A value that is already JSON (an object or array from a stage).
  void set_json(const std::string& key, const std::string& json);

  std::string to_json() const;
  // Writes atomically (io::AtomicFile); throws io::IoError naming the path.
  void write(const std::string& path) const;

 private:
  void put(const std::string& key, std::string json);
  std::vector<std::pair<std::string, std::string>> items_;
};

std::string json_string(const std::string& s);
// This process's peak resident set so far, in bytes (Linux VmHWM, else
// getrusage ru_maxrss; a high-water mark: it never goes down); 0 where the
// system does not say.
long long peak_rss_bytes();
std::string json_number(double v);

}  // namespace mg::app
