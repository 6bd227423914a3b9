// graspscope: app/session/shard_merge.h — the verb-specific halves of `graspscope merge`, each
// beside the verb whose shards it combines.
#pragma once

#include <string>
#include <vector>

#include "io/dataset/shard_manifest.h"

namespace graspscope::app {

/// Synth: the unsharded run's dataset-level files (splits.json, the models no scene uses) once
/// every scene shard is done.
void mergeSynthShards(const std::vector<io::ShardManifest>& set, const std::string& root);

}  // namespace graspscope::app
