// graspscope: viewer/render/renderer.h
#pragma once

#include <algorithm>
#include <map>
#include <optional>
#include <string>

#include "engine/camera/view_spec.h"
#include "engine/cloud/point_cloud.h"
#include "engine/geometry/mesh.h"
#include "engine/grasp/gripper.h"
#include "engine/scene/grasp_style.h"
#include "engine/scene/overlay_style.h"
#include "engine/scene/point_style.h"
#include "viewer/render/backend.h"

namespace graspscope::render {

/// How far the grippers that are not inspected fade towards the background.
inline constexpr float kInspectedGraspDim = 0.7f;
/// How much thicker the inspected gripper's fingers, palm and height are drawn.
inline constexpr double kInspectedGripperThickening = 2.0;

/// The gripper template as the vertex buffer drawGrippers reads: kGripperTemplateFloats per
/// vertex (base, per width, per depth) of a plain triangle list. Public so that another drawer
/// of the same picture (the browser of `graspscope serve`) gets the very same vertices.
std::vector<float> gripperTemplateVertices(const DrawingGripper& gripper);
/// One instance per grasp, kGripperInstanceFloats each (rotation columns, translation, width,
/// depth, colour value, flags: 1 flagged, 2 inspected), as Renderer::setGrasps uploads them.
std::vector<float> gripperInstanceData(const GraspGroup& grasps, const std::vector<bool>& flagged,
                                       const std::vector<float>* values,
                                       std::optional<std::size_t> inspected);
/// A mesh as the plain triangle list drawMesh reads (3 floats per vertex, 3 vertices a face).
std::vector<float> triangleList(const Mesh& mesh);
/// The inspected grasp's bolder gripper (drawn once more over its faded copy).
DrawingGripper inspectedGripper(const DrawingGripper& gripper);

/// Draws a scene through a Backend. Knows nothing of windows or UI: the window and the
/// headless PNG path call the same draw(), which is why a PNG equals what a person sees.
/// Geometry is uploaded once per setCloud(); each field's values once on first use; styles,
/// colormaps, ranges and cameras only change uniforms.
class Renderer {
 public:
  explicit Renderer(Backend& backend) : backend_(backend) {}
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads positions and colours of `cloud` and forgets cached fields. The cloud must
  /// outlive the draws (fields are uploaded lazily from it).
  void setCloud(const PointCloud& cloud);
  /// Drops the cached GPU copy of one field after its values changed.
  void invalidateField(const std::string& name);
  /// Hides the points whose flag is 0 (one byte per point; empty shows all). Uploads one float
  /// per point, never the geometry.
  void setVisibility(const std::vector<std::uint8_t>& visible);

  /// Uploads grippers for `grasps` (drawn in this order; `flagged` ones in the flagged colour),
  /// shaped like `gripper`. Replaces any previous grasps; an empty group removes them.
  /// `values` (one per grasp) replace the scores as colour values, e.g. verdict palette ids.
  /// `inspected` (an index into `grasps`) is drawn in its own colour while the others fade
  /// towards the background, so the grasp a person inspects stands out.
  void setGrasps(const GraspGroup& grasps, const std::vector<bool>& flagged,
                 const DrawingGripper& gripper, const std::vector<float>* values = nullptr,
                 std::optional<std::size_t> inspected = std::nullopt);

  std::size_t graspCount() const { return graspCount_; }

  /// Overlay geometry drawn over the scene: extra coloured point sprites (a view landscape's
  /// discs), one mesh in the style's colour (its best-view arrow) and meshes in their own
  /// colours (an explanation's contacts and cones). Replaces previous overlays.
  void setOverlay(const OverlayPoints& points, const Mesh& mesh,
                  const std::vector<OverlayMesh>& coloured = {});

  /// Clears a width×height target to the background, draws the cloud as styled (unless
  /// style is null) and, when given, the grippers and the overlay.
  void draw(const ResolvedPointStyle* style, const ViewSpec& view,
            const Eigen::Vector3f& background, const ResolvedGraspStyle* grasps = nullptr,
            const ResolvedOverlayStyle* overlay = nullptr);
  void draw(const ResolvedPointStyle& style, const ViewSpec& view,
            const Eigen::Vector3f& background, const ResolvedGraspStyle* grasps = nullptr,
            const ResolvedOverlayStyle* overlay = nullptr) {
    draw(&style, view, background, grasps, overlay);
  }

  /// Level of detail: the cloud's draws show every stride-th point only (1 = all points, the
  /// default). The window sets it while the camera moves; pictures read back headless always
  /// draw every point (PictureRenderer::render resets it).
  void setPointStride(std::size_t stride) { pointStride_ = std::max<std::size_t>(1, stride); }
  std::size_t pointStride() const { return pointStride_; }

  Backend& backend() { return backend_; }

 private:
  BufferHandle fieldBuffer(const ScalarField& field);
  void release();

  Backend& backend_;
  const PointCloud* cloud_ = nullptr;
  BufferHandle positions_ = 0, colors_ = 0, visibility_ = 0;

  BufferHandle gripperTemplate_ = 0, gripperInstances_ = 0;
  BufferHandle inspectedTemplate_ = 0, inspectedInstance_ = 0;  ///< the inspected one, bolder
  BufferHandle overlayPositions_ = 0, overlayValues_ = 0, overlayMesh_ = 0;
  std::size_t overlayPointCount_ = 0, overlayMeshVertices_ = 0;
  struct ColouredMesh {
    BufferHandle vertices = 0;
    std::size_t count = 0;
    Eigen::Vector3f color;
  };
  std::vector<ColouredMesh> colouredMeshes_;
  std::size_t gripperTemplateVertices_ = 0, graspCount_ = 0;
  bool graspInspected_ = false;
  std::map<std::string, BufferHandle> fields_;
  std::size_t pointStride_ = 1;
};

}  // namespace graspscope::render
