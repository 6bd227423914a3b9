// graspscope: tests/engine/gsnet/net/gsnet_reference_test.cpp — GSNet against
// graspness_implementation run with the real MinkowskiEngine
// (../shared/data/fixtures/gsnet_reference): the published checkpoint format, then every end_points
// tensor on the fixture's 15,000 points, with 1 and 2 torch threads. Discrete choices must be
// identical except where the reference's own decision margin is below 1e-5; continuous tensors
// within 1e-4.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/gsnet/net/gsnet_checkpoint.h"
#include "engine/gsnet/net/gsnet_inference.h"
#include "io/formats/npy.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope::gsnet {
namespace {
namespace fs = std::filesystem;

constexpr double kTolerance = 1e-4;    // continuous tensors, absolute
constexpr double kMarginFloor = 1e-5;  // below this the reference's own choice is a coin toss

fs::path fixtureDir() {
  return test::fixturesDir() / "gsnet_reference";
}

bool haveReference() {
  return fs::exists(fixtureDir() / "gsnet_reference.tar");
}

#define REQUIRE_REFERENCE()                                                         \
  do {                                                                              \
    GRASPSCOPE_REQUIRE_FIXTURES();                                                  \
    if (!haveReference()) GTEST_SKIP() << "no GSNet reference at " << fixtureDir(); \
  } while (0)

struct Reference {
  io::NpzReader endPoints{(fixtureDir() / "expected_end_points.npz").string()};
  std::vector<Eigen::Vector3f> points;
  std::vector<float> grasps;  // (1024, 17)

