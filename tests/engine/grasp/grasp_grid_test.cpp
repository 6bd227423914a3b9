// graspscope: tests/engine/grasp/grasp_grid_test.cpp — views, rotations and the drawing gripper
// against the reference's test vectors and fixtures.
#include <gtest/gtest.h>

#include "engine/grasp/grasp_grid.h"
#include "engine/grasp/gripper.h"
#include "io/formats/grasp_files.h"
#include "io/formats/npy.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

TEST(Views, MatchTheReferenceTestVectors) {
  const auto v = generateViews(300, ViewPrecision::Float64);
  ASSERT_EQ(v.size(), 300u);
  const struct {
    int i;
    float x, y, z;
  } rows[] = {{0, 0.081582f, 0.f, -0.996667f},
              {1, -0.104019f, -0.095290f, -0.990000f},
              {2, 0.015895f, 0.181116f, -0.983333f},
              {150, -0.278396f, -0.960461f, 0.003333f},
              {299, 0.021360f, -0.078736f, 0.996667f}};
  for (const auto& r : rows) {
    EXPECT_NEAR(v[r.i].x(), r.x, 1e-6f) << r.i;
    EXPECT_NEAR(v[r.i].y(), r.y, 1e-6f) << r.i;
    EXPECT_NEAR(v[r.i].z(), r.z, 1e-6f) << r.i;
  }
  for (const auto& p : v)
    EXPECT_NEAR(p.norm(), 1.f, 1e-6f);
}

TEST(Views, Float32ModeReproducesGraspnetApi) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const io::NpyArray a = io::readNpy((test::fixturesDir() / "views_300_graspnetapi.npy").string());
  ASSERT_EQ(a.shape, (std::vector<std::size_t>{300, 3}));
  const auto expected = a.toFloat();
  const auto api = generateViews(300, ViewPrecision::GraspNetApiFloat32);
  const auto gs = generateViews(300, ViewPrecision::Float64);
  float worstApi = 0, worstGs = 0;
  for (int i = 0; i < 300; ++i)
    for (int c = 0; c < 3; ++c) {
      worstApi = std::max(worstApi, std::fabs(api[i][c] - expected[3 * i + c]));
      worstGs = std::max(worstGs, std::fabs(gs[i][c] - expected[3 * i + c]));
    }
  RecordProperty("max_abs_diff_float32_mode", std::to_string(worstApi));
  EXPECT_LE(worstApi, 2e-7f);  // float rounding of cos/sin only
  EXPECT_GT(worstGs, 1e-5f);   // the two precisions really differ (reference §2.4: up to 7.4e-5)
}

TEST(ViewpointToMatrix, MatchesTheReferenceTestVectors) {
  const auto views = generateViews(300, ViewPrecision::Float64);
  Eigen::Matrix3f r0;
  r0 << -0.081582f, 0, 0.996667f, 0, -1, 0, 0.996667f, 0, 0.081582f;
  EXPECT_TRUE(viewpointToMatrix(-views[0].cast<double>(), 0).isApprox(r0, 1e-5f));
  Eigen::Matrix3f r299;
  r299 << -0.021360f, -0.866962f, 0.497916f, 0.078736f, 0.495024f, 0.865305f, -0.996667f, 0.057687f,
      0.057687f;
  EXPECT_LT(
      (viewpointToMatrix(-views[299].cast<double>(), 3 * M_PI / 12) - r299).cwiseAbs().maxCoeff(),
      2e-6f);
  Eigen::Matrix3f up;  // towards +z is degenerate: y falls back to (0, 1, 0)
  up << 0, 0, -1, 0, 1, 0, 1, 0, 0;
  EXPECT_TRUE(viewpointToMatrix({0, 0, 1}, 0).isApprox(up));
}

TEST(ViewpointToMatrix, ReproducesTheFixture) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const io::NpzReader z((test::fixturesDir() / "viewpoint_to_matrix.npz").string());
  const auto towards = z.read("towards").toDouble(), angle = z.read("angle").toDouble();
  const auto rotation = z.read("rotation").toFloat();
  const std::size_t n = angle.size();
  ASSERT_EQ(n, 64u);
  float worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Matrix3f r =
        viewpointToMatrix({towards[3 * i], towards[3 * i + 1], towards[3 * i + 2]}, angle[i]);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        worst = std::max(worst, std::fabs(r(a, b) - rotation[9 * i + 3 * a + b]));
  }
  EXPECT_LE(worst, 1e-7f);
}

TEST(LabelGrid, TwelveAnglesOverHalfATurnAndFourDepths) {
  EXPECT_DOUBLE_EQ(angleOfBin(0), 0.0);
  EXPECT_NEAR(angleOfBin(11), 11 * M_PI / 12, 1e-15);
  EXPECT_DOUBLE_EQ(depthOfBin(0), 0.01);
  EXPECT_DOUBLE_EQ(depthOfBin(3), 0.04);
}

TEST(GripperMesh, ReproducesPlotGripperProMax) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const io::NpzReader z((test::fixturesDir() / "gripper_mesh.npz").string());
  const auto center = z.read("center").toDouble(), rot = z.read("rotation").toDouble();
  const auto width = z.read("width").toDouble(), depth = z.read("depth").toDouble(),
             score = z.read("score").toDouble();
  const auto vertices = z.read("vertices").toDouble(), colors = z.read("colors").toDouble();
  const auto triangles = z.read("triangles").toInt64();
  const DrawingGripper& spec = io::defaultGripperSpec().drawing;
  for (std::size_t g = 0; g < 2; ++g) {
    Grasp grasp;
    grasp.translation = {center[3 * g], center[3 * g + 1], center[3 * g + 2]};
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        grasp.rotation(a, b) = rot[9 * g + 3 * a + b];
    grasp.width = width[g];
    grasp.depth = depth[g];
    grasp.score = score[g];
    const TriangleMesh m = gripperMesh(grasp, spec);
    ASSERT_EQ(m.vertices.size(), 32u);
    ASSERT_EQ(m.triangles.size(), 48u);
    for (int v = 0; v < 32; ++v)
      for (int c = 0; c < 3; ++c) {
        EXPECT_NEAR(m.vertices[v][c], vertices[96 * g + 3 * v + c], 1e-12) << g << " " << v;
        EXPECT_NEAR(m.colors[v][c], colors[96 * g + 3 * v + c], 1e-12);
      }
    for (int t = 0; t < 48; ++t)
      for (int c = 0; c < 3; ++c)
        EXPECT_EQ(m.triangles[t][c], triangles[144 * g + 3 * t + c]);
  }
}

TEST(GripperMesh, TemplateIsTheMeshAsAnAffineFunctionOfWidthAndDepth) {
  const DrawingGripper& spec = io::defaultGripperSpec().drawing;
  const GripperTemplate t = gripperTemplate(spec);
  Grasp g;
  g.width = 0.073;
  g.depth = 0.03;
  const TriangleMesh m = gripperMesh(g, spec);
  for (std::size_t i = 0; i < m.vertices.size(); ++i) {
    const Eigen::Vector3f v =
        t.base[i] + float(g.width) * t.perWidth[i] + float(g.depth) * t.perDepth[i];
    EXPECT_LT((v.cast<double>() - m.vertices[i]).norm(), 1e-7);
  }
}

}  // namespace
}  // namespace graspscope
