// graspscope: tests/engine/eval/label_agreement_test.cpp — a dataset's labels agree with its
// evaluation: grasps labelled μ ≤ 0.4 on an object, turned into camera-frame GraspGroup rows as
// `labels-to-grasps` does and brought back to the object frame as graspnetAPI's evaluator does
// (spec §2), score ≤ 0.4 under the evaluator's contact model on the SDF read back from disk.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>

#include "engine/core/parallel.h"
#include "engine/eval/dexnet_contacts.h"
#include "engine/geometry/mesh_sampling.h"
#include "engine/geometry/sdf_builder.h"
#include "engine/grasp/label_grasps.h"
#include "engine/synth/grasp_labeler.h"
#include "engine/synth/object_library.h"
#include "io/formats/grasp_files.h"
#include "io/formats/mesh_files.h"
#include "io/formats/sdf_file.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

std::vector<Eigen::Vector3f> pointsOf(const std::vector<SurfaceSample>& s) {
  std::vector<Eigen::Vector3f> p;
  for (const auto& x : s)
    p.push_back(x.point);
  return p;
}

// The evaluator's score of one camera-frame row of an object posed by `pose` (model → camera,
// float32 as parse_posevector gives it): centre and jaw axis back in the object frame, then
// dex-net's closing and μ scan.
double evaluatorScore(const DexnetSdf& sdf, const Grasp& g, const Eigen::Matrix4f& pose) {
  const Eigen::Matrix4f poseInv = pose.cast<double>().inverse().cast<float>();
  const Eigen::Vector3d cCam = g.rotation * Eigen::Vector3d(g.depth, 0, 0) + g.translation;
  const Eigen::Vector3d center = (poseInv.cast<double>() * cCam.homogeneous()).head<3>();
  const Eigen::Matrix3d rObj = pose.topLeftCorner<3, 3>().cast<double>().transpose() * g.rotation;
  const Eigen::Vector3d axis = rObj.col(1) / rObj.col(1).norm();
  const double width = std::clamp(g.width, 0.0, 0.1);
  return dexnetGraspScore(dexnetCloseFingers(sdf, center, axis, width));
}

void expectAgreement(const ObjectModel& m, std::size_t wantPoints) {
  // The model as synth writes it: textured.obj, then its SDF written and read back.
  const auto dir = test::freshOutputDir("label_agreement_" + m.name);
  const std::string obj = (dir / "textured.obj").string(),
                    sdfPath = (dir / "textured.sdf").string();
  io::writeObj(obj, m.mesh);
  io::writeSdf(sdfPath, buildSdf(io::readObj(obj)));
  const auto labelSdf = std::make_shared<const SdfGrid>(io::readSdf(sdfPath));
  const auto evalSdf = std::make_shared<const SdfGrid>(io::readSdf(sdfPath));

  const float spacing =
      static_cast<float>(std::sqrt(0.58 * m.mesh.surfaceArea() / static_cast<double>(wantPoints)));
  const auto points = pointsOf(sampleSurfaceEven(m.mesh, spacing, 21));
  GraspLabelOptions options;
  options.gripper = io::defaultGripperSpec().evaluation;
  const GraspLabeler labeler(m.mesh, labelSdf, pointsOf(sampleSurfaceEven(m.mesh, 0.003f, 22)),
                             options);
  const std::size_t n = points.size();
  std::vector<float> scores(n * kGraspsPerPoint), offsets(3 * n * kGraspsPerPoint);
  std::vector<std::uint8_t> collision(n * kGraspsPerPoint);
  parallelFor(
      n,
      [&](std::size_t a, std::size_t b) {
        for (std::size_t i = a; i < b; ++i)
          labeler.label(points[i], {scores.data() + i * kGraspsPerPoint,
                                    offsets.data() + 3 * i * kGraspsPerPoint,
                                    collision.data() + i * kGraspsPerPoint});
      },
      1);

  // A camera pose with a generic rotation, as in a frame's meta.mat.
  Eigen::Matrix4f pose = Eigen::Matrix4f::Identity();
  pose.topLeftCorner<3, 3>() =
      Eigen::AngleAxisf(2.1f, Eigen::Vector3f(0.3f, -0.8f, 0.5f).normalized()).toRotationMatrix();
  pose.topRightCorner<3, 1>() = Eigen::Vector3f(0.05f, -0.12f, 0.61f);
  LabelBatch batch;
  batch.points = &points;
  batch.count = n;
  batch.offsets = offsets.data();
  batch.scores = scores.data();
  batch.objectToCamera = pose.cast<double>();
  GraspGroup grasps;
  appendLabelGrasps(batch, 0.4, grasps);
  ASSERT_GT(grasps.size(), 1000u) << m.name;

  std::vector<double> eval(grasps.size());
  parallelFor(grasps.size(), [&](std::size_t a, std::size_t b) {
    const DexnetSdf sdf(evalSdf);
    for (std::size_t i = a; i < b; ++i)
      eval[i] = evaluatorScore(sdf, grasps[i], pose);
  });
  std::size_t agree = 0;
  for (double s : eval)
    agree += s > 0 && s <= 0.4;
  const double fraction = static_cast<double>(agree) / static_cast<double>(grasps.size());
  std::printf(
      "[ agreement ] %s: %zu label points, %zu grasps labelled mu <= 0.4, %.3f %% scored "
      "0 < mu <= 0.4 by the evaluator's contact model\n",
      m.name.c_str(), n, grasps.size(), 100 * fraction);
  EXPECT_GE(fraction, 0.99) << m.name;
}

TEST(LabelAgreement, GraspsLabelledMuAtMostPoint4ScoreAtMostPoint4InEvaluation) {
  const auto library = makeObjectLibrary(kShapeKindCount, 1);
  expectAgreement(library[static_cast<std::size_t>(ShapeKind::Mug)], 150);
  expectAgreement(library[static_cast<std::size_t>(ShapeKind::Box)], 100);
}

}  // namespace
}  // namespace graspscope
