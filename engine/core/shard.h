// graspscope: engine/core/shard.h — `--shard I/N`: which part of a batch job one worker does.
//
// Shards are 0-based, I in [0, N), so that Slurm's `--array=0-(N-1)` maps straight onto
// `--shard ${SLURM_ARRAY_TASK_ID}/${SLURM_ARRAY_TASK_COUNT}`.
//
// The one balancing rule: a verb lists its work items in the order an unsharded run does them
// (frames in (scene, frame) order, or scenes for synth), and shard I takes the contiguous block
// [floor(I*T/N), floor((I+1)*T/N)) of the T items. Block sizes differ by at most one item, and
// frames cost about the same, so shards are balanced. Blocks rather than round-robin because
// every verb pays a per-scene setup (eval loads the scene's models, graspness computes the
// label-point graspness once per scene): a block touches at most ceil(T/N / frames per scene) + 1
// scenes, round-robin would make every shard pay for every scene.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace graspscope {

/// One shard of a batch job. Verbs hold a std::optional<ShardSpec>: given (even 0/1, a one-task
/// array) the run writes a shard manifest and leaves the shared files to `graspscope merge`.
struct ShardSpec {
  int index = 0;  ///< 0-based, < count
  int count = 1;

  /// "I/N".
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
  /// "shard-I-of-N": the name of the shard's manifest.
  std::string fileStem() const;
  /// The half-open block [first, second) of `total` items this shard takes.
  std::pair<std::size_t, std::size_t> block(std::size_t total) const;
  /// True when this shard takes item `k` of `total`.
  bool owns(std::size_t k, std::size_t total) const;

  /// The items of `all` (in their order) this shard takes.
  template <typename T>
  std::vector<T> pick(const std::vector<T>& all) const {
    const auto [first, end] = block(all.size());
    return std::vector<T>(all.begin() + static_cast<std::ptrdiff_t>(first),
                          all.begin() + static_cast<std::ptrdiff_t>(end));
  }
};

/// Parses "I/N" (0 <= I < N, 1 <= N <= 100000); throws graspscope::Error naming `option`.
ShardSpec parseShard(const std::string& text, const std::string& option = "--shard");

}  // namespace graspscope
