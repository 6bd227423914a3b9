// graspscope: tests/io/dataset/eval_parity_test.cpp — graspscope's evaluator against what the
// published graspnetAPI evaluator (with dex-net's force closure on textured.sdf) output for three
// dumps of
// ../shared/data/fixtures/eval_parity: the same NMS survivors, the same evaluated grasps in the
// same order (ties included), the same collision/empty flags and μ, the same contacts, and the
// same frame AP.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <sstream>

#include "engine/eval/ap_decomposition.h"
#include "engine/grasp/grasp_nms.h"
#include "io/dataset/eval_dataset.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/npz.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;

fs::path parityDir() {
  return test::fixturesDir() / "eval_parity";
}

struct Expected {
  std::vector<double> accuracy, nmsGrasps, mu, contactsCam, normalsCam, cones;
  double ap = 0;
  std::vector<double> dumpRow, objectIndex, collision, empty, contactsFound;
};

Expected readExpected(const std::string& dump, int frame) {
  const io::NpzReader z(
      (parityDir() / "expected" / dump / ("frame_000" + std::to_string(frame) + ".npz")).string());
  Expected e;
  e.accuracy = z.read("accuracy").toDouble();
  e.ap = z.read("ap").toDouble().at(0);
  e.nmsGrasps = z.read("nms_grasps").toDouble();
  e.mu = z.read("mu").toDouble();
  e.contactsCam = z.read("contact_points_cam").toDouble();
  e.normalsCam = z.read("contact_normals_cam").toDouble();
  e.cones = z.read("cone_angles").toDouble();
  e.dumpRow = z.read("dump_row").toDouble();
  e.objectIndex = z.read("object_index").toDouble();
  e.collision = z.read("collision").toDouble();
  e.empty = z.read("empty").toDouble();
  e.contactsFound = z.read("contacts_found").toDouble();
  return e;
}

const io::EvalSceneModels& sceneModels() {
  static const io::GraspNetLayout layout((parityDir() / "dataset").string());
  static const io::EvalSceneModels models(layout, 0, "kinect", EvalOptions{});
  return models;
}

class EvalParity : public ::testing::TestWithParam<std::string> {};

TEST_P(EvalParity, SameSurvivorsOrderVerdictsAndApAsGraspnetApi) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const std::string name = GetParam();
  double worstPoint = 0, worstNormal = 0, worstCone = 0;
  for (int frame = 0; frame < 2; ++frame) {
    SCOPED_TRACE(name + " frame " + std::to_string(frame));
    const std::string dumpFile =
        io::dumpPath((parityDir() / "dumps" / name).string(), 0, "kinect", frame);
    const GraspGroup dump = io::readDump(dumpFile);
    const Expected want = readExpected(name, frame);
    const FrameEvaluation e = evaluateFrame(dump, sceneModels().frame(frame));

    // grasp_nms's survivors, rows and order (widths clipped first, as eval_scene does).
    GraspGroup clipped = dump;
    for (Grasp& g : clipped)
      g.width = std::clamp(g.width, 0.0, 0.1);
    const std::vector<std::size_t> kept = graspNms(clipped);
    ASSERT_EQ(kept.size() * 17, want.nmsGrasps.size());
    for (std::size_t i = 0; i < kept.size(); ++i) {
      const auto row = clipped[kept[i]].toRow();
      for (std::size_t c = 0; c < 17; ++c)
        ASSERT_EQ(row[c], want.nmsGrasps[i * 17 + c]) << "NMS survivor " << i << " column " << c;
    }
    EXPECT_EQ(e.afterNms, kept.size());

    // The evaluated grasps in eval_scene's final order.
    const std::size_t m = want.dumpRow.size();
    ASSERT_EQ(e.evaluated, m);
    std::vector<std::size_t> order(m, SIZE_MAX);
    for (std::size_t i = 0; i < e.verdicts.size(); ++i)
      if (e.verdicts[i].rank >= 0) order.at(static_cast<std::size_t>(e.verdicts[i].rank)) = i;
    for (std::size_t k = 0; k < m; ++k) {
      ASSERT_EQ(order[k], static_cast<std::size_t>(want.dumpRow[k])) << "rank " << k;
      const GraspEvalVerdict& v = e.verdicts[order[k]];
      EXPECT_EQ(v.object, static_cast<int>(want.objectIndex[k])) << "rank " << k;
      const bool collided = v.outcome == EvalOutcome::Collision || v.outcome == EvalOutcome::Empty;
      EXPECT_EQ(collided, want.collision[k] != 0) << "rank " << k;
      EXPECT_EQ(v.innerPoints < 10, want.empty[k] != 0) << "rank " << k;
      // μ itself is compared over all dumps by EvalParityMu (≥ 99.5 %, exceptions listed);
      // contacts are compared where both evaluators gave the same μ.
      if (v.score != want.mu[k]) continue;
      if (want.contactsFound[k] < 0 || collided) continue;
      EXPECT_EQ(v.contactModel, ContactModel::DexnetSdf);
      // Contacts, normals (up to sign: only |n·d| is used) and cone angles, jaw by jaw.
      const Eigen::Vector3d* ours[2][2] = {{&v.contact1, &v.normal1}, {&v.contact2, &v.normal2}};
      for (int j = 0; j < 2; ++j) {
        const std::size_t o = (k * 2 + static_cast<std::size_t>(j)) * 3;
        const Eigen::Vector3d p(want.contactsCam[o], want.contactsCam[o + 1],
                                want.contactsCam[o + 2]);
        const Eigen::Vector3d n(want.normalsCam[o], want.normalsCam[o + 1], want.normalsCam[o + 2]);
        if (std::isnan(p.x())) {
          EXPECT_TRUE(std::isnan(ours[j][0]->x())) << "rank " << k << " jaw " << j;
          continue;
        }
        worstPoint = std::max(worstPoint, (*ours[j][0] - p).norm());
        if (!std::isnan(n.x()))
          worstNormal = std::max(worstNormal, 1 - std::abs(ours[j][1]->dot(n)));
      }
      if (!std::isnan(want.cones[2 * k]))
        worstCone = std::max({worstCone, std::abs(v.angle1 - want.cones[2 * k]),
                              std::abs(v.angle2 - want.cones[2 * k + 1])});
    }
    // Frame AP (×100) within 0.05, and the accuracy table.
    EXPECT_NEAR(100 * e.ap, want.ap, 0.05);
    double worstAcc = 0;
    for (std::size_t r = 0; r < 50; ++r)
      for (std::size_t c = 0; c < 6; ++c)
        worstAcc = std::max(worstAcc, std::abs(e.accuracy[r][c] - want.accuracy[r * 6 + c]));
    EXPECT_LE(worstAcc, 0.021) << "accuracy tables differ by more than one grasp in 50";
    std::printf("[parity] %s frame %d: AP %.4f (graspnetAPI %.4f)\n", name.c_str(), frame,
                100 * e.ap, want.ap);
  }
  std::printf("[parity] %s worst: contact %.3g m, 1-|n.n'| %.3g, cone angle %.3g rad\n",
              name.c_str(), worstPoint, worstNormal, worstCone);
  EXPECT_LT(worstPoint, 1e-6);
  EXPECT_LT(worstNormal, 1e-6);
  EXPECT_LT(worstCone, 1e-5);
}

