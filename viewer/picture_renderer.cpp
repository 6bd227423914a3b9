// graspscope: viewer/picture_renderer.cpp
#include "viewer/picture_renderer.h"

#include "engine/core/log.h"
#include "viewer/render/backend.h"
#include "viewer/render/renderer.h"
#include "viewer/ui/overlay_painter.h"

namespace graspscope {

PictureRenderer::PictureRenderer(render::HeadlessPlatform platform)
    : PictureRenderer(render::createHeadlessContext(platform)) {}

PictureRenderer::PictureRenderer(std::unique_ptr<render::GlContext> context)
    : context_(std::move(context)) {
  context_->makeCurrent();
  glRenderer_ = render::currentGlRenderer();
  Log::info("GL_RENDERER = " + glRenderer_ + " [" + context_->description() + ", " +
            render::currentGlVersion() + "]");
  backend_ = render::createGlBackend();
  renderer_ = std::make_unique<render::Renderer>(*backend_);
}

PictureRenderer::~PictureRenderer() {
  // GL objects go before the context that owns them.
  overlay_.reset();
  renderer_.reset();
  backend_.reset();
  context_.reset();
}

std::string PictureRenderer::contextDescription() const {
  return context_->description();
}

void PictureRenderer::setCloud(const PointCloud& cloud) {
  renderer_->setCloud(cloud);
}

void PictureRenderer::setGrasps(const GraspGroup& grasps, const std::vector<bool>& flagged,
                                const DrawingGripper& gripper, const std::vector<float>* values,
                                std::optional<std::size_t> inspected) {
  renderer_->setGrasps(grasps, flagged, gripper, values, inspected);
}

void PictureRenderer::setVisibility(const std::vector<std::uint8_t>& visible) {
  renderer_->setVisibility(visible);
}

void PictureRenderer::setOverlay(const OverlayPoints& points, const Mesh& mesh,
                                 const std::vector<OverlayMesh>& coloured) {
  renderer_->setOverlay(points, mesh, coloured);
}

ImageRgba8 PictureRenderer::render(const ResolvedPointStyle* style, const PictureStyle& picture,
                                   const ViewSpec& view, const ResolvedGraspStyle* grasps,
                                   const ResolvedOverlayStyle* overlay) {
  // A picture that is read back (a PNG, a report) is never a level-of-detail draw.
  const std::size_t stride = renderer_->pointStride();
  renderer_->setPointStride(1);
  draw(style, picture, view, grasps, overlay);
  renderer_->setPointStride(stride);
  return backend_->readPixels();
}

namespace {
LegendLayout legendLayoutOf(const PictureStyle& p) {
  return {p.legendPlacement, p.legendArea, p.legendTextScale};
}
}  // namespace

std::vector<LegendSpec> PictureRenderer::legendsOf(const ResolvedPointStyle* style,
                                                   const PictureStyle& picture,
                                                   const ResolvedGraspStyle* grasps,
                                                   const ResolvedOverlayStyle* overlay) const {
  std::vector<LegendSpec> legends;
  if (!picture.legend) return legends;
  if (style && style->legend) legends.push_back(*style->legend);
  if (overlay && overlay->legend) legends.push_back(*overlay->legend);
  if (grasps && grasps->legend && renderer_->graspCount()) legends.push_back(*grasps->legend);
  return legends;
}

std::vector<PixelRect> PictureRenderer::layoutLegends(const ResolvedPointStyle* style,
                                                      const PictureStyle& picture,
                                                      const ViewSpec& view,
                                                      const ResolvedGraspStyle* grasps,
                                                      const ResolvedOverlayStyle* overlay) {
  const std::vector<LegendSpec> legends = legendsOf(style, picture, grasps, overlay);
  if (legends.empty()) return {};
  if (!overlay_) overlay_ = std::make_unique<ui::OverlayPainter>();
  return overlay_->layoutLegends(legends, view.width, view.height, legendLayoutOf(picture));
}

void PictureRenderer::draw(const ResolvedPointStyle* style, const PictureStyle& picture,
                           const ViewSpec& view, const ResolvedGraspStyle* grasps,
                           const ResolvedOverlayStyle* overlay) {
  renderer_->draw(style, view, picture.background, grasps, overlay);
  const std::vector<LegendSpec> legends = legendsOf(style, picture, grasps, overlay);
  legendRects_.clear();
  if (!legends.empty()) {
    if (!overlay_) overlay_ = std::make_unique<ui::OverlayPainter>();
    legendRects_ = overlay_->drawLegends(legends, view.width, view.height, legendLayoutOf(picture));
  }
}

ImageRgba8 PictureRenderer::renderLegends(const ResolvedPointStyle* style,
                                          const PictureStyle& picture, const ViewSpec& view,
                                          const ResolvedGraspStyle* grasps,
                                          const ResolvedOverlayStyle* overlay) {
  renderer_->draw(nullptr, view, picture.background);
  const std::vector<LegendSpec> legends = legendsOf(style, picture, grasps, overlay);
  legendRects_.clear();
  if (!legends.empty()) {
    if (!overlay_) overlay_ = std::make_unique<ui::OverlayPainter>();
    legendRects_ = overlay_->drawLegends(legends, view.width, view.height, legendLayoutOf(picture));
  }
  return backend_->readPixels();
}

void PictureRenderer::drawToWindow() {
  backend_->setWindowTarget(true);
}

ImageRgba8 PictureRenderer::readPixels() {
  return backend_->readPixels();
}

}  // namespace graspscope
