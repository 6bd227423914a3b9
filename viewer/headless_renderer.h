// graspscope: viewer/headless_renderer.h
#pragma once

#include <memory>
#include <string>

#include "engine/camera/view_spec.h"
#include "engine/cloud/point_cloud.h"
#include "engine/image/image.h"
#include "engine/scene/point_style.h"
#include "viewer/render/gl_context.h"

namespace graspscope {

namespace render {
class Backend;
class Renderer;
}  // namespace render
namespace ui {
class OverlayPainter;
}

/// Renders pictures without a display: an EGL context, the one Renderer and the overlay
/// painter, kept alive across pictures so a batch pays for context and shader set-up once.
class HeadlessRenderer {
 public:
  explicit HeadlessRenderer(render::HeadlessPlatform platform = render::HeadlessPlatform::Auto);
  ~HeadlessRenderer();
  HeadlessRenderer(const HeadlessRenderer&) = delete;
  HeadlessRenderer& operator=(const HeadlessRenderer&) = delete;

  /// Uploads a cloud (once); it must outlive the pictures rendered from it.
  void setCloud(const PointCloud& cloud);
  /// Renders the current cloud with `style` from `view`, legend included when it applies.
  ImageRgba8 render(const ResolvedPointStyle& style, const PictureStyle& picture,
                    const ViewSpec& view);

  /// GL_RENDERER of the context ("llvmpipe (LLVM 15.0.6, 256 bits)", a GPU name, ...).
  const std::string& glRenderer() const { return glRenderer_; }
  std::string contextDescription() const;
  render::Renderer& renderer() { return *renderer_; }
  render::Backend& backend() { return *backend_; }

 private:
  std::unique_ptr<render::GlContext> context_;
  std::unique_ptr<render::Backend> backend_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<ui::OverlayPainter> overlay_;
  std::string glRenderer_;
};

}  // namespace graspscope