TEST_P(EvalParity, ApDecompositionAddsUpAndItsEarnedShareIsTheReferencesAp) {
  // On every frame of the fixture: earned + Σ lost = 1 at each μ; earned is our AP exactly and
  // the weighted sum of our successes; and the same weights over graspnetAPI's own ranked μ
  // list (collided and empty grasps fail) give graspnetAPI's frame AP.
  GRASPSCOPE_REQUIRE_FIXTURES();
  const std::string name = GetParam();
  for (int frame = 0; frame < 2; ++frame) {
    SCOPED_TRACE(name + " frame " + std::to_string(frame));
    const GraspGroup dump =
        io::readDump(io::dumpPath((parityDir() / "dumps" / name).string(), 0, "kinect", frame));
    const FrameEvaluation e = evaluateFrame(dump, sceneModels().frame(frame));
    const FrameApShares s = decomposeFrameAp(e);
    double earnedMean = 0;
    for (std::size_t j = 0; j < 6; ++j) {
      EXPECT_NEAR(s.frame.total(j), 1.0, 1e-12) << "mu " << kEvalFrictions[j];
      double byObjects = 0;
      for (const auto& [model, share] : s.objects)
        byObjects += share.earned[j];
      EXPECT_NEAR(byObjects, s.frame.earned[j], 1e-12) << "mu " << kEvalFrictions[j];
      earnedMean += s.frame.earned[j] / 6;
    }
    EXPECT_NEAR(earnedMean, e.ap, 1e-15);
    const Expected want = readExpected(name, frame);
    const std::vector<double> w = rankWeights(50);
    double reference = 0;
    for (std::size_t j = 0; j < 6; ++j)
      for (std::size_t k = 0; k < want.mu.size() && k < 50; ++k) {
        const bool failed = want.collision[k] != 0 || want.empty[k] != 0;
        if (!failed && succeedsAt(want.mu[k], j)) reference += w[k] / 6;
      }
    EXPECT_NEAR(100 * reference, want.ap, 1e-9);
  }
}

INSTANTIATE_TEST_SUITE_P(Dumps, EvalParity, ::testing::Values("gtu", "pert", "ties"));

TEST(EvalParityMu, IdenticalOnAtLeast995PercentOfEvaluatedGrasps) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  struct {
    std::size_t compared = 0;
    std::vector<std::string> exceptions;
  } t;
  for (const std::string name : {"gtu", "pert", "ties"})
    for (int frame = 0; frame < 2; ++frame) {
      const GraspGroup dump =
          io::readDump(io::dumpPath((parityDir() / "dumps" / name).string(), 0, "kinect", frame));
      const Expected want = readExpected(name, frame);
      const FrameEvaluation e = evaluateFrame(dump, sceneModels().frame(frame));
      for (std::size_t i = 0; i < e.verdicts.size(); ++i) {
        const int rank = e.verdicts[i].rank;
        if (rank < 0 || static_cast<std::size_t>(rank) >= want.mu.size()) continue;
        ++t.compared;
        if (e.verdicts[i].score != want.mu[static_cast<std::size_t>(rank)])
          t.exceptions.push_back(name + " frame " + std::to_string(frame) + " rank " +
                                 std::to_string(rank) + ": mu " +
                                 std::to_string(e.verdicts[i].score) + " vs graspnetAPI " +
                                 std::to_string(want.mu[static_cast<std::size_t>(rank)]));
      }
    }
  for (const std::string& s : t.exceptions)
    std::printf("[parity] mu exception: %s\n", s.c_str());
  ASSERT_EQ(t.compared, 300u);
  EXPECT_GE(static_cast<double>(t.compared - t.exceptions.size()),
            0.995 * static_cast<double>(t.compared));
}

}  // namespace
}  // namespace graspscope
