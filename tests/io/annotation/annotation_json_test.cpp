// graspscope: tests/io/annotation/annotation_json_test.cpp — sidecar JSON round trips and refusals.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/core/error.h"
#include "io/annotation/annotation_sidecar.h"
#include "tests/io/annotation/annotation_fixtures.h"

namespace graspscope {
namespace {

AnnotationDocument richDocument(std::size_t points) {
  SplitMix64 rng(42);
  AnnotationSession s([&] {
    AnnotationDocument d;
    d.input = "scenes/scene_0100/kinect \xe2\x80\x94 \"frame\" 0";
    d.graspsFile = "grasps/\xe6\x8a\x93\xe5\x8f\x96.npy";
    d.pointCount = points;
    return d;
  }());
  const auto& notes = test::awkwardNotes();
  const auto& reasons = allBadReasons();
  for (std::size_t k = 0; k < 40; ++k) {
    const auto verdict = static_cast<GraspVerdict>(k % 3);
    const BadReason reason =
        verdict == GraspVerdict::Bad ? reasons[k % reasons.size()] : BadReason::None;
    s.setGraspVerdict(k * 37 + 5, test::randomGrasp(rng), verdict, reason, notes[k % notes.size()]);
  }
  // Brush strokes: mostly blobs of consecutive points (a brush on a row-major frame), some
  // scattered, so runs of every length appear.
  for (int stroke = 0; stroke < 60; ++stroke) {
    std::vector<std::size_t> indices;
    if (stroke % 6 == 5) {
      for (int i = 0; i < 300; ++i)
        indices.push_back(rng.below(points));
    } else {
      const std::size_t start = rng.below(points);
      const std::size_t length = 1 + rng.below(5000);
      for (std::size_t i = start; i < std::min(points, start + length); ++i)
        indices.push_back(i);
    }
    s.paintPoints(indices, static_cast<PointLabel>(rng.below(4)));
  }
  return s.document();
}

TEST(AnnotationJson, EveryFieldRoundTripsExactly) {
  const AnnotationDocument d = richDocument(500000);
  ASSERT_EQ(d.pointLabels.size(), 500000u);
  const std::string text = io::annotationJson(d);
  const AnnotationDocument back = io::parseAnnotationJson(text, "rich.json");
  EXPECT_EQ(back.input, d.input);
  EXPECT_EQ(back.graspsFile, d.graspsFile);
  EXPECT_EQ(back.pointCount, 500000u);
  ASSERT_EQ(back.grasps.size(), d.grasps.size());
  for (const auto& [index, a] : d.grasps) {
    const GraspAnnotation& b = back.grasps.at(index);
    EXPECT_EQ(b.grasp.toRow(), a.grasp.toRow()) << index;  // bit-exact doubles
    EXPECT_EQ(b.note, a.note) << index;
    EXPECT_EQ(b.verdict, a.verdict) << index;
    EXPECT_EQ(b.reason, a.reason) << index;
  }
  EXPECT_TRUE(back.pointLabels == d.pointLabels);
  EXPECT_TRUE(back == d);
  // Run-length labels keep a 500k-point sidecar small (one byte per point would be 500 KB).
  EXPECT_LT(text.size(), 100000u) << text.size();
  EXPECT_NE(text.find("\"encoding\": \"runs\""), std::string::npos);
  // Writing is deterministic, so unchanged documents give identical files.
  EXPECT_EQ(io::annotationJson(back), text);
}

TEST(AnnotationJson, PointSpaceRoundTripsAndVersionOneFilesAreCloudPoints) {
  AnnotationDocument d;
  d.pointSpace = AnnotationPointSpace::FramePixels;
  d.pointCount = 12;
  d.pointLabels.assign(12, PointLabel::Graspable);
  const std::string text = io::annotationJson(d);
  EXPECT_NE(text.find("\"version\": 2"), std::string::npos) << text;
  EXPECT_NE(text.find("\"point_space\": \"pixels\""), std::string::npos) << text;
  EXPECT_TRUE(io::parseAnnotationJson(text, "p.json") == d);
  // Files of the first version hold indices of the cloud shown when they were written.
  const AnnotationDocument old = io::parseAnnotationJson(
      R"({"format": "graspscope-annotations", "version": 1, "point_count": 4})", "v1.json");
  EXPECT_EQ(old.version, 1);
  EXPECT_EQ(old.pointSpace, AnnotationPointSpace::CloudPoints);
}

TEST(AnnotationJson, NothingPaintedDiffersFromAllUnlabelled) {
  AnnotationDocument empty;
  empty.pointCount = 1000;
  const AnnotationDocument back = io::parseAnnotationJson(io::annotationJson(empty), "e.json");
  EXPECT_TRUE(back.pointLabels.empty());
  EXPECT_TRUE(back == empty);

  AnnotationDocument zeros = empty;
  zeros.pointLabels.assign(1000, PointLabel::Unlabelled);
  EXPECT_TRUE(io::parseAnnotationJson(io::annotationJson(zeros), "z.json") == zeros);

  AnnotationDocument full = empty;
  full.pointLabels.assign(1000, PointLabel::Ignore);
  const std::string text = io::annotationJson(full);
  EXPECT_NE(text.find("[0, 1000, 3]"), std::string::npos) << text;
  EXPECT_TRUE(io::parseAnnotationJson(text, "f.json") == full);
}

TEST(AnnotationJson, InvalidUtf8IsReplacedRatherThanFailingTheSave) {
  AnnotationDocument d;
  GraspAnnotation a;
  a.graspIndex = 2;
  a.note = "bad \xff\xfe byte";
  d.grasps[2] = a;
  const AnnotationDocument back = io::parseAnnotationJson(io::annotationJson(d), "u.json");
  EXPECT_EQ(back.grasps.at(2).note, "bad \xef\xbf\xbd\xef\xbf\xbd byte");
}

TEST(AnnotationJson, UnstorableGraspsAreRefusedBeforeWriting) {
  AnnotationDocument d;
  GraspAnnotation a;
  a.grasp.score = std::nan("");
  d.grasps[0] = a;
  try {
    io::annotationJson(d);
    ADD_FAILURE() << "a NaN grasp was written";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("score is not finite"), std::string::npos) << e.what();
  }
}

constexpr const char* kRow =
    "[0.9, 0.05, 0.02, 0.02, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, 0.2, 0.3, -1]";

std::string head(const std::string& extra = "") {
  return R"({"format": "graspscope-annotations", "version": 1, "point_count": 10)" + extra;
}
std::string withGrasps(const std::string& grasps) {
  return head(", \"grasps\": " + grasps + "}");
}
std::string withEntry(const std::string& fields) {
  return withGrasps("[{" + fields + "}]");
}
std::string goodEntry(const std::string& extra = "") {
  return std::string(R"("index": 1, "grasp": )") + kRow + R"(, "verdict": "good")" + extra;
}
std::string withRuns(const std::string& runs) {
  return head(R"(, "point_labels": {"encoding": "runs", "runs": )" + runs + "}}");
}

TEST(AnnotationJson, TheBaseCasesOfTheRefusalTableAreValid) {
  EXPECT_EQ(io::parseAnnotationJson(head("}"), "ok.json").pointCount, 10u);
  EXPECT_EQ(io::parseAnnotationJson(withEntry(goodEntry()), "ok.json").grasps.size(), 1u);
  const auto labels = io::parseAnnotationJson(withRuns("[[2, 3, 1], [5, 5, 2]]"), "ok.json");
  EXPECT_EQ(static_cast<int>(labels.pointLabels[9]), 2);
  EXPECT_EQ(static_cast<int>(labels.pointLabels[1]), 0);
}

TEST(AnnotationJson, EveryMalformedFileIsRefusedNamingTheFile) {
  const std::string skew = R"("index": 1, "grasp": [0.9, 0.05, 0.02, 0.02, 1, 0.3, 0, 0, 1, 0, )"
                           R"(0, 0, 1, 0.1, 0.2, 0.3, -1], "verdict": "good")";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "is not valid JSON"},
      {R"({"format": "graspscope-annotations", "version": 1, "point_co)", "is not valid JSON"},
      {"[1, 2]", "not an object"},
      {"{}", "\"format\" is missing"},
      {R"({"format": "graspnet", "version": 1, "point_count": 0})",
       "is not a graspscope annotation"},
      {R"({"format": "graspscope-annotations", "point_count": 0})", "missing 'version'"},
      {R"({"format": "graspscope-annotations", "version": 3, "point_count": 0})",
       "newer graspscope"},
      {R"({"format": "graspscope-annotations", "version": 2, "point_count": 0})",
       "missing 'point_space'"},
      {R"({"format": "graspscope-annotations", "version": 2, "point_space": "voxels",
           "point_count": 0})",
       "'point_space' must be \"pixels\" or \"points\""},
      {R"({"format": "graspscope-annotations", "version": "1", "point_count": 0})",
       "unsupported annotation version"},
      {R"({"format": "graspscope-annotations", "version": 0, "point_count": 0})",
       "unsupported annotation version"},
      {R"({"format": "graspscope-annotations", "version": 1})", "missing 'point_count'"},
      {R"({"format": "graspscope-annotations", "version": 1, "point_count": -1})",
       "'point_count' must not be negative"},
      {R"({"format": "graspscope-annotations", "version": 1, "point_count": 2.5})",
       "'point_count' must be a non-negative integer"},
      {R"({"format": "graspscope-annotations", "version": 1, "point_count": 99999999999})",
       "implausibly large"},
      {head(R"(, "input": 5})"), "'input' must be a string"},
      {head(R"(, "grasps_file": []})"), "'grasps_file' must be a string"},
      {withGrasps("{}"), "'grasps' must be an array"},
      {withGrasps("[5]"), "grasps[0]: must be an object"},
      {withEntry(R"("grasp": [], "verdict": "good")"), "grasps[0]: missing 'index'"},
      {withEntry(R"("index": -3, "verdict": "good")"), "'index' must not be negative"},
      {withEntry(R"("index": 1.5, "verdict": "good")"), "'index' must be a non-negative integer"},
      {withEntry(R"("index": 1, "verdict": "good")"), "missing 'grasp'"},
      {withEntry(R"("index": 1, "grasp": [1, 2, 3], "verdict": "good")"), "array of 17 numbers"},
      {withEntry(R"("index": 1, "grasp": [0.9, 0.05, 0.02, "x", 1, 0, 0, 0, 1, 0, 0, 0, 1, 0.1, )"
                 R"(0.2, 0.3, -1], "verdict": "good")"),
       "'grasp' value 3 is not a number"},
      {withEntry(R"("index": 1, "grasp": [0.9, 0.05, 0.02, 0.02, 1, 0, 0, 0, 1, 0, 0, 0, 1, )"
                 R"(null, 0.2, 0.3, -1], "verdict": "good")"),
       "'grasp' value 13 is not a number"},
      {withEntry(R"("index": 1, "grasp": [1e400, 0.05, 0.02, 0.02, 1, 0, 0, 0, 1, 0, 0, 0, 1, )"
                 R"(0.1, 0.2, 0.3, -1], "verdict": "good")"),
       "is not valid JSON"},
      {withEntry(skew), "not a rotation matrix"},
      {withEntry(std::string(R"("index": 1, "grasp": )") + kRow), "missing 'verdict'"},
      {withEntry(std::string(R"("index": 1, "grasp": )") + kRow + R"(, "verdict": "maybe")"),
       "'verdict' must be \"unset\", \"good\" or \"bad\""},
      {withEntry(std::string(R"("index": 1, "grasp": )") + kRow + R"(, "verdict": 1)"),
       "'verdict' must be"},
      {withEntry(goodEntry(R"(, "reason": "because")")), "unknown 'reason' \"because\""},
      {withEntry(goodEntry(R"(, "reason": "collides with table")")), "collides_with_table"},
      {withEntry(goodEntry(R"(, "note": 3)")), "'note' must be a string"},
      {withGrasps("[{" + goodEntry() + "}, {" + goodEntry() + "}]"), "index 1 is annotated twice"},
      {head(R"(, "point_labels": []})"), "point_labels: must be an object"},
      {head(R"(, "point_labels": {"runs": []}})"), "missing 'encoding'"},
      {head(R"(, "point_labels": {"encoding": "bitmap", "runs": []}})"), "unsupported encoding"},
      {head(R"(, "point_labels": {"encoding": "runs"}})"), "missing 'runs'"},
      {head(R"(, "point_labels": {"encoding": "runs", "runs": {}}})"), "'runs' must be an array"},
      {withRuns("[[1, 2]]"), "run 0 must be [start, length, label]"},
      {withRuns("[5]"), "run 0 must be [start, length, label]"},
      {withRuns("[[0, 0, 1]]"), "run 0 has length 0"},
      {withRuns("[[0, 2, 4]]"), "has label 4; labels are 0 to 3"},
      {withRuns("[[-1, 2, 1]]"), "run 0 start must not be negative"},
      {withRuns("[[0, 2.5, 1]]"), "run 0 length must be a non-negative integer"},
      {withRuns("[[8, 3, 1]]"), "beyond point_count 10"},
      {withRuns("[[11, 1, 1]]"), "beyond point_count 10"},
      {withRuns("[[1, 18446744073709551615, 1]]"), "beyond point_count 10"},
      {withRuns("[[5, 2, 1], [3, 1, 1]]"), "run 1 starts at 3"},
      {withRuns("[[0, 5, 1], [4, 2, 2]]"), "runs must ascend"},
  };
  for (const auto& [text, part] : cases) {
    try {
      io::parseAnnotationJson(text, "/data/frame/graspscope_annotations.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.path(), "/data/frame/graspscope_annotations.json") << text;
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("/data/frame/graspscope_annotations.json: ", 0), 0u) << what;
      EXPECT_NE(what.find(part), std::string::npos) << "expected '" << part << "' in: " << what;
    }
  }
}

}  // namespace
}  // namespace graspscope
