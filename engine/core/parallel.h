// graspscope: engine/core/parallel.h
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace graspscope {

/// Number of worker threads graspscope uses: the hardware threads (at least 1).
inline unsigned workerCount() {
  return std::max(1u, std::thread::hardware_concurrency());
}

/// Calls body(begin, end) on contiguous chunks of [0, n) from up to workerCount() threads.
/// Chunks are fixed by n and the thread count, so results written per index are
/// deterministic. body must not throw.
template <class Body>
void parallelFor(std::size_t n, Body body, std::size_t minChunk = 64) {
  const std::size_t threads =
      std::min<std::size_t>(workerCount(), std::max<std::size_t>(1, n / minChunk));
  if (threads <= 1) {
    body(std::size_t{0}, n);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (std::size_t t = 0; t < threads; ++t) {
    const std::size_t b = t * chunk, e = std::min(n, b + chunk);
    if (b < e) pool.emplace_back([=] { body(b, e); });
  }
  for (auto& th : pool)
    th.join();
}

}  // namespace graspscope
