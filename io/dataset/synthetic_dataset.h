// graspscope: io/dataset/synthetic_dataset.h — writes a synthetic dataset in exactly the
// GraspNet-1Billion layout: object models, scenes filmed by both cameras, grasp labels from the
// look-ahead search and per-scene collision labels.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/core/shard.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/synth/grasp_labeler.h"

namespace graspscope::io {

struct SynthOptions {
  std::string out;
  int scenes = 1;
  int frames = 8;  ///< per camera and scene (GraspNet has 256)
  int minObjects = 5, maxObjects = 8;
  std::uint64_t seed = 1;
  std::vector<std::string> cameras = {"kinect", "realsense"};
  int libraryModels = 18;       ///< models/000..; scenes draw from these
  float labelSpacing = 0.012f;  ///< label points on each model surface (GraspNet: a few mm–cm)
  float modelPointSpacing = 0.003f;  ///< nontextured.ply point spacing
  bool depthNoise = false;
  GraspLabelOptions labels;  ///< gripper and ladder; filled from the gripper spec by default
  /// models/NNN/textured.sdf, the grid the labels are graded on and the evaluator reads.
  SdfBuildOptions sdf;
  bool labelsWanted = true;
  /// Only this shard's block of the scenes (with the models and grasp labels they use), and no
  /// dataset-level file (splits.json, unused models): those are the unsharded run's, which
  /// `graspscope merge` performs once every shard is done (it then finds all else present).
  std::optional<ShardSpec> shard;
};

/// What a run did (files already present are kept, which makes interrupted runs resumable).
struct SynthSummary {
  int modelsWritten = 0, sdfsWritten = 0, framesWritten = 0, labelsWritten = 0,
      collisionLabelsWritten = 0;
  int framesSkipped = 0, labelsSkipped = 0;
};

/// Generates (or completes) the dataset under options.out. Deterministic for a seed: every
/// scene, frame and label depends only on (seed, its own indices), so a resumed run writes the
/// same bytes as an uninterrupted one. Every file is written atomically. Shards of one dataset
/// may share models: each writes the ones its scenes need (skipping those present), and since
/// their bytes depend only on (seed, model id), shards that race on one write the same file.
SynthSummary generateSyntheticDataset(const SynthOptions& options);

}  // namespace graspscope::io
