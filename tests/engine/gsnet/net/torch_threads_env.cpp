// graspscope: tests/engine/gsnet/net/torch_threads_env.cpp — the torch suite's thread count, set
// once for the whole test binary: 2 intra-op threads (the VM's cores) unless
// GRASPSCOPE_TORCH_THREADS says otherwise.
#include <gtest/gtest.h>

#include <ATen/Parallel.h>
#include <algorithm>
#include <cstdlib>

namespace {

class TorchThreads : public ::testing::Environment {
 public:
  void SetUp() override {
    const char* n = std::getenv("GRASPSCOPE_TORCH_THREADS");
    at::set_num_threads(n != nullptr ? std::max(1, std::atoi(n)) : 2);
  }
};
[[maybe_unused]] ::testing::Environment* const kThreadsEnv =
    ::testing::AddGlobalTestEnvironment(new TorchThreads);

}  // namespace
