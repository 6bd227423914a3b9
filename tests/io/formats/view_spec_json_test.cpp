// graspscope: tests/io/formats/view_spec_json_test.cpp
#include <gtest/gtest.h>

#include "engine/core/error.h"
#include "io/formats/view_spec_json.h"

namespace graspscope {
namespace {

TEST(ViewSpecJson, EveryFieldRoundTripsIncludingFovAndIntrinsics) {
  ViewSpec v;
  v.eye = {0.1, -0.2, 0.3};
  v.target = {1, 2, 3};
  v.up = {0, 0, 1};
  v.fovYDeg = 37.5;  // Polyscope shipped a bug where fov did not survive the round trip
  v.width = 800;
  v.height = 600;
  v.zNear = 0.02;
  v.zFar = 12;
  EXPECT_EQ(io::viewSpecFromJson(io::viewSpecToJson(v), "v.json"), v);
  v.intrinsics = PinholeIntrinsics{631.5, 631.2, 399.5, 299.5, 800, 600};
  EXPECT_EQ(io::viewSpecFromJson(io::viewSpecToJson(v), "v.json"), v);
}

TEST(ViewSpecJson, BadSpecsAreRefusedWithTheirName) {
  for (const char* text : {"not json", "[1,2]", R"({"width": 10})", R"({"width": 0, "height": 5})",
                           R"({"width": 10, "height": 5, "eye": [1, 2]})",
                           R"({"width": 10, "height": 5, "near": 2, "far": 1})",
                           R"({"width": 10, "height": 5, "version": 7})",
                           R"({"width": 10, "height": 5, "intrinsics": {"fx": 0}})"}) {
    try {
      io::viewSpecFromJson(text, "view.json");
      ADD_FAILURE() << "accepted " << text;
    } catch (const Error& e) {
      EXPECT_EQ(e.path(), "view.json") << text;
    }
  }
}

TEST(ViewSpecJson, CountsMustBeWholeNumbersThatFit) {
  // nlohmann would turn -1 into "all" grasps and 1e111 into undefined behaviour (fuzz_replay).
  for (const char* bad : {R"({"top": -1})", R"({"top": 1e111})", R"({"top": 2.5})",
                          R"({"per_object": -3})", R"({"grasp": 1e30})"}) {
    SCOPED_TRACE(bad);
    try {
      (void)io::displayStateFromJson(bad, "set.json");
      ADD_FAILURE() << "accepted";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("must be a whole number"), std::string::npos)
          << e.what();
    }
  }
  EXPECT_EQ(io::displayStateFromJson(R"({"top": 20, "per_object": 3.0})", "set.json")
                .get(&PictureSettings::top),
            20u);
  EXPECT_EQ(io::displayStateFromJson(R"({"per_object": 3.0})", "set.json")
                .get(&PictureSettings::perObject),
            3u);
}

TEST(ViewSpecJson, SavedViewsKeepWhatTheyCanReplayAndReadAutomaticValues) {
  // A verdict filter and verdict colours need the verdicts file, which a view does not name:
  // not kept, so the view replays without --verdicts. Defaults are not written.
  PictureSettings s;
  s.verdictFilter = "failed";
  s.graspColor = "verdict";
  DisplayState saved = DisplayState::savedFrom(s);
  EXPECT_FALSE(saved.has("verdict_filter"));
  EXPECT_FALSE(saved.has("grasp_color"));
  EXPECT_FALSE(saved.has("grasp_colormap"));
  EXPECT_FALSE(saved.has("point_size"));
  s.graspColormap = "turbo";
  s.pointSize = 3;
  saved = DisplayState::savedFrom(s);
  EXPECT_EQ(saved.get(&PictureSettings::graspColormap), "turbo");
  EXPECT_EQ(saved.get(&PictureSettings::pointSize), 3.f);
  // {"point_size": 0} is automatic sizing (a replay's way back to it), not a bad size.
  EXPECT_EQ(
      io::displayStateFromJson(R"({"point_size": 0})", "set.json").get(&PictureSettings::pointSize),
      0.f);
  for (const char* bad : {R"({"point_size": -2})", R"({"colormap": "rainbow"})",
                          R"({"grasp_colormap": "nope"})", R"({"grasp_color": "blue"})"}) {
    SCOPED_TRACE(bad);
    EXPECT_THROW((void)io::displayStateFromJson(bad, "set.json"), Error);
  }
}

}  // namespace
}  // namespace graspscope
