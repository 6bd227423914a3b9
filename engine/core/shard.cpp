// graspscope: engine/core/shard.cpp
#include "engine/core/shard.h"

#include <cctype>

#include "engine/core/error.h"

namespace graspscope {
namespace {

// Digits only: std::stoi would accept " 1", "+1" or "1x", and a typo in a job script must not
// silently pick another shard.
bool parseCount(const std::string& s, long& out) {
  if (s.empty() || s.size() > 6) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  out = std::stol(s);
  return true;
}

}  // namespace

std::string ShardSpec::fileStem() const {
  return "shard-" + std::to_string(index) + "-of-" + std::to_string(count);
}

std::pair<std::size_t, std::size_t> ShardSpec::block(std::size_t total) const {
  const auto edge = [&](std::size_t i) {
    return static_cast<std::size_t>(static_cast<unsigned long long>(total) * i /
                                    static_cast<std::size_t>(count));
  };
  return {edge(static_cast<std::size_t>(index)), edge(static_cast<std::size_t>(index) + 1)};
}

bool ShardSpec::owns(std::size_t k, std::size_t total) const {
  const auto [first, end] = block(total);
  return k >= first && k < end;
}

ShardSpec parseShard(const std::string& text, const std::string& option) {
  const auto slash = text.find('/');
  long i = 0, n = 0;
  if (slash == std::string::npos || !parseCount(text.substr(0, slash), i) ||
      !parseCount(text.substr(slash + 1), n))
    throw Error(option + " expects I/N (shard I of N, 0-based: 0/3, 1/3, 2/3), got '" + text + "'");
  if (n < 1 || n > 100000) throw Error(option + " " + text + ": N must be between 1 and 100000");
  if (i >= n)
    throw Error(option + " " + text + ": shards are numbered from 0, so I must be below N (" +
                "SLURM_ARRAY_TASK_ID of --array=0-" + std::to_string(n - 1) + ")");
  return {static_cast<int>(i), static_cast<int>(n)};
}

}  // namespace graspscope
