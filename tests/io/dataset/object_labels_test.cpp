// graspscope: tests/io/dataset/object_labels_test.cpp — one object's labels written in blocks:
// an interrupted run resumes from the blocks it finished (and uses them, not a recomputation),
// and the published file is the same whether a run was interrupted or not; two processes
// labelling one model at once publish those bytes and leave no blocks behind.
#include <gtest/gtest.h>

#include <exception>
#include <filesystem>
#include <thread>

#include "engine/synth/object_library.h"
#include "io/dataset/object_labels.h"
#include "io/formats/atomic_file.h"
#include "io/formats/grasp_files.h"
#include "io/formats/grasp_label_files.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

io::ObjectLabelOptions quick() {
  io::ObjectLabelOptions o;
  o.labelSpacing = 0.02f;  // ~100 points on the first library model: two blocks of 64
  o.sdf.dim = 40;
  o.labels.gripper = io::defaultGripperSpec().evaluation;
  return o;
}

TEST(ObjectLabels, AnInterruptedRunResumesFromItsFinishedBlocks) {
  const Mesh mesh = makeObjectLibrary(1, 1).front().mesh;
  const fs::path dir = test::freshOutputDir("object_labels_resume");
  const io::GraspNetLayout whole((dir / "whole").string()), resumed((dir / "resumed").string());
  for (const auto* l : {&whole, &resumed}) {
    io::writeModelFiles(*l, 7, mesh, "test object", quick());
    fs::create_directories(fs::path(l->graspLabelPath(7)).parent_path());
  }
  io::writeObjectGraspLabels(whole, 7, mesh, "test object", quick());
  const auto published = io::readFileBytes(whole.graspLabelPath(7));
  {
    // graspnetAPI's layout (reference §1.5): the four arrays under their names, dtypes, shapes.
    const io::NpzReader z(whole.graspLabelPath(7));
    const auto points = z.read("points"), offsets = z.read("offsets"),
               collision = z.read("collision"), scores = z.read("scores");
    const std::size_t n = points.shape.at(0);
    EXPECT_EQ(points.describe(), "(" + std::to_string(n) + ", 3) float32");
    EXPECT_EQ(offsets.describe(), "(" + std::to_string(n) + ", 300, 12, 4, 3) float32");
    EXPECT_EQ(collision.describe(), "(" + std::to_string(n) + ", 300, 12, 4) bool");
    EXPECT_EQ(scores.describe(), "(" + std::to_string(n) + ", 300, 12, 4) float32");
  }
  io::GraspLabelReader all(whole.graspLabelPath(7));
  ASSERT_GT(all.points().size(), 64u);

  // What an interrupted run leaves: its first block of 64 points, with its scores marked so
  // that the resumed run can be seen to take them instead of labelling those points again.
  std::vector<float> offsets, scores;
  std::vector<std::uint8_t> collision;
  ASSERT_TRUE(all.next(64, offsets, scores, collision));
  for (float& s : scores)
    s = -1.f;
  const std::string parts = resumed.graspLabelPath(7) + ".parts";
  const auto leaveParts = [&] {
    fs::create_directories(parts);
    io::writeFileAtomic(parts + "/options.txt", io::labelOptionsFingerprint(quick().labels));
  };
  leaveParts();
  {
    io::GraspLabelWriter block(parts + "/block_00000.npz",
                               {all.points().begin(), all.points().begin() + 64});
    block.append(64, offsets.data(), collision.data(), scores.data());
    block.finish();
  }
  io::writeObjectGraspLabels(resumed, 7, mesh, "test object", quick());
  EXPECT_FALSE(fs::exists(parts));  // the blocks go once the file is published
  io::GraspLabelReader back(resumed.graspLabelPath(7));
  ASSERT_EQ(back.points().size(), all.points().size());
  std::vector<float> o2, s2;
  std::vector<std::uint8_t> c2;
  ASSERT_TRUE(back.next(64, o2, s2, c2));
  EXPECT_EQ(s2, scores);  // the block's own (marked) scores
  ASSERT_TRUE(back.next(1000, o2, s2, c2));
  std::vector<float> restOffsets, restScores;
  std::vector<std::uint8_t> restCollision;
  ASSERT_TRUE(all.next(1000, restOffsets, restScores, restCollision));
  EXPECT_EQ(s2, restScores);  // the points after it labelled as an uninterrupted run does

  // Without the mark, a resumed run publishes the uninterrupted run's bytes.
  fs::remove(resumed.graspLabelPath(7));
  leaveParts();
  io::GraspLabelReader again(whole.graspLabelPath(7));
  ASSERT_TRUE(again.next(64, offsets, scores, collision));
  {
    io::GraspLabelWriter block(parts + "/block_00000.npz",
                               {again.points().begin(), again.points().begin() + 64});
    block.append(64, offsets.data(), collision.data(), scores.data());
    block.finish();
  }
  io::writeObjectGraspLabels(resumed, 7, mesh, "test object", quick());
  EXPECT_EQ(io::readFileBytes(resumed.graspLabelPath(7)), published);

  // Blocks of another run are not taken: other points (another spacing), or other options.
  fs::remove(resumed.graspLabelPath(7));
  leaveParts();
  {
    std::vector<Eigen::Vector3f> moved(again.points().begin(), again.points().begin() + 64);
    for (auto& p : moved)
      p.x() += 0.001f;
    io::GraspLabelWriter block(parts + "/block_00000.npz", moved);
    std::vector<float> marked(scores.size(), -1.f);
    block.append(64, offsets.data(), collision.data(), marked.data());
    block.finish();
  }
  io::writeObjectGraspLabels(resumed, 7, mesh, "test object", quick());
  EXPECT_EQ(io::readFileBytes(resumed.graspLabelPath(7)), published);
  fs::remove(resumed.graspLabelPath(7));
  leaveParts();
  io::writeFileAtomic(parts + "/options.txt", "another gripper\n");
  {
    io::GraspLabelWriter block(parts + "/block_00000.npz",
                               {again.points().begin(), again.points().begin() + 64});
    std::vector<float> marked(scores.size(), -1.f);
    block.append(64, offsets.data(), collision.data(), marked.data());
    block.finish();
  }
  io::writeObjectGraspLabels(resumed, 7, mesh, "test object", quick());
  EXPECT_EQ(io::readFileBytes(resumed.graspLabelPath(7)), published);
}

