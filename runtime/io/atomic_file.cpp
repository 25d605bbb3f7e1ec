#include "io/atomic_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "io/io_error.h"

namespace mg::io {

AtomicFile::AtomicFile(const std::string& path, bool binary) : path_(path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.filename().empty()) throw IoError("cannot write '" + path + "': not a file name");
  // Same folder as the target, so that the final rename never crosses file
  // systems; pid in the name so that concurrent writers do not collide.
  temp_ = (p.parent_path() / ("." + p.filename().string() + ".tmp" + std::to_string(::getpid())))
              .string();
  errno = 0;
  out_.open(temp_, binary ? std::ios::out | std::ios::trunc | std::ios::binary
                          : std::ios::out | std::ios::trunc);
  if (!out_) {
    std::string why = errno ? std::strerror(errno) : "cannot create file";
    throw IoError("cannot write '" + path + "': " + why);
  }
}

AtomicFile::~AtomicFile() {
  if (!committed_) {
    out_.close();
    std::remove(temp_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  bool ok = bool(out_);
  out_.close();
  ok = ok && !out_.fail();
  if (!ok) {
    std::remove(temp_.c_str());
    committed_ = true;
    throw IoError("cannot write '" + path_ + "': write error (disk full?)");
  }
  if (std::rename(temp_.c_str(), path_.c_str()) != 0) {
    std::string why = std::strerror(errno);
    std::remove(temp_.c_str());
    committed_ = true;
    throw IoError("cannot write '" + path_ + "': " + why);
  }
  committed_ = true;
}

}  // namespace mg::io
