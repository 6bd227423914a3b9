// graspscope: tests/engine/annotation/annotation_session_test.cpp — edits, undo/redo and revisions.
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "engine/annotation/annotations.h"
#include "engine/core/error.h"
#include "tests/io/annotation/annotation_fixtures.h"

namespace graspscope {
namespace {

using test::gripperWithScore;

AnnotationDocument cloudOf(std::size_t points) {
  AnnotationDocument d;
  d.input = "cloud.ply";
  d.pointCount = points;
  return d;
}

std::vector<PointLabel> labels(std::initializer_list<int> values) {
  std::vector<PointLabel> out;
  for (int v : values)
    out.push_back(static_cast<PointLabel>(v));
  return out;
}

TEST(AnnotationSession, VerdictSetChangedClearedAndUndoneStepByStep) {
  AnnotationSession s(cloudOf(0));
  EXPECT_FALSE(s.canUndo());
  EXPECT_FALSE(s.canRedo());

  ASSERT_TRUE(s.setGraspVerdict(3, gripperWithScore(0.9), GraspVerdict::Good));
  const AnnotationDocument afterSet = s.document();
  ASSERT_TRUE(s.setGraspVerdict(3, gripperWithScore(0.9), GraspVerdict::Bad, BadReason::Slips,
                                "slides off the rim"));
  const AnnotationDocument afterChange = s.document();
  ASSERT_TRUE(s.clearGrasp(3));
  EXPECT_TRUE(s.document().grasps.empty());
  EXPECT_EQ(s.undoDepth(), 3u);

  const GraspAnnotation& changed = afterChange.grasps.at(3);
  EXPECT_EQ(changed.graspIndex, 3u);
  EXPECT_EQ(changed.verdict, GraspVerdict::Bad);
  EXPECT_EQ(changed.reason, BadReason::Slips);
  EXPECT_EQ(changed.note, "slides off the rim");
  EXPECT_EQ(changed.grasp.score, 0.9);

  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), afterChange);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document(), afterSet);
  EXPECT_EQ(s.document().grasps.at(3).verdict, GraspVerdict::Good);
  ASSERT_TRUE(s.undo());
  EXPECT_TRUE(s.document().grasps.empty());
  EXPECT_FALSE(s.undo());
  EXPECT_EQ(s.redoDepth(), 3u);

  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.document(), afterSet);
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.document(), afterChange);
  ASSERT_TRUE(s.redo());
  EXPECT_TRUE(s.document().grasps.empty());
  EXPECT_FALSE(s.redo());
}

TEST(AnnotationSession, EditsThatChangeNothingAreNotSteps) {
  AnnotationSession s(cloudOf(4));
  EXPECT_FALSE(s.clearGrasp(7));
  ASSERT_TRUE(
      s.setGraspVerdict(7, gripperWithScore(0.5), GraspVerdict::Good, BadReason::None, "n"));
  const std::uint64_t revision = s.revision();
  EXPECT_FALSE(
      s.setGraspVerdict(7, gripperWithScore(0.5), GraspVerdict::Good, BadReason::None, "n"));
  // The same verdict on a different grasp row (the grasp file changed) is a real edit.
  EXPECT_TRUE(
      s.setGraspVerdict(7, gripperWithScore(0.6), GraspVerdict::Good, BadReason::None, "n"));
  EXPECT_FALSE(s.paintPoints({}, PointLabel::Graspable));
  EXPECT_FALSE(s.paintPoints({0, 1}, PointLabel::Unlabelled));  // already unlabelled
  EXPECT_TRUE(s.document().pointLabels.empty());
  EXPECT_EQ(s.undoDepth(), 2u);
  EXPECT_NE(s.revision(), revision);
}

TEST(AnnotationSession, OverlappingStrokesUndoToTheExactPreviousLabels) {
  AnnotationSession s(cloudOf(8));
  ASSERT_TRUE(s.paintPoints({1, 2, 3, 3, 2}, PointLabel::Graspable));
  EXPECT_EQ(s.document().pointLabels, labels({0, 1, 1, 1, 0, 0, 0, 0}));
  ASSERT_TRUE(s.paintPoints({3, 4, 5}, PointLabel::NotGraspable));
  EXPECT_EQ(s.document().pointLabels, labels({0, 1, 1, 2, 2, 2, 0, 0}));
  ASSERT_TRUE(s.paintPoints({0, 2, 4, 6}, PointLabel::Ignore));
  const auto third = labels({3, 1, 3, 2, 3, 2, 3, 0});
  EXPECT_EQ(s.document().pointLabels, third);
  // Painting over with the labels some points already have touches only the others.
  ASSERT_TRUE(s.paintPoints({5, 7}, PointLabel::NotGraspable));
  EXPECT_EQ(s.document().pointLabels, labels({3, 1, 3, 2, 3, 2, 3, 2}));

  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document().pointLabels, third);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document().pointLabels, labels({0, 1, 1, 2, 2, 2, 0, 0}));
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.document().pointLabels, labels({0, 1, 1, 1, 0, 0, 0, 0}));
  ASSERT_TRUE(s.undo());
  // Before the first stroke nothing was painted: back to no label vector at all.
  EXPECT_TRUE(s.document().pointLabels.empty());

  ASSERT_TRUE(s.redo());
  ASSERT_TRUE(s.redo());
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.document().pointLabels, third);
}

