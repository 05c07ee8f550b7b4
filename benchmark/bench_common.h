// Shared by the benchmarks: best-of-N wall time in milliseconds.
#ifndef QUADPART_BENCHMARK_BENCH_COMMON_H
#define QUADPART_BENCHMARK_BENCH_COMMON_H

#include <algorithm>
#include <chrono>

template <typename F>
double best_ms(int repeat, F&& f) {
  double best = 1e300;
  for (int r = 0; r < repeat; ++r) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

#endif
