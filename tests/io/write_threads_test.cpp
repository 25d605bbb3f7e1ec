// The .vol writer on several threads (issue 18): the tets and points are
// formatted side by side in blocks and written in block order, so the file
// is the same, byte for byte, for any thread count.
#include <gtest/gtest.h>

#include <sstream>

#include "io/vol_format.h"
#include "mesh/mesh_samples.h"

namespace mg {
namespace {

TEST(WriteThreads, VolIsTheSameForAnyThreadCount) {
  // 162,000 tets (10 blocks of 16,384 lines, in rounds of 4 per thread) and
  // 29,791 points (2 blocks), coordinates with all their digits.
  const Mesh m = samples::grid_cube(30, 0.1);
  std::ostringstream one;
  io::write_vol(m, one, nullptr, 1);
  ASSERT_GT(one.str().size(), 4000000u);
  for (int threads : {2, 3, 8}) {
    std::ostringstream os;
    io::write_vol(m, os, nullptr, threads);
    EXPECT_TRUE(os.str() == one.str()) << threads;
  }
}

}  // namespace
}  // namespace mg