TEST(AnnotationSession, GraspAndPaintStepsInterleave) {
  AnnotationSession s(cloudOf(3));
  s.paintPoints({0}, PointLabel::Graspable);
  s.setGraspVerdict(1, gripperWithScore(0.2), GraspVerdict::Bad, BadReason::Empty);
  s.paintPoints({0, 1}, PointLabel::Ignore);
  s.undo();
  s.undo();
  EXPECT_TRUE(s.document().grasps.empty());
  EXPECT_EQ(s.document().pointLabels, labels({1, 0, 0}));
  s.redo();
  EXPECT_EQ(s.document().grasps.size(), 1u);
  EXPECT_EQ(s.document().pointLabels, labels({1, 0, 0}));
}

TEST(AnnotationSession, ANewEditDropsTheRedoHistory) {
  AnnotationSession s(cloudOf(5));
  s.setGraspVerdict(0, gripperWithScore(0.1), GraspVerdict::Good);
  s.paintPoints({1}, PointLabel::Graspable);
  s.undo();
  EXPECT_TRUE(s.canRedo());
  s.setGraspVerdict(2, gripperWithScore(0.3), GraspVerdict::Bad);
  EXPECT_FALSE(s.canRedo());
  EXPECT_FALSE(s.redo());
  EXPECT_TRUE(s.document().pointLabels.empty());
  EXPECT_EQ(s.document().grasps.size(), 2u);
}

TEST(AnnotationSession, RevisionChangesOnEveryStepAndNeverRepeats) {
  AnnotationSession s(cloudOf(4));
  std::set<std::uint64_t> seen{s.revision()};
  std::uint64_t last = s.revision();
  const auto expectNew = [&](const char* what) {
    EXPECT_GT(s.revision(), last) << what;
    EXPECT_TRUE(seen.insert(s.revision()).second) << what;
    last = s.revision();
  };
  s.setGraspVerdict(0, gripperWithScore(0.1), GraspVerdict::Good);
  expectNew("set");
  s.paintPoints({1, 2}, PointLabel::Ignore);
  expectNew("paint");
  s.undo();
  expectNew("undo");
  s.undo();
  expectNew("second undo");
  s.redo();
  expectNew("redo");
  s.clearGrasp(0);
  expectNew("clear");
  EXPECT_FALSE(s.redo());
  EXPECT_EQ(s.revision(), last);  // nothing to redo: no change

  // Another session never starts on a revision this one had.
  AnnotationSession other(cloudOf(4));
  EXPECT_EQ(seen.count(other.revision()), 0u);
}

TEST(AnnotationSession, BadEditsThrowAndChangeNothing) {
  AnnotationSession s(cloudOf(4));
  s.paintPoints({0}, PointLabel::Graspable);
  const AnnotationDocument before = s.document();
  const std::uint64_t revision = s.revision();
  EXPECT_THROW(s.paintPoints({1, 4}, PointLabel::Ignore), Error);
  EXPECT_THROW(s.paintPoints({1}, static_cast<PointLabel>(9)), Error);
  Grasp nan = gripperWithScore(0.5);
  nan.translation.y() = std::nan("");
  EXPECT_THROW(s.setGraspVerdict(0, nan, GraspVerdict::Good), Error);
  Grasp skew = gripperWithScore(0.5);
  skew.rotation(0, 1) = 0.3;
  EXPECT_THROW(s.setGraspVerdict(0, skew, GraspVerdict::Good), Error);
  EXPECT_EQ(s.document(), before);
  EXPECT_EQ(s.revision(), revision);
  EXPECT_EQ(s.undoDepth(), 1u);

  AnnotationDocument wrong = cloudOf(4);
  wrong.pointLabels.assign(3, PointLabel::Graspable);
  EXPECT_THROW(AnnotationSession{wrong}, Error);
}

TEST(AnnotationNames, ReasonsAndVerdictsRoundTripThroughTheirKeys) {
  std::set<std::string> keys, names;
  for (BadReason r : allBadReasons()) {
    EXPECT_EQ(parseBadReason(badReasonKey(r)), r);
    EXPECT_TRUE(keys.insert(badReasonKey(r)).second);
    EXPECT_TRUE(names.insert(badReasonName(r)).second);
  }
  EXPECT_EQ(allBadReasons().size(), 8u);
  EXPECT_STREQ(badReasonKey(BadReason::CollidesWithTable), "collides_with_table");
  EXPECT_STREQ(badReasonName(BadReason::CollidesWithTable), "collides with table");
  EXPECT_FALSE(parseBadReason("collides with table"));
  for (GraspVerdict v : {GraspVerdict::Unset, GraspVerdict::Good, GraspVerdict::Bad})
    EXPECT_EQ(parseGraspVerdict(graspVerdictKey(v)), v);
  EXPECT_FALSE(parseGraspVerdict("Good"));
  EXPECT_STREQ(pointLabelName(PointLabel::NotGraspable), "not graspable");
}

}  // namespace
}  // namespace graspscope
