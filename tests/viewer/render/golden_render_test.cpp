// graspscope: tests/viewer/render/golden_render_test.cpp — the procedural scene against golden
// PNGs, plus pixel facts that need no golden.
#include <gtest/gtest.h>

#include "engine/scene/procedural_scene.h"
#include "io/formats/grasp_files.h"
#include "tests/support/scene_grasps.h"

#include "tests/support/image_compare.h"
#include "viewer/picture_renderer.h"

namespace graspscope {
namespace {

struct GoldenCase {
  std::string name;
  ColorSource source;
  std::string field;
  ColormapId colormap;
  std::optional<ValueRange> range;
  float pointSize;
  bool legend;
};

void PrintTo(const GoldenCase& g, std::ostream* os) {
  *os << g.name;
}

class GoldenRender : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GoldenRender, MatchesItsGolden) {
  const GoldenCase& g = GetParam();
  const PointCloud scene = makeTableTopScene();
  PictureRenderer renderer;
  renderer.setCloud(scene);
  PictureStyle picture;
  picture.points = {g.source, g.field, g.colormap, g.range, g.pointSize, {200, 200, 200}};
  picture.legend = g.legend;
  const ResolvedPointStyle style = resolvePointStyle(scene, picture, "tabletop");
  const ViewSpec view = orbitView(scene.frameAlignedBounds(), scene.frame, {30, 35, 1.0}, 320, 240);
  EXPECT_TRUE(test::matchesGolden(renderer.render(style, picture, view), g.name));
}

INSTANTIATE_TEST_SUITE_P(
    TableTop, GoldenRender,
    ::testing::Values(GoldenCase{"tabletop_rgb", ColorSource::Rgb, "", ColormapId::Viridis,
                                 std::nullopt, 2.f, true},
                      GoldenCase{"tabletop_height_viridis", ColorSource::Field, "height",
                                 ColormapId::Viridis, std::nullopt, 2.f, true},
                      GoldenCase{"tabletop_height_turbo_range", ColorSource::Field, "height",
                                 ColormapId::Turbo, ValueRange{0.f, 0.08f}, 3.f, true},
                      GoldenCase{"tabletop_label", ColorSource::Field, "label", ColormapId::Viridis,
                                 std::nullopt, 2.f, true},
                      GoldenCase{"tabletop_height_graspnet_nolegend", ColorSource::Field, "height",
                                 ColormapId::GraspNet, std::nullopt, 4.f, false}),
    [](const auto& info) { return info.param.name; });

TEST(RenderFacts, APointHasTheColormapColourAtItsProjectedPixel) {
  PointCloud c;
  c.positions = {{0, 0, 1}, {0.1f, 0, 1}};
  c.setField({"s", {0.8f, 0.2f}, false});
  PictureRenderer renderer;
  renderer.setCloud(c);
  PictureStyle picture;
  picture.points.source = ColorSource::Field;
  picture.points.field = "s";
  picture.points.colormap = ColormapId::Turbo;
  picture.points.range = ValueRange{0.f, 1.f};
  picture.points.pointSize = 5;
  picture.legend = false;
  const ViewSpec view = sensorView({100, 100, 31.5, 23.5, 64, 48});
  const ImageRgba8 img = renderer.render(resolvePointStyle(c, picture, "c"), picture, view);
  const auto expectColour = [&](const Eigen::Vector3d& p, float t) {
    const Eigen::Vector2d px = *projectToPixel(view, p);
    const Rgb8 want = toRgb8(colormap(ColormapId::Turbo).sample(t));
    const Rgb8 got = img.rgb(int(std::lround(px.x())), int(std::lround(px.y())));
    EXPECT_NEAR(got.r, want.r, 1);
    EXPECT_NEAR(got.g, want.g, 1);
    EXPECT_NEAR(got.b, want.b, 1);
  };
  expectColour({0, 0, 1}, 0.8f);
  expectColour({0.1, 0, 1}, 0.2f);
  EXPECT_EQ(img.rgb(0, 0), toRgb8(picture.background));  // background elsewhere
}

TEST(RenderFacts, LegendIsDrawnForFieldsOnly) {
  const PointCloud scene = makeTableTopScene();
  PictureRenderer renderer;
  renderer.setCloud(scene);
  PictureStyle picture;
  const ViewSpec view = orbitView(scene.frameAlignedBounds(), scene.frame, {}, 320, 240);
  const ImageRgba8 rgb = renderer.render(resolvePointStyle(scene, picture, "s"), picture, view);
  picture.points.source = ColorSource::Field;
  picture.points.field = "height";
  const ImageRgba8 withLegend =
      renderer.render(resolvePointStyle(scene, picture, "s"), picture, view);
  picture.legend = false;
  const ImageRgba8 without = renderer.render(resolvePointStyle(scene, picture, "s"), picture, view);
  // The legend sits in the bottom-left corner; the top-right is the same either way.
  const auto corner = [](const ImageRgba8& a, const ImageRgba8& b, int x0, int y0) {
    int changed = 0;
    for (int y = y0; y < y0 + 30; ++y)
      for (int x = x0; x < x0 + 80; ++x)
        changed += a.rgb(x, y) == b.rgb(x, y) ? 0 : 1;
    return changed;
  };
  EXPECT_GT(corner(withLegend, without, 10, 240 - 40), 100);
  EXPECT_EQ(corner(withLegend, without, 230, 5), 0);
  EXPECT_EQ(rgb.width, 320);
}

}  // namespace
}  // namespace graspscope

