// graspscope: engine/core/parallel.cpp — how many threads graspscope may use.
#include "engine/core/parallel.h"

#include <sched.h>

#include <atomic>

namespace graspscope {
namespace {

std::atomic<unsigned> limit{0};  // 0: the affinity mask decides

}  // namespace

unsigned availableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) {
    const int n = CPU_COUNT(&set);
    if (n > 0) return static_cast<unsigned>(n);
  }
  return std::max(1u, std::thread::hardware_concurrency());
}

unsigned setThreadLimit(unsigned n) {
  return limit.exchange(n);
}

unsigned threadLimit() {
  return limit.load();
}

unsigned workerCount() {
  const unsigned n = limit.load();
  return n > 0 ? n : availableCpus();
}

}  // namespace graspscope
