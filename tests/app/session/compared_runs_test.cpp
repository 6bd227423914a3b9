// graspscope: tests/app/session/compared_runs_test.cpp — `--compare B` in a session: run B's
// grasps follow run A's, verdicts the runs lack are evaluated on the frame's models, and each
// ranked grasp's change and partner are the ones `compare` counts for that frame.
#include <gtest/gtest.h>

#include "app/session/picture_composer.h"
#include "app/session/scene_session.h"
#include "engine/core/error.h"
#include "engine/eval/grasp_matching.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/grasp_files.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

std::string parity(const std::string& rel) {
  return (test::fixturesDir() / "eval_parity" / rel).string();
}

app::SessionOptions compared(int frame) {
  app::SessionOptions so;
  so.input.input = parity("dataset");
  so.input.scene = 0;
  so.input.frame = frame;
  so.input.camera = "kinect";
  so.grasps = parity("dumps/gtu");
  so.compareGrasps = parity("dumps/pert");
  return so;
}

TEST(ComparedRuns, ChangesAndPartnersAreTheMatchOfBothRunsTopFifty) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  for (int frame = 0; frame < 2; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    const app::SceneSession s(compared(frame));
    const GraspGroup a = io::readDump(io::dumpPath(parity("dumps/gtu"), 0, "kinect", frame));
    const GraspGroup b = io::readDump(io::dumpPath(parity("dumps/pert"), 0, "kinect", frame));
    ASSERT_EQ(s.comparedFrom(), a.size());
    ASSERT_EQ(s.grasps().size(), a.size() + b.size());
    ASSERT_EQ(s.verdicts().size(), s.grasps().size());
    // The verdicts evaluated here are evaluateFrame's of each run alone.
    const io::GraspNetLayout layout(parity("dataset"));
    const io::EvalSceneModels models(layout, 0, "kinect", EvalOptions{});
    const FrameEvaluation ea = evaluateFrame(a, models.frame(frame));
    const FrameEvaluation eb = evaluateFrame(b, models.frame(frame));
    EXPECT_EQ(s.verdicts()[3].score, ea.verdicts[3].score);
    EXPECT_EQ(s.verdicts()[a.size() + 5].rank, eb.verdicts[5].rank);
    // Every ranked grasp has a change; partners point at each other across the runs.
    const std::vector<RankedGrasp> ra = rankedGrasps(a, ea.verdicts, 50),
                                   rb = rankedGrasps(b, eb.verdicts, 50);
    const GraspTransitions want = countTransitions(ra, rb, matchRankedGrasps(ra, rb));
    std::size_t ranked = 0, matched = 0, kept = 0;
    for (std::size_t row = 0; row < s.grasps().size(); ++row) {
      const int change = s.graspChanges()[row];
      const long partner = s.comparePartners()[row];
      ranked += change != 0;
      if (partner >= 0) {
        ++matched;
        EXPECT_EQ(s.comparePartners()[static_cast<std::size_t>(partner)], static_cast<long>(row));
        EXPECT_EQ(row < a.size(), static_cast<std::size_t>(partner) >= a.size());
        EXPECT_EQ(s.graspChanges()[static_cast<std::size_t>(partner)], change);
      }
      kept += change == static_cast<int>(GraspChange::Kept);
    }
    EXPECT_EQ(ranked, ra.size() + rb.size());
    EXPECT_EQ(matched, 2 * want.matchedCount());
    EXPECT_EQ(kept, 2 * want.matched[0][0]);
  }
}

TEST(ComparedRuns, EachRunShowsItsOwnTopFiftyColouredByChange) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  app::SceneSession s(compared(0));
  app::PictureComposer composer(s, io::defaultGripperSpec());
  PictureSettings settings;
  settings.graspColor = "transition";
  const ViewSpec view;
  for (const char* run : {"both", "a", "b"}) {
    settings.compareRun = run;
    composer.update(settings, view, false);
    const app::Picture& p = composer.picture();
    std::size_t inA = 0, inB = 0;
    for (std::size_t i : p.selection.indices)
      (i < s.comparedFrom() ? inA : inB)++;
    EXPECT_EQ(inA, std::string(run) == "b" ? 0u : 50u) << run;
    EXPECT_EQ(inB, std::string(run) == "a" ? 0u : 50u) << run;
    ASSERT_EQ(p.graspValues.size(), p.selection.indices.size());
    for (std::size_t k = 0; k < p.graspValues.size(); ++k)
      EXPECT_EQ(p.graspValues[k], s.graspChanges()[p.selection.indices[k]]);
  }
  settings.compareRun = "c";
  EXPECT_THROW(composer.update(settings, view, false), Error);
}

TEST(ComparedRuns, TransitionsNeedASecondRun) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  app::SessionOptions so = compared(0);
  so.compareGrasps.clear();
  app::SceneSession s(so);
  EXPECT_EQ(s.comparedFrom(), std::string::npos);
  app::PictureComposer composer(s, io::defaultGripperSpec());
  PictureSettings settings;
  settings.graspColor = "transition";
  try {
    composer.update(settings, ViewSpec{}, false);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs --compare B"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace graspscope

namespace graspscope {
namespace {

// The inspector's explanation: each row explained within its own run, as `explain` would.
TEST(ComparedRuns, ExplainsAGraspOfEitherRunAsExplainWould) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  app::SceneSession s(compared(0));
  const GraspGroup b = io::readDump(io::dumpPath(parity("dumps/pert"), 0, "kinect", 0));
  const io::GraspNetLayout layout(parity("dataset"));
  const io::EvalSceneModels models(layout, 0, "kinect", EvalOptions{});
  const EvalFrame frame = models.frame(0);
  const FrameEvaluation eb = evaluateFrame(b, frame);
  for (std::size_t row : {436u, 288u, 5u}) {
    const auto x = s.explainGrasp(s.comparedFrom() + row);
    ASSERT_TRUE(x) << row;
    const GraspExplanation want = explainGrasp(b, frame, eb, row);
    EXPECT_EQ(x->row, row);
    EXPECT_EQ(x->verdict.rank, want.verdict.rank);
    EXPECT_EQ(x->suppressedBy, want.suppressedBy);
    EXPECT_EQ(x->apContribution, want.apContribution);
    EXPECT_EQ(x->hits.size(), want.hits.size());
  }
  const auto a = s.explainGrasp(3);  // a row of A
  ASSERT_TRUE(a);
  EXPECT_EQ(a->row, 3u);
}

}  // namespace
}  // namespace graspscope
