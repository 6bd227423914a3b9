// graspscope: viewer/headless_renderer.h
#pragma once

#include <memory>
#include <string>

#include "engine/camera/view_spec.h"
#include "engine/cloud/point_cloud.h"
#include "engine/grasp/gripper.h"
#include "engine/image/image.h"
#include "engine/scene/grasp_style.h"
#include "engine/scene/overlay_style.h"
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
  /// Uploads the grippers of `grasps` (see Renderer::setGrasps).
  void setGrasps(const GraspGroup& grasps, const std::vector<bool>& flagged,
                 const DrawingGripper& gripper);

  /// Uploads overlay geometry (see Renderer::setOverlay).
  void setOverlay(const OverlayPoints& points, const Mesh& mesh);

  /// Renders the current cloud with `style` from `view` (without the cloud when style is
  /// null), with the renderer's grasps and overlay when their styles are given, legends
  /// included when they apply.
  ImageRgba8 render(const ResolvedPointStyle* style, const PictureStyle& picture,
                    const ViewSpec& view, const ResolvedGraspStyle* grasps = nullptr,
                    const ResolvedOverlayStyle* overlay = nullptr);
  ImageRgba8 render(const ResolvedPointStyle& style, const PictureStyle& picture,
                    const ViewSpec& view, const ResolvedGraspStyle* grasps = nullptr,
                    const ResolvedOverlayStyle* overlay = nullptr) {
    return render(&style, picture, view, grasps, overlay);
  }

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
