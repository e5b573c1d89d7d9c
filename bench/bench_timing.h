// Timing helpers shared by the benchmark programs: wall and thread-CPU
// milliseconds and quantiles of samples.
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <vector>

namespace vrpc::bench {

/// The wall clock the benchmarks time with.
using Clock = std::chrono::steady_clock;

/// Wall milliseconds since `t0`.
inline double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

/// This thread's CPU time, ms (less sensitive than wall time to other
/// processes on a shared machine).
inline double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}

/// The q-quantile of `v` (nearest rank), NaN when empty.
inline double quantile(std::vector<double> v, double q) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<std::size_t>(q * (v.size() - 1) + 0.5))];
}

}  // namespace vrpc::bench
