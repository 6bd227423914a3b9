// graspscope: tests/io/annotation/annotation_fixtures.h — deterministic grasps and annotations.
#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "engine/annotation/annotations.h"
#include "engine/core/random.h"

namespace graspscope::test {

/// A valid grasp with full-precision random values (a random rotation, so round trips through
/// text must keep every bit).
inline Grasp randomGrasp(SplitMix64& rng) {
  Grasp g;
  g.score = rng.uniform();
  g.width = 0.01 + 0.1 * rng.uniform();
  g.height = 0.02;
  g.depth = 0.01 + 0.03 * rng.uniform();
  const Eigen::Quaterniond q(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5,
                             rng.uniform() - 0.5);
  g.rotation = q.normalized().toRotationMatrix();
  g.translation = Eigen::Vector3d(rng.uniform() - 0.5, rng.uniform() - 0.5, 0.3 + rng.uniform());
  g.objectId = static_cast<double>(rng.below(88));
  return g;
}

/// A grasp whose score tells grasps apart in tests.
inline Grasp gripperWithScore(double score) {
  Grasp g;
  g.score = score;
  g.translation = Eigen::Vector3d(0.1, 0.2, 0.3);
  return g;
}

/// Notes that stress JSON escaping: quotes, backslashes, newlines, tabs, control characters,
/// multi-byte UTF-8 (accents, CJK, an emoji outside the BMP).
inline const std::vector<std::string>& awkwardNotes() {
  static const std::vector<std::string> notes = {
      "",
      "plain",
      "say \"hi\" and 'bye'",
      "back\\slash \\n not a newline",
      "line one\nline two\r\nline three\ttabbed",
      std::string("control \x01\x1f bytes"),
      "caf\xc3\xa9 \xe6\x97\xa5\xe6\x9c\xac \xf0\x9f\xa4\x96 \xe2\x82\xac",
      "{\"looks\": [\"like\", \"json\"]}",
  };
  return notes;
}

}  // namespace graspscope::test
