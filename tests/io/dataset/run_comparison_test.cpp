// graspscope: tests/io/dataset/run_comparison_test.cpp — two runs compared: deltas and their
// split by cause on hand-made runs, and every difference that makes them incomparable named.
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "io/dataset/run_comparison.h"

namespace graspscope::io {
namespace {

// A run of one scene with frames 0 and 1: earned `ap` everywhere, the rest lost to `cause`.
EvalRun oneSceneRun(double ap, LossCause cause, std::size_t topK = 50) {
  EvalRun r;
  r.dataset = "ds";
  r.camera = "kinect";
  r.topK = topK;
  SceneScore s;
  s.scene = 3;
  for (int f = 0; f < 2; ++f) {
    FrameScore fs;
    fs.frame = f;
    fs.ap = ap;
    fs.shares.earned.fill(ap);
    fs.shares.lost[static_cast<std::size_t>(cause)].fill(1 - ap);
    s.frames.push_back(fs);
  }
  r.scenes.push_back(s);
  summariseRun(r, {{"test", {3}, 0, 0, 0, {}}});
  return r;
}

TEST(RunComparison, DeltaSplitsByCauseAsTheDifferenceOfTheDecompositions) {
  const EvalRun a = oneSceneRun(0.6, LossCause::Collision);
  const EvalRun b = oneSceneRun(0.7, LossCause::NoForceClosure);
  const RunComparison c = compareRuns(a, b, "a.json", "b.json");
  ASSERT_EQ(c.frames.size(), 2u);
  ASSERT_EQ(c.scenes.size(), 1u);
  ASSERT_EQ(c.splits.size(), 1u);
  for (const ComparedScore* s : {&c.frames[0], &c.scenes[0], &c.splits[0], &c.overall}) {
    EXPECT_NEAR(s->delta, 0.1, 1e-12);
    // B lost 0.4 less to collision and 0.3 more to force closure: delta = −(−0.4 + 0.3).
    EXPECT_NEAR(s->deltaLost[static_cast<std::size_t>(LossCause::Collision)], -0.4, 1e-12);
    EXPECT_NEAR(s->deltaLost[static_cast<std::size_t>(LossCause::NoForceClosure)], 0.3, 1e-12);
    double sum = 0;
    for (double d : s->deltaLost)
      sum += d;
    EXPECT_NEAR(s->delta, -sum, 1e-12);
  }
  EXPECT_EQ(c.statistics.better, 1u);
  const std::string json = runComparisonJson(c);
  EXPECT_NE(json.find("\"bootstrap_ci95\""), std::string::npos);
  EXPECT_NE(json.find("\"delta_by_cause\""), std::string::npos);
}

TEST(RunComparison, IncomparableRunsAreRefusedWithTheDifferenceNamed) {
  const EvalRun a = oneSceneRun(0.5, LossCause::Empty);
  const auto refusal = [&](EvalRun b) {
    try {
      (void)compareRuns(a, b, "a.json", "b.json");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EvalRun other = a;
  other.camera = "realsense";
  EXPECT_NE(refusal(other).find("the cameras differ (kinect vs realsense)"), std::string::npos);
  other = a;
  other.dataset = "elsewhere";
  EXPECT_NE(refusal(other).find("the datasets differ"), std::string::npos);
  EXPECT_NE(refusal(oneSceneRun(0.5, LossCause::Empty, 10)).find("the top-K differ (50 vs 10)"),
            std::string::npos);
  other = a;
  other.scenes[0].frames.pop_back();
  const std::string frames = refusal(other);
  EXPECT_NE(frames.find("the frames evaluated differ (2 frames, 1 only here (first: scene 3 "
                        "frame 1) vs 1 frames)"),
            std::string::npos)
      << frames;
  other = a;
  other.decomposed = false;
  EXPECT_NE(refusal(other).find("b.json: has no AP decomposition"), std::string::npos);
}

}  // namespace
}  // namespace graspscope::io
