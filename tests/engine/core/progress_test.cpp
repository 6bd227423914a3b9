// graspscope: tests/engine/core/progress_test.cpp — a bar that ends early does not claim "done".
#include <gtest/gtest.h>

#include "engine/core/progress.h"

namespace graspscope {
namespace {

TEST(Progress, EndingShortOfTheTotalSaysStoppedNotDone) {
  ::testing::internal::CaptureStderr();
  {
    Progress bar("epoch 1", 5);
    bar.advance(2);
  }  // destroyed early, like a job interrupted by Ctrl-C
  const std::string early = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(early.find("epoch 1: 2/5 stopped after"), std::string::npos) << early;
  EXPECT_EQ(early.find("done in"), std::string::npos) << early;

  ::testing::internal::CaptureStderr();
  {
    Progress bar("labels", 3);
    bar.advance(3);
    bar.finish();
  }
  const std::string full = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(full.find("labels: 3/3 done in"), std::string::npos) << full;
}

}  // namespace
}  // namespace graspscope
