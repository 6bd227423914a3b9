// graspscope: tests/io/annotation/annotation_sidecar_test.cpp — files, autosave, exports, paths.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "engine/core/error.h"
#include "io/annotation/annotation_sidecar.h"
#include "io/formats/npy.h"
#include "tests/io/annotation/annotation_fixtures.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

std::vector<fs::path> filesIn(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    out.push_back(e.path().filename());
  std::sort(out.begin(), out.end());
  return out;
}

// A pid that is certainly not running: a child that has exited and been reaped.
pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}

TEST(AnnotationSidecar, SavesAndLoadsWithNothingLeftBeside) {
  const fs::path dir = test::freshOutputDir("annotation_sidecar_save");
  const std::string path = (dir / "sub" / "cloud.ply.graspscope.json").string();
  SplitMix64 rng(7);
  AnnotationSession s([] {
    AnnotationDocument d;
    d.input = "cloud.ply";
    d.pointCount = 20;
    return d;
  }());
  s.setGraspVerdict(4, test::randomGrasp(rng), GraspVerdict::Bad, BadReason::WrongObject, "x\"y");
  s.paintPoints({3, 4, 5, 19}, PointLabel::Graspable);
  io::saveAnnotations(path, s.document());  // creates the missing folder
  EXPECT_TRUE(io::loadAnnotations(path) == s.document());
  s.clearGrasp(4);
  io::saveAnnotations(path, s.document());
  EXPECT_TRUE(io::loadAnnotations(path) == s.document());
  EXPECT_EQ(filesIn(dir / "sub"), std::vector<fs::path>{"cloud.ply.graspscope.json"});
}