namespace graspscope {
namespace {

TEST(GraspOverlay, TableTopGraspsMatchTheirGolden) {
  const PointCloud scene = makeTableTopScene();
  PictureRenderer renderer;
  renderer.setCloud(scene);
  const GraspGroup grasps = test::tableTopGrasps();
  std::vector<bool> flagged(grasps.size(), false);
  flagged.back() = true;  // drawn in the "collides" colour
  renderer.setGrasps(grasps, flagged, io::defaultGripperSpec().drawing);
  PictureStyle picture;
  picture.points.source = ColorSource::Uniform;
  const ResolvedPointStyle points = resolvePointStyle(scene, picture, "tabletop");
  const ResolvedGraspStyle style = resolveGraspStyle(grasps, flagged, {});
  const ViewSpec view = orbitView(scene.frameAlignedBounds(), scene.frame, {30, 35, 1.0}, 320, 240);
  EXPECT_TRUE(
      test::matchesGolden(renderer.render(points, picture, view, &style), "tabletop_grasps"));
}

TEST(GraspOverlay, AGraspInTheSensorViewCoversItsProjectedPixel) {
  // One grasp approaching along the camera axis: its palm and tail sit on the line of sight
  // through the grasp point, so that pixel shows the gripper in its score colour.
  PointCloud far;
  far.positions = {{0, 0, 3}};
  PictureRenderer renderer;
  renderer.setCloud(far);
  Grasp g;
  g.rotation << 0, 0, -1, 0, 1, 0, 1, 0, 0;  // approach (x) = camera +z
  g.translation = {0.05, -0.03, 0.6};
  g.width = 0.06;
  g.score = 1.0;
  renderer.setGrasps({g}, {false}, io::defaultGripperSpec().drawing);
  PictureStyle picture;
  picture.points.source = ColorSource::Uniform;
  picture.legend = false;
  const ResolvedGraspStyle style = resolveGraspStyle({g}, {false}, {});
  const ViewSpec view = sensorView({600, 600, 319.5, 239.5, 640, 480});
  const ImageRgba8 img =
      renderer.render(resolvePointStyle(far, picture, "far"), picture, view, &style);
  const Eigen::Vector2d px = *projectToPixel(view, g.translation);
  EXPECT_NEAR(px.x(), 319.5 + 600 * 0.05 / 0.6, 1e-9);
  const Rgb8 at = img.rgb(int(std::lround(px.x())), int(std::lround(px.y())));
  EXPECT_GT(at.r, 60);  // graspnet colormap at score 1 is pure red, shaded by the headlight
  EXPECT_EQ(at.g, 0);
  EXPECT_EQ(at.b, 0);
  // The palm spans the width along y (image rows) but is only 4 mm thick along z (image
  // columns, about 4 px here): 15 px to the side of the grasp point is background.
  EXPECT_EQ(img.rgb(int(std::lround(px.x())) + 15, int(std::lround(px.y()))),
            toRgb8(picture.background));
}

}  // namespace
}  // namespace graspscope
