// graspscope: bench/bench_timer.h — medians of repeated wall-clock measurements.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace graspscope::bench {

/// Runs `body` `repeats` times and returns each duration in milliseconds.
inline std::vector<double> timeRepeated(int repeats, const std::function<void()>& body) {
  std::vector<double> ms;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    body();
    const auto t1 = std::chrono::steady_clock::now();
    ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
  }
  return ms;
}

inline double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// One row of a Markdown table: stage, median, min, max, repeats.
inline void printRow(const std::string& stage, const std::vector<double>& ms) {
  std::printf("| %s | %.1f | %.1f | %.1f | %zu |\n", stage.c_str(), median(ms),
              *std::min_element(ms.begin(), ms.end()), *std::max_element(ms.begin(), ms.end()),
              ms.size());
  std::fflush(stdout);
}

inline void printHeader(const std::string& title) {
  std::printf("\n%s\n\n| stage | median ms | min ms | max ms | runs |\n|---|---|---|---|---|\n",
              title.c_str());
}

}  // namespace graspscope::bench
