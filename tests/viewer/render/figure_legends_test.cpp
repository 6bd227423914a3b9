// graspscope: tests/viewer/render/figure_legends_test.cpp — what figure legends say: objects by
// their model names, and grasp colours over the score range present.
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "app/session/picture_composer.h"
#include "io/dataset/graspnet_layout.h"
#include "io/formats/grasp_files.h"
#include "tests/app/controller/viewer_fixture.h"
#include "tests/support/test_paths.h"

namespace graspscope {
namespace {

class FigureLegends : public test::ViewerDataset {};

app::SessionOptions frameOptions(const std::string& input) {
  app::SessionOptions so;
  so.input.input = input;
  return so;
}

const LegendSpec& composedLegend(app::PictureComposer& composer, app::SceneSession& session,
                                 const PictureSettings& s) {
  composer.update(s, orbitView(session.sceneBox(), session.cloud().frame, {}, 640, 360), false);
  const auto& legend = composer.picture().points.legend;
  EXPECT_TRUE(legend);
  return *legend;
}

TEST_F(FigureLegends, LabelLegendsNameTheDatasetModels) {
  const std::string root = freshRoot("label_names");
  app::SceneSession session(frameOptions(root));
  app::PictureComposer composer(session, io::defaultGripperSpec());
  PictureSettings s;
  s.color = "label";
  const LegendSpec& legend = composedLegend(composer, session, s);
  ASSERT_GE(legend.categories.size(), 3u);
  ASSERT_EQ(legend.categoryNames.size(), legend.categories.size());
  EXPECT_EQ(legend.title, "object");
  EXPECT_EQ(legend.categories[0], 0);
  EXPECT_EQ(legend.categoryNames[0], "background");
  const io::GraspNetLayout layout(root);
  for (std::size_t i = 1; i < legend.categories.size(); ++i) {
    // Label v is model v − 1, named as the synthetic dataset wrote it: "<kind>_NNN".
    char id[8];
    std::snprintf(id, sizeof id, "%03d", legend.categories[i] - 1);
    EXPECT_TRUE(std::regex_match(legend.categoryNames[i], std::regex("[a-z]+_" + std::string(id))))
        << legend.categoryNames[i];
  }
  // A model without a synthetic header falls back to its folder name.
  const int last = legend.categories.back();
  std::filesystem::remove(layout.modelObjPath(last - 1));
  app::SceneSession again(frameOptions(root));
  app::PictureComposer fresh(again, io::defaultGripperSpec());
  const LegendSpec& named = composedLegend(fresh, again, s);
  char folder[16];
  std::snprintf(folder, sizeof folder, "model %03d", last - 1);
  EXPECT_EQ(named.categoryNames.back(), folder);
}

TEST(FigureLegendNames, TheRealFrameNamesGraspNetModelsAndTheTableTopKeepsIds) {
  const auto real = test::sharedDir() / "data" / "graspnet-baseline";
  const auto seg = test::sharedDir() / "data" / "anygrasp_sdk" / "seg_mask.png";
  if (std::filesystem::exists(seg)) {
    app::SessionOptions so = frameOptions(real.string());
    so.input.label = seg.string();
    app::SceneSession session(so);
    app::PictureComposer composer(session, io::defaultGripperSpec());
    PictureSettings s;
    s.color = "label";
    const LegendSpec& legend = composedLegend(composer, session, s);
    // seg_mask.png holds {0,1,3,6,9,23,27,39,52,62}: background and models 000, 002, 005, ...
    ASSERT_EQ(legend.categoryNames.size(), 10u);
    EXPECT_EQ(legend.categoryNames[0], "background");
    EXPECT_EQ(legend.categoryNames[1], "model 000");
    EXPECT_EQ(legend.categoryNames[9], "model 061");
  }
  app::SceneSession table(frameOptions("builtin:tabletop"));
  app::PictureComposer composer(table, io::defaultGripperSpec());
  PictureSettings s;
  s.color = "label";
  EXPECT_TRUE(composedLegend(composer, table, s).categoryNames.empty());
}

TEST_F(FigureLegends, GraspColoursSpanTheShownScoresByDefault) {
  app::SessionOptions so = frameOptions(freshRoot("score_range"));
  so.grasps = grasps_;
  app::SceneSession session(so);
  app::PictureComposer composer(session, io::defaultGripperSpec());
  PictureSettings s;  // the defaults of render and the window
  s.nms = true;
  s.top = 50;
  s.color = "label";
  composedLegend(composer, session, s);
  const app::Picture& p = composer.picture();
  ASSERT_TRUE(p.grasps && p.grasps->legend);
  float lo = 2, hi = -1;
  for (const Grasp& g : p.shownGrasps) {
    lo = std::min(lo, float(g.score));
    hi = std::max(hi, float(g.score));
  }
  ASSERT_FALSE(p.shownGrasps.empty());
  const std::string& title = p.grasps->legend->title;
  if (hi - lo > 1e-6f) {
    EXPECT_FLOAT_EQ(p.grasps->range.min, lo);
    EXPECT_FLOAT_EQ(p.grasps->range.max, hi);
    EXPECT_NE(title.find("shown range"), std::string::npos) << title;
  } else {
    EXPECT_NE(title.find("all"), std::string::npos) << title;
  }
  // graspnetAPI's fixed 0–1 stays one flag away.
  s.graspRange = ValueRange{0.f, 1.f};
  composer.update(s, resizeView(sensorView(session.input().frame->intrinsics), 640, 360), true);
  EXPECT_EQ(composer.picture().grasps->range, (ValueRange{0.f, 1.f}));
  EXPECT_EQ(composer.picture().grasps->legend->title, "grasp score");
}

}  // namespace
}  // namespace graspscope
