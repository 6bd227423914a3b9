// graspscope: tests/render/viewer_upload_test.cpp — the window's draw path on EGL: field and
// colormap changes upload no geometry, and the controller's picture equals the headless one.
#include <gtest/gtest.h>

#include "tests/support/image_compare.h"
#include "tests/viewer/viewer_fixture.h"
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

}  // namespace
}  // namespace graspscope