// Shards of one synth job label a shared model at once. The loser may write a block after the
// winner cleared the folder (the block writer re-creates it); the folder must still be gone once
// both stop. The race is not forced, so several rounds give it room to happen.
TEST(ObjectLabels, TwoRunsAtOnceLeaveTheLabelsAndNoBlocks) {
  const Mesh mesh = makeObjectLibrary(1, 1).front().mesh;
  const fs::path dir = test::freshOutputDir("object_labels_race");
  const io::GraspNetLayout alone((dir / "alone").string()), shared((dir / "shared").string());
  for (const auto* l : {&alone, &shared}) {
    io::writeModelFiles(*l, 7, mesh, "test object", quick());
    fs::create_directories(fs::path(l->graspLabelPath(7)).parent_path());
  }
  io::writeObjectGraspLabels(alone, 7, mesh, "test object", quick());
  const auto published = io::readFileBytes(alone.graspLabelPath(7));
  const std::string target = shared.graspLabelPath(7);
  for (int round = 0; round < 4; ++round) {
    std::exception_ptr failed[2];
    std::thread runs[2];
    for (int i = 0; i < 2; ++i)
      runs[i] = std::thread([&, i] {
        try {
          io::writeObjectGraspLabels(shared, 7, mesh, "test object", quick());
        } catch (...) {
          failed[i] = std::current_exception();
        }
      });
    for (auto& t : runs)
      t.join();
    for (const auto& f : failed)
      EXPECT_FALSE(f) << "round " << round << ": a run failed";
    EXPECT_FALSE(fs::exists(target + ".parts")) << "round " << round;
    ASSERT_TRUE(fs::exists(target)) << "round " << round;
    EXPECT_EQ(io::readFileBytes(target), published) << "round " << round;
    fs::remove(target);
  }
}

}  // namespace
}  // namespace graspscope
