// A loop over tasks on several threads (issue 18, "threads inside one
// domain"), for the stages' loops whose iterations are independent.
//
// The caller cuts its work into tasks that do not depend on the thread
// count (fixed blocks of a grid or of an array), so that what each task
// computes, and the order in which the caller then combines the tasks'
// results, are the same for any `threads`: the output stays byte-identical.
#pragma once

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace mg {

// Runs fn(i) for every i in [0, n), on up to `threads` threads (the caller's
// among them), tasks taken in increasing order. The first exception thrown
// by a task is rethrown here after all threads have stopped (tasks not yet
// started are skipped).
template <class F>
void parallel_for(long long n, int threads, F&& fn) {
  const long long t = std::min<long long>(std::max(1, threads), n);
  if (t <= 1) {
    for (long long i = 0; i < n; ++i) fn(i);
    return;
  }
  std::atomic<long long> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto work = [&] {
    for (long long i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < n;) {
      try {
        fn(i);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(size_t(t - 1));
  for (long long k = 1; k < t; ++k) pool.emplace_back(work);
  work();
  for (std::thread& th : pool) th.join();
  if (error) std::rethrow_exception(error);
}

// The blocks [begin, end) of a range of n items cut into pieces of `block`
// items (the last one shorter): the task count of parallel_for.
inline long long num_blocks(long long n, long long block) { return n <= 0 ? 0 : (n + block - 1) / block; }

// Sorts [first, last) ascending on up to `threads` threads: the range is
// cut at its median (std::nth_element), and so on up to 8 pieces, and the
// pieces are sorted side by side. With distinct elements (or equal ones
// that are alike) the result is std::sort's, for any thread count.
template <class T>
void parallel_sort(T* first, T* last, int threads) {
  int pieces = 1;
  while (pieces < std::min(threads, 8)) pieces *= 2;
  if (pieces == 1 || last - first < 4096) {
    std::sort(first, last);
    return;
  }
  std::vector<T*> cut{first, last};
  while (int(cut.size()) - 1 < pieces) {
    // Halve every piece (side by side: the pieces are disjoint). Piece i
    // writes its start and middle only (its end is piece i + 1's start:
    // two tasks writing it would race, if with the same value).
    std::vector<T*> next(2 * cut.size() - 1);
    next.back() = cut.back();
    parallel_for(static_cast<long long>(cut.size()) - 1, threads, [&](long long i) {
      T* a = cut[size_t(i)];
      T* b = cut[size_t(i) + 1];
      T* mid = a + (b - a) / 2;
      std::nth_element(a, mid, b);
      next[2 * size_t(i)] = a, next[2 * size_t(i) + 1] = mid;
    });
    cut.swap(next);
  }
  parallel_for(static_cast<long long>(cut.size()) - 1, threads,
               [&](long long i) { std::sort(cut[size_t(i)], cut[size_t(i) + 1]); });
}

}  // namespace mg
