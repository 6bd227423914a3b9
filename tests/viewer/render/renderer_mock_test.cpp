// graspscope: tests/viewer/render/renderer_mock_test.cpp — renderer logic on the mock backend (no
// GL).
#include <gtest/gtest.h>

#include "engine/scene/procedural_scene.h"
#include "viewer/render/backend.h"
#include "viewer/render/renderer.h"

namespace graspscope {
namespace {

TEST(RendererOnMock, ChangingColoursOrCamerasNeverReuploadsGeometry) {
  auto backend = render::createMockBackend();
  render::Renderer renderer(*backend);
  const PointCloud scene = makeTableTopScene();
  renderer.setCloud(scene);
  const auto afterLoad = backend->counters();
  EXPECT_EQ(afterLoad.buffersCreated, 2u);  // positions + colours
  EXPECT_EQ(afterLoad.bytesUploaded, scene.size() * (12 + 3));

  PictureStyle p;
  ViewSpec view = orbitView(scene.frameAlignedBounds(), scene.frame, {}, 320, 240);
  renderer.draw(resolvePointStyle(scene, p, "s"), view, p.background);
  p.points.source = ColorSource::Field;
  p.points.field = "height";
  for (auto map : {ColormapId::Viridis, ColormapId::Turbo, ColormapId::GraspNet}) {
    p.points.colormap = map;
    p.points.range = ValueRange{0.f, 0.05f};
    view.eye.x() += 0.1;
    renderer.draw(resolvePointStyle(scene, p, "s"), view, p.background);
  }
  const auto after = backend->counters();
  EXPECT_EQ(after.buffersCreated, afterLoad.buffersCreated + 1);  // the height field, once
  EXPECT_EQ(after.bytesUploaded, afterLoad.bytesUploaded + scene.size() * 4);
  EXPECT_EQ(after.pointDraws, 4u);

  renderer.invalidateField("height");
  renderer.draw(resolvePointStyle(scene, p, "s"), view, p.background);
  EXPECT_EQ(backend->counters().buffersCreated, after.buffersCreated + 1);
}

}  // namespace
}  // namespace graspscope

namespace graspscope {
namespace {

TEST(RendererOnMock, GraspsUploadOnceAndDrawInOneInstancedCall) {
  auto backend = render::createMockBackend();
  render::Renderer renderer(*backend);
  const PointCloud scene = makeTableTopScene();
  renderer.setCloud(scene);
  GraspGroup grasps(40);
  renderer.setGrasps(grasps, std::vector<bool>(40, false),
                     DrawingGripper{0.004, 0.004, 0.04, 0.02});
  const auto uploaded = backend->counters();
  PictureStyle p;
  const ResolvedGraspStyle gs = resolveGraspStyle(grasps, {}, {});
  for (int i = 0; i < 3; ++i)
    renderer.draw(resolvePointStyle(scene, p, "s"), ViewSpec{}, p.background, &gs);
  EXPECT_EQ(backend->counters().buffersCreated, uploaded.buffersCreated);
  EXPECT_EQ(backend->counters().gripperDraws, 3u);
  renderer.draw(resolvePointStyle(scene, p, "s"), ViewSpec{}, p.background);  // grasps hidden
  EXPECT_EQ(backend->counters().gripperDraws, 3u);
}

}  // namespace
}  // namespace graspscope
