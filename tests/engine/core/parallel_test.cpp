// graspscope: tests/engine/core/parallel_test.cpp — how many threads graspscope starts.
#include <gtest/gtest.h>
#include <sched.h>

#include <atomic>
#include <set>
#include <thread>

#include "engine/core/parallel.h"

namespace graspscope {
namespace {

TEST(Parallel, WorkersFollowTheAffinityMaskAndTheLimit) {
  cpu_set_t all;
  ASSERT_EQ(sched_getaffinity(0, sizeof all, &all), 0);
  EXPECT_EQ(availableCpus(), unsigned(CPU_COUNT(&all)));
  EXPECT_EQ(workerCount(), availableCpus());
  {
    const ThreadLimitScope one(1);
    EXPECT_EQ(workerCount(), 1u);
    std::set<std::thread::id> ids;
    std::atomic<int> calls{0};
    parallelFor(10000, [&](std::size_t, std::size_t) {
      ++calls;
      ids.insert(std::this_thread::get_id());
    });
    EXPECT_EQ(calls.load(), 1);  // one chunk, on the caller
    EXPECT_EQ(*ids.begin(), std::this_thread::get_id());
  }
  EXPECT_EQ(threadLimit(), 0u);
  // Pinned to one CPU (as `taskset -c 0` does), the default is one worker.
  cpu_set_t one;
  CPU_ZERO(&one);
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &all)) {
      CPU_SET(c, &one);
      break;
    }
  ASSERT_EQ(sched_setaffinity(0, sizeof one, &one), 0);
  const unsigned pinned = workerCount();
  sched_setaffinity(0, sizeof all, &all);
  EXPECT_EQ(pinned, 1u);
}

}  // namespace
}  // namespace graspscope
