// graspscope: tests/viewer/render/viewer_upload_test.cpp — the window's draw path on EGL: field and
// colormap changes upload no geometry, and the controller's picture equals the headless one.
#include <gtest/gtest.h>

#include <algorithm>

#include "engine/color/colormap.h"
#include "io/formats/grasp_files.h"
#include "tests/app/controller/viewer_fixture.h"
#include "tests/support/image_compare.h"
#include "viewer/picture_renderer.h"
#include "viewer/render/backend.h"
#include "viewer/render/renderer.h"

namespace graspscope {
namespace {

class ViewerDraw : public test::ViewerDataset {};

TEST_F(ViewerDraw, FieldAndColormapChangesNeverReuploadGeometry) {
  app::ViewerOptions o = options(freshRoot("uploads"));
  o.session.bundle = bundle_;
  o.settings.color = "graspness_pred";
  app::ViewerController c(o);
  PictureRenderer r;
  const auto frame = [&] {
    c.update();
    c.draw(r);
    r.backend().finish();
    return r.backend().counters().bytesUploaded;
  };
  const std::size_t first = frame();
  const std::size_t points = c.session().cloud().size();
  EXPECT_GE(first, points * 3 * sizeof(float));  // positions went up once
  EXPECT_EQ(frame(), first);                     // a still frame uploads nothing
  c.model().settings.colormap = "turbo";
  EXPECT_EQ(frame(), first);
  c.model().settings.range = ValueRange{0.2f, 0.6f};
  EXPECT_EQ(frame(), first);
  c.model().settings.color = "objectness";  // a field's values go up once, on first use
  const std::size_t withObjectness = frame();
  EXPECT_EQ(withObjectness - first, points * sizeof(float));
  c.model().settings.color = "graspness_pred";
  EXPECT_EQ(frame(), withObjectness);
  c.model().settings.color = "objectness";
  EXPECT_EQ(frame(), withObjectness);
  // Camera motion is uniforms only.
  InputEvent wheel;
  wheel.kind = InputEvent::Kind::Scroll;
  wheel.pixel = {320, 180};
  wheel.scrollSteps = 1;
  c.handle(wheel);
  EXPECT_EQ(frame(), withObjectness);
}

TEST_F(ViewerDraw, ControllerPictureEqualsTheHeadlessRenderOfItsViewState) {
  app::ViewerOptions o = options(freshRoot("parity"));
  o.settings.color = "graspness";
  o.settings.nms = true;
  app::ViewerController c(o);
  PictureRenderer r;
  c.update();
  c.draw(r);
  const ImageRgba8 window = r.readPixels();
  // What `render --view` does with the saved state, in this process.
  app::ViewerOptions replay = options(freshRoot("parity"));
  replay.view = c.viewState();
  replay.settings.color = "auto";
  app::ViewerController headless(replay);
  PictureRenderer r2;
  headless.update();
  headless.draw(r2);
  EXPECT_TRUE(test::imagesMatch(window, r2.readPixels(), "controller_parity",
                                "the controller's own picture"));
}

TEST_F(ViewerDraw, LevelOfDetailOnlyWhileTheCameraMovesAndNeverHeadless) {
  app::ViewerOptions o = options(freshRoot("lod"));
  o.interactivePointBudget = 2000;  // far below the frame's points, so a move uses it
  app::ViewerController c(o);
  ASSERT_GT(c.session().cloud().size(), 4 * o.interactivePointBudget);
  PictureRenderer r;
  const auto frame = [&] {
    c.update();
    c.draw(r);
    return r.readPixels();
  };
  frame();
  EXPECT_EQ(c.pointStride(), 1u);  // a still camera draws every point
  InputEvent wheel;
  wheel.kind = InputEvent::Kind::Scroll;
  wheel.pixel = {320, 180};
  wheel.scrollSteps = 1;
  c.handle(wheel);
  const ImageRgba8 moving = frame();
  EXPECT_GT(c.pointStride(), 1u);
  const ImageRgba8 stopped = frame();  // the frame after the camera stopped is exact again
  EXPECT_EQ(c.pointStride(), 1u);
  EXPECT_FALSE(test::compareImages(moving, stopped, 0).failedPixels == 0)
      << "the moving frame drew every point";
  // The exact picture is the headless one, and a headless render ignores any stride set.
  PictureRenderer headless;
  headless.setCloud(c.session().cloud());
  headless.renderer().setPointStride(16);
  const ImageRgba8 png = app::renderPicture(headless, c.picture(), c.view(), o.gripper);
  EXPECT_EQ(headless.renderer().pointStride(), 16u);
  EXPECT_TRUE(test::imagesMatch(png, stopped, "lod_exact_after_stop", "the headless render"));
}

TEST_F(ViewerDraw, AFrameAtRestShowsTheCachedSceneAndAnyChangeRedrawsIt) {
  app::ViewerOptions o = options(freshRoot("at_rest"));
  o.settings.color = "graspness";
  app::ViewerController c(o);
  PictureRenderer r;
  const auto frame = [&] {
    c.update();
    c.draw(r);
    r.backend().finish();
    return r.backend().counters();
  };
  const auto first = frame();
  const ImageRgba8 drawn = r.readPixels();
  // Hovering changes nothing of the scene: the cached image, not one more point draw.
  InputEvent move;
  move.kind = InputEvent::Kind::Move;
  move.pixel = {200, 150};
  c.handle(move);
  const auto rest = frame();
  EXPECT_EQ(rest.pointDraws, first.pointDraws);
  EXPECT_EQ(rest.cachedTargetRestores, first.cachedTargetRestores + 1);
  EXPECT_TRUE(test::imagesMatch(drawn, r.readPixels(), "at_rest_cache", "the cached scene"));
  // A colour change and a camera move each draw the scene again.
  c.model().settings.colormap = "turbo";
  EXPECT_EQ(frame().pointDraws, rest.pointDraws + 1);
  InputEvent wheel;
  wheel.kind = InputEvent::Kind::Scroll;
  wheel.pixel = {320, 180};
  wheel.scrollSteps = 1;
  c.handle(wheel);
  const std::size_t before = r.backend().counters().pointDraws;
  EXPECT_GT(frame().pointDraws, before);
}

TEST_F(ViewerDraw, TheInspectedGraspFadesTheOthers) {
  app::ViewerOptions o = options(freshRoot("inspected"));
  o.session.grasps = grasps_;
  o.settings.nms = true;
  app::ViewerController c(o);
  PictureRenderer r;
  c.update();
  c.draw(r);
  ASSERT_FALSE(c.picture().selection.indices.empty());
  EXPECT_EQ(r.backend().counters().lastGripperDim, 0.f);
  const std::size_t drawsBefore = r.backend().counters().gripperDraws;
  c.model().requests.inspectGrasp = c.picture().selection.indices[1];
  c.update();
  c.draw(r);
  ASSERT_TRUE(c.picture().inspectedShown);
  EXPECT_EQ(*c.picture().inspectedShown, 1u);
  EXPECT_GT(r.backend().counters().lastGripperDim, 0.f);
  // The others once, faded; the inspected one once more, bolder.
  EXPECT_EQ(r.backend().counters().gripperDraws, drawsBefore + 2);
}

TEST_F(ViewerDraw, APaintStrokeShowsInRgbAndAFastDragPaintsALine) {
  app::ViewerOptions o = options(freshRoot("stroke"));
  o.settings.color = "rgb";
  app::ViewerController c(o);
  PictureRenderer r;
  c.update();
  c.draw(r);
  c.model().tool = ClickTool::Paint;
  c.model().brushLabel = PointLabel::Graspable;
  c.model().brushRadius = 6.f;
  const int y = c.view().height / 2, x0 = c.view().width / 4, x1 = 3 * c.view().width / 4;
  InputEvent e;
  e.kind = InputEvent::Kind::Press;
  e.button = MouseButton::Left;
  e.pixel = {double(x0), double(y)};
  c.handle(e);
  e.kind = InputEvent::Kind::Move;  // one event across half the picture: a fast drag
  e.pixel = {double(x1), double(y)};
  c.handle(e);
  c.update();
  c.draw(r);
  const ImageRgba8 image = r.readPixels();
  const Rgb8 want = toRgb8(colormap(ColormapId::Categorical).category(1));
  const auto painted = [&](int x) {
    const std::size_t k = 4 * (std::size_t(y) * std::size_t(image.width) + std::size_t(x));
    return std::abs(int(image.pixels[k]) - want.r) <= 2 &&
           std::abs(int(image.pixels[k + 1]) - want.g) <= 2 &&
           std::abs(int(image.pixels[k + 2]) - want.b) <= 2;
  };
  int run = 0;
  for (int x = x0; x <= x1; ++x)
    run += painted(x) ? 1 : 0;
  // The stroke shows in the RGB colouring, continuous from press to release point (a few
  // pixels of the line have no depth reading; two brush discs alone would cover 8 %).
  EXPECT_GE(run, (x1 - x0) * 3 / 4) << "painted " << run << " of " << (x1 - x0 + 1) << " pixels";
  // Released: one stroke, and the painted-labels legend names the labels.
  e.kind = InputEvent::Kind::Release;
  c.handle(e);
  c.model().settings.color = "annotation";
  c.update();
  ASSERT_TRUE(c.picture().points.legend);
  const auto& names = c.picture().points.legend->categoryNames;
  EXPECT_NE(std::find(names.begin(), names.end(), "graspable"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "unlabelled (the scene in grey)"), names.end());
}

TEST_F(ViewerDraw, ASparseBundleInTheSensorViewGetsDiscsNotDust) {
  // A frame's own pixels close the sensor view at 1 px; a 15k-point bundle there would be dust.
  app::ViewerOptions o = options(freshRoot("sparse"));
  app::ViewerController frame(o);
  frame.update();
  EXPECT_EQ(frame.picture().points.style.pointSize, 1.f);
  o.session.bundle = bundle_;
  o.settings.color = "graspness_pred";
  app::ViewerController bundle(o);
  bundle.update();
  EXPECT_GE(bundle.picture().points.style.pointSize, 3.f);
}

TEST_F(ViewerDraw, FingersDarkenTowardsTheirTipsSoAGripperShowsWhichWayItOpens) {
  // One grasp seen along its height axis: the U lies in the picture. Its palm and the tip of a
  // finger are faces with the same normal, so without the depth cue they read the same.
  const std::string root = freshRoot("depth_cue");
  app::ViewerOptions o = options(root);
  Grasp g;
  g.score = 0.5;
  g.width = 0.08;
  g.depth = 0.04;
  {
    app::ViewerController probe(o);
    probe.update();
    g.translation = probe.session()
                        .cloud()
                        .positions[test::bestObjectPoint(probe.session().cloud(), "label")]
                        .cast<double>();
    // Height axis along the line of sight, approach across the picture.
    const Eigen::Vector3d sight = (g.translation - probe.view().eye).normalized();
    const Eigen::Vector3d approach = probe.view().up.cross(sight).normalized();
    g.rotation.col(0) = approach;
    g.rotation.col(1) = sight.cross(approach);
    g.rotation.col(2) = sight;
  }
  const std::string file = root + "/one_grasp.npy";
  io::writeGraspGroup(file, {g});
  o.session.grasps = file;
  o.settings.color = "depth";
  app::ViewerController c(o);
  PictureRenderer r;
  c.update();
  c.draw(r);
  ASSERT_EQ(c.picture().selection.indices.size(), 1u);
  const ImageRgba8 image = r.readPixels();
  const DrawingGripper& s = io::defaultGripperSpec().drawing;
  // Points on the faces towards the camera (gripper z = -height/2 points at the eye).
  const auto sample = [&](double x, double y) {
    const Eigen::Vector3d local(x, y, -s.height / 2);
    const Eigen::Vector2d p =
        test::pixelOf(c.view(), (g.rotation * local + g.translation).cast<float>());
    const std::size_t k = 4 * (std::size_t(std::lround(p.y())) * std::size_t(image.width) +
                               std::size_t(std::lround(p.x())));
    return Eigen::Vector3d(image.pixels[k], image.pixels[k + 1], image.pixels[k + 2]);
  };
  const Eigen::Vector3d palm = sample(-(s.depthBase + s.fingerWidth / 2), g.width / 4);
  const Eigen::Vector3d tip = sample(g.depth - 0.003, g.width / 2 + s.fingerWidth / 2);
  ASSERT_GT(palm.sum(), 0.0);
  // The same hue, darker: the palm keeps the exact colour, the tips lose up to 45 %.
  EXPECT_LT((palm / palm.sum() - tip / tip.sum()).norm(), 0.06)
      << palm.transpose() << " / " << tip.transpose();
  EXPECT_LT(tip.sum(), 0.75 * palm.sum()) << palm.transpose() << " / " << tip.transpose();
}

}  // namespace
}  // namespace graspscope
