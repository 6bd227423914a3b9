// graspscope: tests/support/frame_fixtures.h — small frame folders written through io/, good
// and deliberately broken, so bad-input tests need nothing from ../shared.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace graspscope::test {

/// A small synthetic frame: a plane at 0.5 m with a box-shaped bump, 64×48 by default.
struct SyntheticFrameSpec {
  int width = 64, height = 48;
  double fx = 60, fy = 60, cx = 31.5, cy = 23.5;
  double factorDepth = 1000;
  bool color = true;
  bool mask = false;  ///< writes workspace_mask.png keeping the left half
};

/// Writes color.png, depth.png, meta.mat (and workspace_mask.png) into `dir`.
void writeSyntheticFrame(const std::filesystem::path& dir, const SyntheticFrameSpec& spec = {});

/// Depth (mm) of pixel (u, v) in the synthetic frame (0 = no reading).
unsigned syntheticDepthMm(int u, int v);

/// One way a frame folder can be broken, with the file the error must name and a phrase of it.
struct FrameDefect {
  std::string name;         ///< test name
  std::string badFile;      ///< file (relative to the frame folder) the message must name
  std::string messagePart;  ///< phrase the message must contain
};

/// gtest prints defects by name.
void PrintTo(const FrameDefect& d, std::ostream* os);

/// The path a defect's message must name ("" = the frame folder itself).
inline std::filesystem::path defectPath(const std::filesystem::path& dir, const FrameDefect& d) {
  return d.badFile.empty() ? dir : dir / d.badFile;
}

/// All defects the io layer must report clearly.
std::vector<FrameDefect> allFrameDefects();

/// Writes a synthetic frame into `dir` and breaks it as `defect` says.
void writeDefectiveFrame(const std::filesystem::path& dir, const FrameDefect& defect);

}  // namespace graspscope::test