TEST(AnnotationSidecar, LoadErrorsNameTheFile) {
  const fs::path dir = test::freshOutputDir("annotation_sidecar_load");
  const auto expectError = [](const std::string& path, const std::string& part) {
    try {
      io::loadAnnotations(path);
      ADD_FAILURE() << path << " loaded";
    } catch (const Error& e) {
      EXPECT_EQ(e.path(), path);
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError((dir / "missing.json").string(), "no such file");
  expectError(dir.string(), "is a folder");
  writeText(dir / "half.json", io::annotationJson(AnnotationDocument{}).substr(0, 40));
  expectError((dir / "half.json").string(), "is not valid JSON");
  writeText(dir / "view.json", R"({"version": 1, "eye": [0, 0, 1]})");
  expectError((dir / "view.json").string(), "is not a graspscope annotation file");
}

TEST(AnnotationSidecar, StrayTemporaryFilesNeverBreakLoadingAndStaleOnesAreRemoved) {
  const fs::path dir = test::freshOutputDir("annotation_sidecar_stray");
  const std::string path = (dir / "graspscope_annotations.json").string();
  AnnotationDocument d;
  d.pointCount = 3;
  d.pointLabels = {PointLabel::Ignore, PointLabel::Unlabelled, PointLabel::Graspable};
  io::saveAnnotations(path, d);
  // What a writer killed mid-save leaves: a truncated temporary beside the sidecar.
  const std::string dead = path + ".tmp." + std::to_string(deadPid());
  const std::string live = path + ".tmp." + std::to_string(::getppid());
  writeText(dead, io::annotationJson(d).substr(0, 25));
  writeText(live, "{");
  writeText(dir / "other.json.tmp.1", "keep");
  EXPECT_TRUE(io::loadAnnotations(path) == d);

  io::saveAnnotations(path, d);
  EXPECT_FALSE(fs::exists(dead));
  EXPECT_TRUE(fs::exists(live));  // its writer may still be saving
  EXPECT_TRUE(fs::exists(dir / "other.json.tmp.1"));
  EXPECT_TRUE(io::loadAnnotations(path) == d);
}

TEST(AnnotationSidecar, AFailedSaveKeepsThePreviousFile) {
  const fs::path dir = test::freshOutputDir("annotation_sidecar_failed");
  const std::string path = (dir / "s.json").string();
  AnnotationDocument good;
  good.input = "kept";
  io::saveAnnotations(path, good);
  AnnotationDocument bad;
  bad.grasps[1].grasp.translation.x() = std::numeric_limits<double>::infinity();
  try {
    io::saveAnnotations(path, bad);
    ADD_FAILURE() << "saved a non-finite grasp";
  } catch (const Error& e) {
    EXPECT_EQ(e.path(), path);
    EXPECT_NE(std::string(e.what()).find("tx is not finite"), std::string::npos) << e.what();
  }
  EXPECT_EQ(io::loadAnnotations(path).input, "kept");
}

TEST(Autosaver, SavesOnlyWhenTheRevisionMoved) {
  const fs::path dir = test::freshOutputDir("annotation_autosaver");
  io::Autosaver saver((dir / "a.json").string());
  AnnotationDocument d;
  d.pointCount = 5;
  AnnotationSession s(d);
  EXPECT_TRUE(saver.saveIfChanged(s));  // never saved by this saver
  EXPECT_FALSE(saver.saveIfChanged(s));
  s.paintPoints({1}, PointLabel::Graspable);
  EXPECT_TRUE(saver.saveIfChanged(s));
  EXPECT_EQ(io::loadAnnotations(saver.path()).pointLabels, s.document().pointLabels);
  EXPECT_FALSE(saver.saveIfChanged(s));
  s.undo();
  EXPECT_TRUE(saver.saveIfChanged(s));
  EXPECT_TRUE(io::loadAnnotations(saver.path()).pointLabels.empty());
  EXPECT_EQ(saver.savedRevision(), s.revision());

  // A fresh session is never taken for the saved one, even with the same content.
  AnnotationSession reopened(io::loadAnnotations(saver.path()));
  EXPECT_TRUE(saver.saveIfChanged(reopened));
  AnnotationSession loaded(io::loadAnnotations(saver.path()));
  saver.markSaved(loaded);
  EXPECT_FALSE(saver.saveIfChanged(loaded));
}

TEST(AnnotationExports, AcceptedGraspsOnlyAsFloat64RowsInIndexOrder) {
  const fs::path dir = test::freshOutputDir("annotation_exports");
  SplitMix64 rng(3);
  AnnotationSession s;
  std::vector<Grasp> grasps;
  for (int i = 0; i < 6; ++i)
    grasps.push_back(test::randomGrasp(rng));
  s.setGraspVerdict(9, grasps[0], GraspVerdict::Good);
  s.setGraspVerdict(2, grasps[1], GraspVerdict::Bad, BadReason::Slips);
  s.setGraspVerdict(5, grasps[2], GraspVerdict::Good);
  s.setGraspVerdict(7, grasps[3], GraspVerdict::Unset, BadReason::None, "look again");
  s.setGraspVerdict(0, grasps[4], GraspVerdict::Good);
  const std::string path = (dir / "accepted.npy").string();
  io::exportAcceptedGrasps(s.document(), path);
  const io::NpyArray a = io::readNpy(path);
  EXPECT_EQ(a.dtype, io::DType::Float64);
  ASSERT_EQ(a.shape, (std::vector<std::size_t>{3, 17}));
  const std::vector<double> values = a.toDouble();
  const Grasp* expected[] = {&grasps[4], &grasps[2], &grasps[0]};  // rows 0, 5, 9
  for (int r = 0; r < 3; ++r) {
    const auto row = expected[r]->toRow();
    EXPECT_TRUE(std::equal(row.begin(), row.end(), values.begin() + 17 * r)) << r;
  }

  io::exportAcceptedGrasps(AnnotationDocument{}, (dir / "none.npy").string());
  EXPECT_EQ(io::readNpy((dir / "none.npy").string()).shape, (std::vector<std::size_t>{0, 17}));
}

TEST(AnnotationExports, PointLabelsAsUint8) {
  const fs::path dir = test::freshOutputDir("annotation_export_labels");
  AnnotationDocument d;
  d.pointCount = 6;
  AnnotationSession s(d);
  io::exportPointLabels(s.document(), (dir / "unpainted.npy").string());
  const io::NpyArray zeros = io::readNpy((dir / "unpainted.npy").string());
  EXPECT_EQ(zeros.dtype, io::DType::UInt8);
  EXPECT_EQ(zeros.shape, (std::vector<std::size_t>{6}));
  EXPECT_EQ(zeros.bytes, std::vector<std::uint8_t>(6, 0));

  s.paintPoints({0, 1}, PointLabel::Graspable);
  s.paintPoints({1, 4}, PointLabel::NotGraspable);
  s.paintPoints({5}, PointLabel::Ignore);
  io::exportPointLabels(s.document(), (dir / "labels.npy").string());
  const io::NpyArray a = io::readNpy((dir / "labels.npy").string());
  EXPECT_EQ(a.dtype, io::DType::UInt8);
  EXPECT_EQ(a.shape, (std::vector<std::size_t>{6}));
  EXPECT_EQ(a.bytes, (std::vector<std::uint8_t>{1, 2, 0, 0, 2, 3}));
}

TEST(AnnotationPaths, SidecarsLiveNextToTheirInput) {
  const fs::path dir = test::freshOutputDir("annotation_paths");
  fs::create_directories(dir / "frame");
  writeText(dir / "scan.ply", "ply");
  EXPECT_EQ(io::sidecarPathFor((dir / "scan.ply").string()),
            (dir / "scan.ply").string() + ".graspscope.json");
  EXPECT_EQ(io::sidecarPathFor((dir / "frame").string()),
            (dir / "frame" / "graspscope_annotations.json").string());
  EXPECT_EQ(io::sidecarPathFor((dir / "frame").string() + "/"),
            (dir / "frame" / "graspscope_annotations.json").string());
  EXPECT_EQ(io::sidecarPathFor("not/yet/there.pcd"), "not/yet/there.pcd.graspscope.json");
  EXPECT_EQ(io::datasetSidecarPath("/data/graspnet", 100, "kinect", 7),
            "/data/graspnet/scenes/scene_0100/kinect/graspscope_annotations/0007.json");
  EXPECT_EQ(io::datasetSidecarPath("root", 3, "realsense", 255),
            "root/scenes/scene_0003/realsense/graspscope_annotations/0255.json");
  EXPECT_THROW(io::datasetSidecarPath("root", -1, "kinect", 0), Error);
}

}  // namespace
}  // namespace graspscope
