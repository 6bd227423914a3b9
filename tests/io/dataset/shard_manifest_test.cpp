// graspscope: tests/io/dataset/shard_manifest_test.cpp — shard manifests round-trip exactly, and a
// shard set is refused, naming the culprit, unless it is one complete job.
#include "io/dataset/shard_manifest.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "engine/core/error.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

// Shard I of N over 5 frames of scenes 0 (frames 0-2) and 1 (frames 0-1).
io::ShardManifest shard(int i, int n) {
  const std::vector<std::pair<int, int>> all = {{0, 0}, {0, 1}, {0, 2}, {1, 0}, {1, 1}};
  io::ShardManifest m;
  m.verb = "eval";
  m.shard = {i, n};
  m.parameters = {{"dataset", "ds"}, {"dump", "dump"}, {"camera", "kinect"}, {"top", "50"}};
  m.itemsTotal = all.size();
  m.items = m.shard.pick(all);
  m.run.splits = {{"train", {0, 1}, 0, 0, 0}};
  for (const auto& [scene, frame] : m.items) {
    if (m.run.scenes.empty() || m.run.scenes.back().scene != scene)
      m.run.scenes.push_back({scene, 0, 0, 0, {}, {{3, "dex-net SDF (textured.sdf)"}}});
    io::FrameScore f;
    f.frame = frame;
    f.ap = 0.1 * frame + 1.0 / 3.0 + scene;  // not short in decimal: must round-trip exactly
    f.accuracy = {{0.1, 0.2, 1.0 / 7.0, 0, 0, 1}};
    f.outcomes[1] = 2;
    m.run.scenes.back().frames.push_back(f);
  }
  return m;
}

std::string writeSet(const std::string& name, int n) {
  const std::string dir = (test::freshOutputDir(name) / "shards").string();
  for (int i = 0; i < n; ++i)
    io::writeShardManifest(dir, shard(i, n));
  return dir;
}

void expectRefused(const std::string& dir, const std::string& text) {
  try {
    io::readCompleteShardSet(dir);
    FAIL() << "accepted; expected: " << text;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
  }
}

TEST(ShardManifest, RoundTripsScoresExactly) {
  const std::string dir = writeSet("shard_manifest_roundtrip", 2);
  const io::ShardManifest back = io::readShardManifest(io::shardManifestPath(dir, {1, 2}));
  const io::ShardManifest want = shard(1, 2);
  EXPECT_EQ(back.items, want.items);
  EXPECT_EQ(back.parameters, want.parameters);
  ASSERT_EQ(back.run.scenes.size(), want.run.scenes.size());
  const io::FrameScore& f = back.run.scenes.back().frames.back();
  EXPECT_EQ(f.ap, want.run.scenes.back().frames.back().ap);  // bit for bit
  EXPECT_EQ(f.accuracy[0][2], 1.0 / 7.0);
  EXPECT_EQ(f.outcomes[1], 2u);
}

TEST(ShardManifest, MergedRunIsTheUnshardedOne) {
  const auto set = io::readCompleteShardSet(writeSet("shard_manifest_merge", 3));
  const io::EvalRun run = io::mergeEvalShards(set);
  ASSERT_EQ(run.scenes.size(), 2u);
  EXPECT_EQ(run.scenes[0].frames.size(), 3u);
  EXPECT_EQ(run.scenes[1].frames.size(), 2u);
  EXPECT_EQ(run.scenes[0].ap, (1.0 / 3.0 + (0.1 + 1.0 / 3.0) + (0.2 + 1.0 / 3.0)) / 3);
  EXPECT_EQ(run.topK, 50u);
  EXPECT_EQ(run.splits.size(), 1u);
}

TEST(ShardManifest, RefusesIncompleteOrMixedSets) {
  std::string dir = writeSet("shard_manifest_missing", 3);
  fs::remove(io::shardManifestPath(dir, {1, 3}));
  expectRefused(dir, "shard-1-of-3.json: is missing: shard 1/3 has not finished");

  dir = writeSet("shard_manifest_mixed", 3);
  io::writeShardManifest(dir, shard(0, 2));
  expectRefused(dir, "mixes shard sets of different sizes (N = 2, 3)");

  dir = writeSet("shard_manifest_parameters", 3);
  io::ShardManifest other = shard(2, 3);
  other.parameters["top"] = "10";
  io::writeShardManifest(dir, other);
  expectRefused(dir,
                "shard-2-of-3.json: was run with different parameters: top is '10', in "
                "shard 0 '50'");

  dir = writeSet("shard_manifest_verb", 2);
  other = shard(1, 2);
  other.verb = "report";
  io::writeShardManifest(dir, other);
  expectRefused(dir, "was written by report, shard 0 by eval");

  dir = writeSet("shard_manifest_overlap", 2);
  other = shard(1, 2);
  other.items.front() = {0, 0};
  io::writeShardManifest(dir, other);
  expectRefused(dir, "scene 0 frame 0 overlaps or precedes an earlier shard's items");

  expectRefused((test::freshOutputDir("shard_manifest_none") / "shards").string(),
                "has no shard manifests");
}

}  // namespace
}  // namespace graspscope
