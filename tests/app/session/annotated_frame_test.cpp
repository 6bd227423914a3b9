// graspscope: tests/app/session/annotated_frame_test.cpp — every verb and every colouring works on
// an annotated frame, whichever colouring the sidecar was made in; a damaged sidecar is set aside
// with a warning instead of locking the frame.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/annotation/annotation_sidecar.h"
#include "io/dataset/input.h"
#include "io/formats/atomic_file.h"
#include "tests/support/cli_runner.h"
#include "tests/support/shared_dataset.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;
using test::says;

fs::path datasetCopy(const std::string& name) {
  return test::sharedSyntheticDatasetCopy(name);
}

test::CliResult renderFrame(const fs::path& root, const std::string& color, const fs::path& out) {
  return runCli({"render", root.string(), "--scene", "0", "--frame", "0", "--color", color,
                 "--width", "320", "--height", "180", "-o", out.string()});
}

TEST(AnnotatedFrame, EveryColouringRendersAFrameAnnotatedInAnother) {
  const fs::path root = datasetCopy("annotated_colourings");
  const std::string sidecar = io::datasetSidecarPath(root.string(), 0, "kinect", 0);
  fs::create_directories(fs::path(sidecar).parent_path());
  // A sidecar the window wrote in the RGB colouring before annotations were per pixel.
  const std::size_t rgbPoints = io::loadInput(root.string(), io::InputOptions{}).cloud.size();
  io::writeFileAtomic(sidecar, R"({"format": "graspscope-annotations", "version": 1,
    "point_count": )" + std::to_string(rgbPoints) +
                                   R"(, "point_labels": {"encoding": "runs",
    "runs": [[1000, 5000, 1]]}})");
  for (const char* color : {"graspness", "annotation", "rgb", "height"}) {
    SCOPED_TRACE(color);
    const test::CliResult r = renderFrame(root, color, root.parent_path() / "a.png");
    EXPECT_EQ(r.exitCode, 0) << r.output;
  }
  // And one written per pixel, as this version writes them.
  AnnotationDocument d = *io::readSidecar(sidecar, io::DamagedSidecar::Leave).document;
  io::InputOptions in;
  const io::LoadedInput frame = io::loadInput(root.string(), in);
  d.pointSpace = AnnotationPointSpace::FramePixels;
  d.pointCount = std::size_t(frame.frame->width) * std::size_t(frame.frame->height);
  d.pointLabels.assign(d.pointCount, PointLabel::Unlabelled);
  for (std::size_t i = 0; i < frame.pixelIndex.size(); i += 3)
    d.pointLabels[static_cast<std::size_t>(frame.pixelIndex[i])] = PointLabel::Ignore;
  io::saveAnnotations(sidecar, d);
  for (const char* color : {"graspness", "annotation"}) {
    SCOPED_TRACE(color);
    EXPECT_EQ(renderFrame(root, color, root.parent_path() / "b.png").exitCode, 0);
  }
}

TEST(AnnotatedFrame, ADamagedSidecarWarnsAndARenderWritesNothingBesideIt) {
  const fs::path root = datasetCopy("annotated_damaged");
  const std::string sidecar = io::datasetSidecarPath(root.string(), 0, "kinect", 0);
  fs::create_directories(fs::path(sidecar).parent_path());
  const std::string damaged = R"({"format": "graspscope-annotations", "version": 2, "poi)";
  io::writeFileAtomic(sidecar, damaged);
  const test::CliResult r = renderFrame(root, "annotation", root.parent_path() / "a.png");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(says(r, sidecar + " is damaged")) << r.output;
  EXPECT_TRUE(says(r, "drawn without annotations, and the file is left as it is")) << r.output;
  // A read-only verb writes nothing but its output: no .corrupt- copy (only the window, which
  // may save over the file, copies it aside first), and the sidecar keeps its bytes.
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(fs::path(sidecar).parent_path())) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".corrupt-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 1u);
  const auto now = io::readFileBytes(sidecar);
  EXPECT_EQ(std::string(now.begin(), now.end()), damaged);
}

}  // namespace
}  // namespace graspscope
