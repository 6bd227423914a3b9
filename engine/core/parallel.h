// graspscope: engine/core/parallel.h
#pragma once

#include <algorithm>
#include <cstddef>
#include <thread>
#include <vector>

namespace graspscope {

/// The CPUs this process may run on (its affinity mask, as `taskset` sets it; at least 1).
unsigned availableCpus();

/// Threads graspscope uses from now on: n > 0 caps them (`--threads`, `threads=`), 0 goes
/// back to availableCpus(). Returns the previous setting, so a caller can restore it.
unsigned setThreadLimit(unsigned n);

/// The limit set by setThreadLimit (0: none).
unsigned threadLimit();

/// Number of worker threads graspscope uses: the thread limit if one is set, else the CPUs
/// of the affinity mask (a job under `taskset -c 0` gets one thread, not the machine's count).
unsigned workerCount();

/// Sets a thread limit for one call and puts the previous one back (Python's `threads=`).
class ThreadLimitScope {
 public:
  explicit ThreadLimitScope(unsigned n) : previous_(n ? setThreadLimit(n) : kKeep) {}
  ~ThreadLimitScope() {
    if (previous_ != kKeep) setThreadLimit(previous_);
  }
  ThreadLimitScope(const ThreadLimitScope&) = delete;
  ThreadLimitScope& operator=(const ThreadLimitScope&) = delete;

 private:
  static constexpr unsigned kKeep = ~0u;
  unsigned previous_;
};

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
