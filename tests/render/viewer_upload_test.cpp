// graspscope: tests/render/viewer_upload_test.cpp — the window's draw path on EGL: field and
// colormap changes upload no geometry, and the controller's picture equals the headless one.
#include <gtest/gtest.h>

#include "tests/support/image_compare.h"
#include "tests/viewer/viewer_fixture.h"
#include "viewer/picture_renderer.h"
#include "viewer/render/backend.h"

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

}  // namespace
}  // namespace graspscope
