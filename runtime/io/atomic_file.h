// A file written under a temporary name in the target's folder and renamed
// onto the target by commit(), so that a crash or an error never leaves a
// half-written file under the requested name (issue 7). Without commit()
// the destructor removes the temporary file.
#pragma once

#include <fstream>
#include <string>

namespace mg::io {

class AtomicFile {
 public:
  // Opens the temporary file; throws IoError naming `path` if it cannot.
  explicit AtomicFile(const std::string& path, bool binary = false);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  // Flushes, checks for write errors, renames onto the target; throws
  // IoError naming the path on failure.
  void commit();

  const std::string& path() const { return path_; }
  const std::string& temp_path() const { return temp_; }

 private:
  std::string path_, temp_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace mg::io
