// graspscope: io/dataset/shard_manifest.h — what one shard of a batch job (`--shard I/N`) records,
// and the checks `graspscope merge` makes before it combines a shard set.
//
// A shard writes only its own per-item files (verdicts, pictures, frames) and, atomically, its
// manifest DIR/shard-I-of-N.json:
//   {"format": "graspscope-shard", "version": 1, "verb": "eval", "shard": I, "count": N,
//    "parameters": {"camera": "kinect", ...},   every flag that changes an output, as text
//    "items_total": T, "items": [[scene, frame], ...],   synth: [scene, -1]
//    "splits": [{"name": ..., "scenes": [...]}],          eval/report: the whole job's splits
//    "scenes": [{"scene": S, "contact_models": {...}, "frames": [{"frame": F, "ap": ..., ...}]}]}
// Scores are stored unscaled, and nlohmann writes doubles in their shortest round-trip form, so
// the merge rebuilds exactly the doubles an unsharded run holds and its results.json (written
// by the same writer) is byte for byte the same.
#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/core/shard.h"
#include "io/dataset/eval_results.h"

namespace graspscope::io {

struct ShardManifest {
  std::string verb;  ///< "eval", "report" or "synth"
  ShardSpec shard;
  std::map<std::string, std::string> parameters;  ///< equal in every shard of one job
  std::size_t itemsTotal = 0;                     ///< work items of the whole job
  std::vector<std::pair<int, int>> items;         ///< this shard's, in the job's order
  EvalRun run;  ///< eval/report: the shard's frame scores (no means) and the job's splits
};

/// DIR/shard-I-of-N.json.
std::string shardManifestPath(const std::string& dir, const ShardSpec& shard);
/// Writes the manifest atomically (last, after every per-item file: a manifest on disk means
/// the shard is complete). Throws graspscope::Error naming the file.
void writeShardManifest(const std::string& dir, const ShardManifest& manifest);
/// Throws graspscope::Error naming the file when it is not a readable manifest.
ShardManifest readShardManifest(const std::string& path);

/// Reads DIR's manifests and checks that they are one complete shard set: a single N, every
/// shard 0..N−1 present, one verb, equal parameters, and items that are disjoint, in the job's
/// order and cover all items_total. Throws graspscope::Error naming the missing shard, the
/// mismatched parameter or the overlap; the manifests come back ordered by shard.
std::vector<ShardManifest> readCompleteShardSet(const std::string& dir);

/// The unsharded run of an eval/report shard set: frames concatenated in shard order, then the
/// same scene, split and overall means as evaluateDump computes.
EvalRun mergeEvalShards(const std::vector<ShardManifest>& set);

}  // namespace graspscope::io
