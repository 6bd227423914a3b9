// graspscope: viewer/picture_renderer.h
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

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

/// Renders pictures: a GL context, the one Renderer and the overlay painter, kept alive across
/// pictures so a batch pays for context and shader set-up once. Headless by default (EGL, no
/// display); the window passes its own GLFW context, so both draw the very same way.
class PictureRenderer {
 public:
  explicit PictureRenderer(render::HeadlessPlatform platform = render::HeadlessPlatform::Auto);
  /// Draws with an existing context (a window's), which it keeps current.
  explicit PictureRenderer(std::unique_ptr<render::GlContext> context);
  render::GlContext& context() { return *context_; }
  ~PictureRenderer();
  PictureRenderer(const PictureRenderer&) = delete;
  PictureRenderer& operator=(const PictureRenderer&) = delete;

  /// Uploads a cloud (once); it must outlive the pictures rendered from it.
  void setCloud(const PointCloud& cloud);
  /// Uploads the grippers of `grasps` (see Renderer::setGrasps).
  void setGrasps(const GraspGroup& grasps, const std::vector<bool>& flagged,
                 const DrawingGripper& gripper, const std::vector<float>* values = nullptr,
                 std::optional<std::size_t> inspected = std::nullopt);

  /// Hides points whose flag is 0 (see Renderer::setVisibility).
  void setVisibility(const std::vector<std::uint8_t>& visible);
  /// Uploads overlay geometry (see Renderer::setOverlay).
  void setOverlay(const OverlayPoints& points, const Mesh& mesh,
                  const std::vector<OverlayMesh>& coloured = {});

  /// Renders the current cloud with `style` from `view` (without the cloud when style is
  /// null), with the renderer's grasps and overlay when their styles are given, legends
  /// included when they apply.
  ImageRgba8 render(const ResolvedPointStyle* style, const PictureStyle& picture,
                    const ViewSpec& view, const ResolvedGraspStyle* grasps = nullptr,
                    const ResolvedOverlayStyle* overlay = nullptr);
  /// render() without the read-back: the picture stays in the target.
  void draw(const ResolvedPointStyle* style, const PictureStyle& picture, const ViewSpec& view,
            const ResolvedGraspStyle* grasps = nullptr,
            const ResolvedOverlayStyle* overlay = nullptr);
  /// Where draw() would put the legends of this picture (pixels, y down): the same legends
  /// and layout, measured without drawing. Grasp legends count once grasps are uploaded.
  std::vector<PixelRect> layoutLegends(const ResolvedPointStyle* style, const PictureStyle& picture,
                                       const ViewSpec& view,
                                       const ResolvedGraspStyle* grasps = nullptr,
                                       const ResolvedOverlayStyle* overlay = nullptr);
  /// The legends of this picture alone, over its background (the scene is not drawn): for a
  /// client that draws the scene itself and lays the very same legend panels over it (the
  /// browser of `graspscope serve`). legendRects() says where they are.
  ImageRgba8 renderLegends(const ResolvedPointStyle* style, const PictureStyle& picture,
                           const ViewSpec& view, const ResolvedGraspStyle* grasps = nullptr,
                           const ResolvedOverlayStyle* overlay = nullptr);
  /// The legend panels of the last draw.
  const std::vector<PixelRect>& legendRects() const { return legendRects_; }
  /// Draws into the window's back buffer from now on (see Backend::setWindowTarget).
  void drawToWindow();
  /// The target's pixels: in a window, the back buffer as the next swap shows it.
  ImageRgba8 readPixels();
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
  std::vector<LegendSpec> legendsOf(const ResolvedPointStyle* style, const PictureStyle& picture,
                                    const ResolvedGraspStyle* grasps,
                                    const ResolvedOverlayStyle* overlay) const;
  std::string glRenderer_;
  std::vector<PixelRect> legendRects_;
};

}  // namespace graspscope
