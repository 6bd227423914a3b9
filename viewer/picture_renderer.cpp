// graspscope: viewer/headless_renderer.cpp
#include "viewer/headless_renderer.h"

#include "engine/core/log.h"
#include "viewer/render/backend.h"
#include "viewer/render/renderer.h"
#include "viewer/ui/overlay_painter.h"

namespace graspscope {

HeadlessRenderer::HeadlessRenderer(render::HeadlessPlatform platform)
    : context_(render::createHeadlessContext(platform)) {
  glRenderer_ = render::currentGlRenderer();
  Log::info("GL_RENDERER = " + glRenderer_ + " [" + context_->description() + ", " +
            render::currentGlVersion() + "]");
  backend_ = render::createGlBackend();
  renderer_ = std::make_unique<render::Renderer>(*backend_);
}

HeadlessRenderer::~HeadlessRenderer() {
  // GL objects go before the context that owns them.
  overlay_.reset();
  renderer_.reset();
  backend_.reset();
  context_.reset();
}

std::string HeadlessRenderer::contextDescription() const {
  return context_->description();
}

void HeadlessRenderer::setCloud(const PointCloud& cloud) {
  renderer_->setCloud(cloud);
}

void HeadlessRenderer::setGrasps(const GraspGroup& grasps, const std::vector<bool>& flagged,
                                 const DrawingGripper& gripper) {
  renderer_->setGrasps(grasps, flagged, gripper);
}

void HeadlessRenderer::setOverlay(const OverlayPoints& points, const Mesh& mesh) {
  renderer_->setOverlay(points, mesh);
}

ImageRgba8 HeadlessRenderer::render(const ResolvedPointStyle* style, const PictureStyle& picture,
                                    const ViewSpec& view, const ResolvedGraspStyle* grasps,
                                    const ResolvedOverlayStyle* overlay) {
  renderer_->draw(style, view, picture.background, grasps, overlay);
  std::vector<LegendSpec> legends;
  if (picture.legend && style && style->legend) legends.push_back(*style->legend);
  if (picture.legend && overlay && overlay->legend) legends.push_back(*overlay->legend);

  if (picture.legend && grasps && grasps->legend && renderer_->graspCount())
    legends.push_back(*grasps->legend);
  if (!legends.empty()) {
    if (!overlay_) overlay_ = std::make_unique<ui::OverlayPainter>();
    overlay_->drawLegends(legends, view.width, view.height);
  }
  return backend_->readPixels();
}

}  // namespace graspscope