  Reference() {
    const io::NpyArray p = io::readNpy((fixtureDir() / "input_points.npy").string());
    const std::vector<float> v = p.toFloat();
    for (std::size_t i = 0; i < p.shape[0]; ++i)
      points.emplace_back(v[3 * i], v[3 * i + 1], v[3 * i + 2]);
    grasps = io::readNpy((fixtureDir() / "expected_grasps.npy").string()).toFloat();
  }
  std::vector<float> f(const std::string& name) const { return endPoints.read(name).toFloat(); }
  std::vector<std::int64_t> i(const std::string& name) const {
    return endPoints.read(name).toInt64();
  }
};

const Reference& reference() {
  static const Reference r;
  return r;
}

GsnetNet& referenceNet() {
  static GsnetNet net = loadGsnet((fixtureDir() / "gsnet_reference.tar").string());
  return net;
}

double maxAbsDiff(const std::vector<float>& a, const std::vector<float>& b) {
  EXPECT_EQ(a.size(), b.size());
  double worst = 0;
  for (std::size_t k = 0; k < std::min(a.size(), b.size()); ++k)
    worst = std::max(worst, std::abs(static_cast<double>(a[k]) - b[k]));
  return worst;
}

// top1 − top2 of each row of `rows` × `cols` values.
std::vector<double> margins(const std::vector<float>& v, std::size_t cols) {
  std::vector<double> out(v.size() / cols);
  for (std::size_t r = 0; r < out.size(); ++r) {
    std::vector<float> row(v.begin() + static_cast<long>(r * cols),
                           v.begin() + static_cast<long>((r + 1) * cols));
    std::partial_sort(row.begin(), row.begin() + 2, row.end(), std::greater<>());
    out[r] = static_cast<double>(row[0]) - row[1];
  }
  return out;
}

std::vector<float> flatRotations(const std::vector<Eigen::Matrix3f>& rs) {
  std::vector<float> out;
  for (const auto& r : rs)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        out.push_back(r(i, j));
  return out;
}

TEST(GsnetReference, PublishedCheckpointLoads) {
  REQUIRE_REFERENCE();
  const std::string path = (fixtureDir() / "gsnet_reference.tar").string();
  const ReferenceCheckpoint ckpt = readReferenceCheckpoint(path);
  EXPECT_EQ(ckpt.state.size(), 216u);
  EXPECT_EQ(ckpt.epoch, 10);
  EXPECT_EQ(referenceConfig(ckpt.state, path), GsnetConfig::paper());
  std::int64_t params = 0;
  for (const auto& [k, t] : ckpt.state)
    if (t.is_floating_point()) params += t.numel();
  EXPECT_EQ(params, 15364335);  // README
  // The loaded network holds the file's values: a BN statistic and a converted ME kernel.
  GsnetNet& net = referenceNet();
  const auto p = net->named_parameters(true);
  const auto b = net->named_buffers(true);
  for (const auto& [k, t] : ckpt.state) {
    if (k == "backbone.bntr5.bn.running_var")
      EXPECT_TRUE(b["backbone.convtr5p8s2_bn.bn.running_var"].equal(t));
    if (k == "backbone.block4.0.conv2.kernel") {
      // ME index 1 = offset (0, −1, −1) = graspscope index (1·3 + 0)·3 + 0 = 9.
      EXPECT_TRUE(p["backbone.block4.conv2.weight"][9].equal(t[1]));
      EXPECT_TRUE(p["backbone.block4.conv2.weight"][13].equal(t[13]));  // the centre
    }
  }
}

TEST(GsnetReference, EndPointsMatchWithOneAndTwoThreads) {
  REQUIRE_REFERENCE();
  const Reference& ref = reference();
  GsnetNet& net = referenceNet();
  const int threadsBefore = at::get_num_threads();

  const std::vector<std::int64_t> coors = ref.i("coors");
  const std::vector<std::int64_t> q2o = ref.i("quantize2original");
  const std::vector<std::int64_t> mask = ref.i("graspable_mask");
  const std::vector<std::int64_t> fps = ref.i("fps_idxs");
  const std::vector<std::int64_t> fpsInput = ref.i("fps_idxs_in_input");
  const std::vector<std::int64_t> views = ref.i("grasp_top_view_inds");
  const std::vector<std::int64_t> cylinder = ref.i("cylinder_idx");
  const std::vector<float> viewScore = ref.f("view_score");
  const std::vector<float> scorePred = ref.f("grasp_score_pred");
  const std::vector<double> viewMargin = margins(viewScore, 300);
  const std::vector<double> scoreMargin = margins(scorePred, 48);

  for (int threads : {1, 2}) {
    SCOPED_TRACE("torch threads " + std::to_string(threads));
    at::set_num_threads(threads);
    GsnetEndPoints ep;
    forwardGsnet(net, ref.points, false, ep);

    // Voxels: the same count, and every point in a voxel with the same coordinates (ME's row
    // order is its hash map's; ours is first occurrence).
    const auto voxels = static_cast<std::size_t>(ep.voxels.coords.size(0));
    EXPECT_EQ(voxels, coors.size() / 4);
    const torch::Tensor ours = ep.voxels.coords.contiguous();
    const std::int32_t* oc = ours.data_ptr<std::int32_t>();
    const std::int64_t* oq = ep.voxels.quantize2original.data_ptr<std::int64_t>();
    std::size_t voxelMismatch = 0;
    for (std::size_t p = 0; p < q2o.size(); ++p)
      for (int a = 0; a < 4; ++a)
        voxelMismatch += oc[4 * oq[p] + a] != coors[4 * static_cast<std::size_t>(q2o[p]) + a];
    EXPECT_EQ(voxelMismatch, 0u);

    struct Row {
      const char* name;
      double diff;
    };
    std::vector<Row> rows;
    const auto check = [&](const char* name, const std::vector<float>& a,
                           const std::vector<float>& b) {
      const double d = maxAbsDiff(a, b);
      rows.push_back({name, d});
      EXPECT_LE(d, kTolerance) << name;
    };
    check("objectness_score", toFloatVector(ep.objectness), ref.f("objectness_score"));
    check("graspness_score", toFloatVector(ep.graspness), ref.f("graspness_score"));
    check("seed_features_first100",
          toFloatVector(
              ep.voxelFeatures.index_select(0, ep.voxels.quantize2original.narrow(0, 0, 100)).t()),
          ref.f("seed_features_first100"));

    // Graspable mask and FPS: identical (the reference's margins are 3.9e-4 and 1.3e-4).
    ASSERT_EQ(ep.graspableMask.size(), mask.size());
    std::size_t maskMismatch = 0;
    for (std::size_t p = 0; p < mask.size(); ++p)
      maskMismatch += ep.graspableMask[p] != mask[p];
    EXPECT_EQ(maskMismatch, 0u);
    EXPECT_EQ(ep.graspableCount, 13475u);
    EXPECT_EQ(static_cast<double>(ep.graspableCount), ref.f("graspable_count_stage1").at(0));
    ASSERT_EQ(ep.fpsIndices.size(), 1024u);
    std::size_t fpsMismatch = 0, firstFpsMismatch = 1024;
    for (std::size_t s = 0; s < 1024; ++s) {
      if (ep.fpsIndices[s] != fps[s] || ep.seedIndices[s] != fpsInput[s]) {
        ++fpsMismatch;
        firstFpsMismatch = std::min(firstFpsMismatch, s);
      }
    }
    EXPECT_EQ(fpsMismatch, 0u) << "first at pick " << firstFpsMismatch;
    EXPECT_EQ(ep.fpsIndices[993], fps[993]);  // the exact tie the CUDA reduction decides
    check("xyz_graspable", toFloatVector(ep.seedXyz), ref.f("xyz_graspable"));
    EXPECT_EQ(rows.back().diff, 0.0) << "xyz_graspable";
    check("seed_features_graspable", toFloatVector(ep.seedFeatures),
          ref.f("seed_features_graspable"));

    // Views: identical where the reference's top-1 − top-2 margin is ≥ 1e-5.
    check("view_score", toFloatVector(ep.viewScore), viewScore);
    std::size_t viewMismatch = 0, viewBelowMargin = 0;
    for (std::size_t s = 0; s < 1024; ++s) {
      if (ep.topViews[s] == views[s]) continue;
      (viewMargin[s] < kMarginFloor ? viewBelowMargin : viewMismatch)++;
    }
    EXPECT_EQ(viewMismatch, 0u);
    std::vector<float> xyz;
    for (const auto& v : ep.topViewXyz)
      xyz.insert(xyz.end(), {v.x(), v.y(), v.z()});
    check("grasp_top_view_xyz", xyz, ref.f("grasp_top_view_xyz"));
    check("grasp_top_view_rot", flatRotations(ep.topViewRot), ref.f("grasp_top_view_rot"));
    // Seeds, views and their frames are the reference's bit for bit (the cylinder test is exact
    // on them).
    EXPECT_EQ(rows.end()[-1].diff, 0.0) << "grasp_top_view_rot";
    EXPECT_EQ(rows.end()[-2].diff, 0.0) << "grasp_top_view_xyz";
    check("rotation_res_features", toFloatVector(ep.resFeatures), ref.f("rotation_res_features"));

    // Cylinder groups: identical (they only depend on seeds and views).
    ASSERT_EQ(ep.cylinderIdx.size(), cylinder.size());
    std::size_t cylinderMismatch = 0;
    for (std::size_t k = 0; k < cylinder.size(); ++k)
      cylinderMismatch += ep.cylinderIdx[k] != cylinder[k];
    EXPECT_EQ(cylinderMismatch, 0u);

    check("crop_group_features", toFloatVector(ep.cropFeatures), ref.f("crop_group_features"));
    check("grasp_score_pred", toFloatVector(ep.graspScore), scorePred);
    check("grasp_width_pred", toFloatVector(ep.graspWidth), ref.f("grasp_width_pred"));

    // Decoded grasps row for row; where the reference's best of the 48 (angle, depth) cells
    // leads by less than 1e-5, another cell may win: then only score and centre must agree.
    ASSERT_EQ(ep.grasps.size(), 1024u);
    double graspDiff = 0;
    std::size_t cellBelowMargin = 0, cellMismatch = 0;
    for (std::size_t s = 0; s < 1024; ++s) {
      const Grasp& g = ep.grasps[s];
      const Eigen::Matrix3d& r = g.rotation;
      const double row[17] = {
          g.score, g.width,           g.height,          g.depth,           r(0, 0),   r(0, 1),
          r(0, 2), r(1, 0),           r(1, 1),           r(1, 2),           r(2, 0),   r(2, 1),
          r(2, 2), g.translation.x(), g.translation.y(), g.translation.z(), g.objectId};
      const float* want = ref.grasps.data() + 17 * s;
      bool sameCell =
          std::abs(row[1] - want[1]) <= kTolerance && std::abs(row[3] - want[3]) <= kTolerance;
      for (int c = 4; c < 13; ++c)
        sameCell = sameCell && std::abs(row[c] - want[c]) <= kTolerance;
      if (!sameCell) (scoreMargin[s] < kMarginFloor ? cellBelowMargin : cellMismatch)++;
      for (int c = 0; c < 17; ++c) {
        const bool cellColumn = c == 1 || c == 3 || (c >= 4 && c < 13);
        if (cellColumn && !sameCell) continue;
        graspDiff = std::max(graspDiff, std::abs(row[c] - want[c]));
      }
    }
    rows.push_back({"decoded grasps", graspDiff});
    EXPECT_LE(graspDiff, kTolerance);
    EXPECT_EQ(cellMismatch, 0u);

    std::printf("GSNet reference, %d torch thread(s): voxels %zu, graspable %zu\n", threads, voxels,
                ep.graspableCount);
    for (const Row& r : rows)
      std::printf("  %-24s max |diff| %.3g\n", r.name, r.diff);
    std::printf(
        "  discrete mismatches: voxels %zu, mask %zu, fps %zu, views %zu (+%zu below the "
        "reference's margin), cylinder %zu, grasp cells %zu (+%zu below the margin)\n",
        voxelMismatch, maskMismatch, fpsMismatch, viewMismatch, viewBelowMargin, cylinderMismatch,
        cellMismatch, cellBelowMargin);
  }
  at::set_num_threads(threadsBefore);
}

}  // namespace
}  // namespace graspscope::gsnet
