#pragma once
// A scope guard that sets the OpenMP thread count and restores it on exit (shared by the tests).
#include <omp.h>

namespace wcmps::testing {

struct ThreadCount {
  int saved = omp_get_max_threads();
  explicit ThreadCount(int n) { omp_set_num_threads(n); }
  ~ThreadCount() { omp_set_num_threads(saved); }
  ThreadCount(const ThreadCount&) = delete;
  ThreadCount& operator=(const ThreadCount&) = delete;
};

}  // namespace wcmps::testing
