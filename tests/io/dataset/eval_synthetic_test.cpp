// graspscope: tests/io/dataset/eval_synthetic_test.cpp — the whole evaluation on a generated scene:
// its own ground-truth grasps score high, random grasps near zero, and reruns are identical.
#include <gtest/gtest.h>

#include <cstdio>
#include <iostream>

#include "io/dataset/eval_run.h"
#include "tests/io/dataset/eval_test_dataset.h"

namespace graspscope {
namespace {

io::EvalRun evaluate(const std::string& dump) {
  io::EvalRequest q;
  q.dataset = test::evalTestDataset().root;
  q.dump = dump;
  q.camera = "kinect";
  return io::evaluateDump(q);
}

void report(const char* name, const io::EvalRun& run) {
  std::cout << name << ": AP " << 100 * run.ap << ", AP0.8 " << 100 * run.ap08 << ", AP0.4 "
            << 100 * run.ap04 << "\n";
  for (const io::FrameScore& f : run.scenes.at(0).frames) {
    std::cout << "  frame " << f.frame << ": AP " << 100 * f.ap << "; grasps " << f.input
              << " → NMS " << f.afterNms << " → cap " << f.afterCap << " → evaluated "
              << f.evaluated << "; outcomes";
    for (int k = 0; k < 5; ++k)
      std::cout << " " << evalOutcomeName(static_cast<EvalOutcome>(k)) << " " << f.outcomes[k];
    std::cout << "\n";
  }
}

TEST(EvalSynthetic, GroundTruthScoresHighAndRandomGraspsNearZero) {
  const auto& d = test::evalTestDataset();
  const io::EvalRun gt = evaluate(d.gtDump), random = evaluate(d.randomDump);
  report("ground truth", gt);
  report("random", random);
  RecordProperty("gt_ap", std::to_string(100 * gt.ap));
  RecordProperty("random_ap", std::to_string(100 * random.ap));
  ASSERT_EQ(gt.scenes.size(), 1u);
  ASSERT_EQ(gt.scenes[0].frames.size(), 2u);
  for (const io::FrameScore& f : gt.scenes[0].frames) {
    EXPECT_GT(f.input, 100u);
    EXPECT_EQ(f.evaluated, 50u);  // five objects × ten, all above the cut
    EXPECT_TRUE(f.warning.empty()) << f.warning;
  }
  EXPECT_GT(gt.ap, 0.60);
  EXPECT_GT(gt.ap04, 0.60);  // the dump holds grasps labelled μ ≤ 0.4
  EXPECT_LT(random.ap, 0.05);
  EXPECT_GE(random.ap, 0.0);
  // The splits come from the dataset's splits.json ({"train": [], "test": [0]}).
  ASSERT_EQ(gt.splits.size(), 1u);
  EXPECT_EQ(gt.splits[0].name, "test");
  EXPECT_DOUBLE_EQ(gt.splits[0].ap, gt.ap);
}

TEST(EvalSynthetic, TheSameDumpScoresTheSameTwice) {
  const auto& d = test::evalTestDataset();
  const io::EvalRun a = evaluate(d.gtDump), b = evaluate(d.gtDump);
  std::cout << "ground truth twice: AP " << 100 * a.ap << " and " << 100 * b.ap << "\n";
  EXPECT_EQ(a.ap, b.ap);
  EXPECT_EQ(a.ap08, b.ap08);
  EXPECT_EQ(a.ap04, b.ap04);
  ASSERT_EQ(a.scenes[0].frames.size(), b.scenes[0].frames.size());
  for (std::size_t f = 0; f < a.scenes[0].frames.size(); ++f) {
    EXPECT_EQ(a.scenes[0].frames[f].accuracy, b.scenes[0].frames[f].accuracy) << f;
    EXPECT_EQ(a.scenes[0].frames[f].outcomes, b.scenes[0].frames[f].outcomes) << f;
  }
}

TEST(EvalSynthetic, FrameCallbackSeesEveryFrameWithItsVerdicts) {
  const auto& d = test::evalTestDataset();
  io::EvalRequest q;
  q.dataset = d.root;
  q.dump = d.randomDump;
  q.firstFrame = 1;
  q.endFrame = 2;
  int calls = 0;
  const io::EvalRun run = io::evaluateDump(
      q, [&](int scene, int frame, const GraspGroup& dump, const FrameEvaluation& e) {
        ++calls;
        EXPECT_EQ(scene, 0);
        EXPECT_EQ(frame, 1);
        EXPECT_EQ(dump.size(), 500u);
        ASSERT_EQ(e.verdicts.size(), 500u);
        std::size_t evaluated = 0;
        for (const auto& v : e.verdicts)
          evaluated += v.stage == EvalStage::Evaluated ? 1 : 0;
        EXPECT_EQ(evaluated, e.evaluated);
        EXPECT_LE(e.evaluated, 50u);
      });
  EXPECT_EQ(calls, 1);
  ASSERT_EQ(run.scenes.at(0).frames.size(), 1u);
  EXPECT_EQ(run.scenes[0].frames[0].frame, 1);
}

}  // namespace
}  // namespace graspscope
