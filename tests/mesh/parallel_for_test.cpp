// parallel_for and parallel_sort (mesh/parallel_for.h): every task once,
// the first error rethrown, and a sort equal to std::sort for any thread
// count (what the stages' byte-identical meshes rely on).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include "mesh/parallel_for.h"

namespace mg {
namespace {

TEST(ParallelFor, RunsEveryTaskOnce) {
  for (int threads : {1, 2, 3, 8})
    for (long long n : {0LL, 1LL, 5LL, 1000LL}) {
      std::vector<std::atomic<int>> seen(static_cast<size_t>(n));
      parallel_for(n, threads, [&](long long i) { ++seen[size_t(i)]; });
      for (long long i = 0; i < n; ++i) EXPECT_EQ(seen[size_t(i)].load(), 1) << threads << " threads, task " << i;
    }
}

TEST(ParallelFor, RethrowsATasksError) {
  for (int threads : {1, 2, 4}) {
    std::atomic<int> ran{0};
    EXPECT_THROW(parallel_for(100, threads,
                              [&](long long i) {
                                ++ran;
                                if (i == 7) throw std::runtime_error("task 7");
                              }),
                 std::runtime_error);
    EXPECT_GE(ran.load(), 8);
  }
}

TEST(ParallelFor, BlocksCoverTheRange) {
  EXPECT_EQ(num_blocks(0, 10), 0);
  EXPECT_EQ(num_blocks(1, 10), 1);
  EXPECT_EQ(num_blocks(10, 10), 1);
  EXPECT_EQ(num_blocks(11, 10), 2);
}

TEST(ParallelSort, SameAsStdSortForAnyThreadCount) {
  std::mt19937_64 rng(18);
  for (size_t n : {size_t(0), size_t(100), size_t(5000), size_t(200000)}) {
    // Distinct pairs (the second member is the index), many equal firsts.
    std::vector<std::pair<std::uint64_t, std::uint32_t>> v(n);
    for (size_t i = 0; i < n; ++i) v[i] = {rng() % (n / 8 + 1), std::uint32_t(i)};
    std::vector<std::pair<std::uint64_t, std::uint32_t>> want = v;
    std::sort(want.begin(), want.end());
    for (int threads : {1, 2, 3, 4, 8, 16}) {
      auto got = v;
      parallel_sort(got.data(), got.data() + got.size(), threads);
      EXPECT_TRUE(got == want) << n << " elements, " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace mg
