// Running build/bin/mesher from a test: exit status, stdout and stderr.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace mesher_test {

namespace fs = std::filesystem;

inline const std::string kMesher = std::string(MESHER_BINARY_DIR) + "/bin/mesher";

struct Result {
  int status = -1;
  std::string out, err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// This test process's own temporary folder, removed when the tests end
// (kept with MESHER_KEEP_TMP=1, for looking at what a failing test wrote).
inline fs::path tmp_dir() {
  static const fs::path d = fs::temp_directory_path() / ("mesher_cli_" + std::to_string(getpid()));
  return d;
}

struct TmpCleanup : ::testing::Environment {
  void TearDown() override {
    if (std::getenv("MESHER_KEEP_TMP")) return;
    std::error_code ec;
    fs::remove_all(tmp_dir(), ec);
  }
};
// One registration per test program (an inline variable is one object
// however many files include this header).
inline ::testing::Environment* const kTmpCleanup = ::testing::AddGlobalTestEnvironment(new TmpCleanup);

// A file in this test process's own temporary folder.
inline fs::path tmp(const std::string& name) {
  fs::create_directories(tmp_dir());
  return tmp_dir() / name;
}

inline Result mesher(const std::string& args) {
  const fs::path out = tmp("stdout"), err = tmp("stderr");
  const int rc = std::system((kMesher + " " + args + " >" + out.string() + " 2>" + err.string()).c_str());
  return {WIFEXITED(rc) ? WEXITSTATUS(rc) : -1, slurp(out), slurp(err)};
}

}  // namespace mesher_test
