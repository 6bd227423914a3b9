// graspscope: tests/app/cli/explain_cli_test.cpp — `graspscope explain` end to end on the
// eval_parity fixture: its JSON equals eval's verdict row bit for bit and graspnetAPI's contacts,
// the picture is drawn, and bad requests are refused with what is wrong named.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "io/dataset/eval_dataset.h"
#include "io/dataset/eval_results.h"
#include "io/dataset/eval_run.h"
#include "io/formats/atomic_file.h"
#include "io/formats/npz.h"
#include "io/formats/png_io.h"
#include "tests/support/cli_runner.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {
namespace fs = std::filesystem;
using test::runCli;

fs::path parity() {
  return test::fixturesDir() / "eval_parity";
}

std::vector<std::string> explainArgs(const std::string& row) {
  return {"explain", (parity() / "dataset").string(),
          "--dump",  (parity() / "dumps/pert").string(),
          "--scene", "0",
          "--frame", "0",
          "--row",   row};
}

nlohmann::json explainJson(const std::string& row) {
  std::vector<std::string> args = explainArgs(row);
  args.insert(args.end(), {"--json", "-"});
  const auto r = runCli(args);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  // stdout holds the JSON; a GL line may follow on stderr in the captured output.
  const std::size_t end = r.output.rfind('}');
  return nlohmann::json::parse(r.output.substr(0, end + 1));
}

TEST(ExplainCli, EqualsTheVerdictRowAndGraspnetApisContacts) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  // eval's verdicts of the same frame.
  const fs::path dir = test::freshOutputDir("explain_cli_verdicts");
  const std::string results = (dir / "results.json").string();
  ASSERT_EQ(runCli({"eval", (parity() / "dataset").string(), "--dump",
                    (parity() / "dumps/pert").string(), "-o", results})
                .exitCode,
            0);
  const std::vector<GraspEvalVerdict> verdicts =
      io::readVerdicts(io::verdictPath((dir / "results_verdicts").string(), 0, "kinect", 0));
  const io::NpzReader want((parity() / "expected/pert/frame_0000.npz").string());
  const std::vector<double> rows = want.read("dump_row").toDouble(),
                            mu = want.read("mu").toDouble(),
                            contacts = want.read("contact_points_cam").toDouble();
  // Position 0 (a success at μ 0.6), position 1 (one contact), position 2 (a collision).
  for (std::size_t position : {0u, 1u, 2u}) {
    const std::size_t row = static_cast<std::size_t>(rows[position]);
    SCOPED_TRACE("row " + std::to_string(row));
    const nlohmann::json j = explainJson(std::to_string(row));
    const GraspEvalVerdict& v = verdicts.at(row);
    EXPECT_EQ(j.at("rank"), static_cast<int>(position));
    EXPECT_EQ(j.at("stage"), "evaluated");
    EXPECT_EQ(j.at("object").at("model_id"), v.modelId);
    EXPECT_EQ(j.at("object").at("distance").get<double>(), v.objectDistance);
    EXPECT_EQ(j.at("score").get<double>(), v.score);
    EXPECT_EQ(j.at("score").get<double>(), mu[position]);
    EXPECT_EQ(j.at("inner_points"), v.innerPoints);
    EXPECT_EQ(j.at("collision").at("points").at("left_finger"), v.leftPoints);
    EXPECT_EQ(j.at("collision").at("collided"), v.outcome == EvalOutcome::Collision);
    EXPECT_EQ(j.at("collision").at("hits").size(),
              static_cast<std::size_t>(v.leftPoints + v.rightPoints + v.bottomPoints));
    if (mu[position] > 0) {
      EXPECT_EQ(j.at("min_mu").get<double>(), mu[position]);
      EXPECT_EQ(j.at("loss_cause"), "no_force_closure");
      EXPECT_GT(j.at("ap_contribution").get<double>(), 0);
    } else {
      EXPECT_TRUE(j.at("min_mu").is_null());
    }
    if (v.contactModel != ContactModel::None) {
      for (int jaw = 0; jaw < 2; ++jaw) {
        const Eigen::Vector3d& mine = jaw == 0 ? v.contact1 : v.contact2;
        for (int k = 0; k < 3 && mine.allFinite(); ++k)  // 17 digits: eval's double back
          EXPECT_EQ(j.at("contacts").at(jaw).at(k).get<double>(), mine[k]);
        const auto& c = j.at("contacts").at(jaw);
        if (std::isnan(contacts[position * 6 + jaw * 3])) {
          EXPECT_TRUE(c.is_null());
          continue;
        }
        for (int k = 0; k < 3; ++k)  // the parity test's tolerance: float32 poses
          EXPECT_NEAR(c.at(k).get<double>(), contacts[position * 6 + jaw * 3 + k], 1e-6);
      }
    }
  }
}

TEST(ExplainCli, DrawsTheGraspInAPicture) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  const fs::path dir = test::freshOutputDir("explain_cli_picture");
  const std::string png = (dir / "why.png").string(), json = (dir / "why.json").string();
  std::vector<std::string> args = explainArgs("436");
  args.insert(args.end(), {"-o", png, "--json", json, "--width", "640", "--height", "480"});
  const auto r = runCli(args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(test::says(r, "closes from mu = 0.6")) << r.output;
  const io::PngImage image = io::readPng(png);
  EXPECT_EQ(image.width, 640);
  EXPECT_EQ(image.height, 480);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < image.data8.size(); i += image.channels)
    colours.insert(image.data8[i] << 16 | image.data8[i + 1] << 8 | image.data8[i + 2]);
  EXPECT_GT(colours.size(), 200u);  // a mesh, cones, points and legends, not a blank target
  EXPECT_TRUE(fs::exists(json));
}

TEST(ExplainCli, RefusesWhatItCannotExplain) {
  GRASPSCOPE_REQUIRE_FIXTURES();
  test::expectUserError(runCli(explainArgs("600")),
                        "--row 600 is out of range: the frame has 600 grasps (rows 0–599)");
  std::vector<std::string> frame = explainArgs("1");
  frame[7] = "7";
  test::expectUserError(runCli(frame), "--frame 7 is out of range: scene 0 has 2 kinect frames");
  std::vector<std::string> dump = explainArgs("1");
  dump[3] = "/nonexistent/dump";
  test::expectUserError(runCli(dump), "is neither a dump folder");
  // An output that names an input is refused before anything is written, the input untouched.
  const std::string file = io::dumpPath((parity() / "dumps/pert").string(), 0, "kinect", 0);
  const auto before = io::readFileBytes(file);
  std::vector<std::string> overwrite = explainArgs("1");
  overwrite.insert(overwrite.end(), {"-o", file});
  test::expectUserError(runCli(overwrite), "the output must be a .png file");
  std::vector<std::string> asJson = explainArgs("1");
  asJson.insert(asJson.end(), {"--json", file});
  test::expectUserError(runCli(asJson), "the output must be a .json file");
  EXPECT_EQ(io::readFileBytes(file), before);
  test::expectUserError(
      runCli({"explain", (parity() / "dataset").string(), "--dump",
              (parity() / "dumps/pert").string(), "--scene", "0", "--frame", "0"}),
      "--row is required");
}

}  // namespace
}  // namespace graspscope
