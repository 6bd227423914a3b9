// graspscope: viewer/render/backend.h
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>

#include "engine/color/colormap.h"
#include "engine/image/image.h"

namespace graspscope::render {

/// A GPU buffer owned by a backend; 0 means "none".
using BufferHandle = std::uint32_t;

/// How a point draw colours its points.
enum class PointColorMode { Rgb = 0, Scalar = 1, Uniform = 2, Categorical = 3 };

/// One draw of a point set from buffers already on the GPU.
struct PointDraw {
  BufferHandle positions = 0;   ///< 3 floats per point.
  BufferHandle colors = 0;      ///< 3 unsigned bytes per point (Rgb mode).
  BufferHandle scalars = 0;     ///< 1 float per point (Scalar and Categorical modes).
  BufferHandle visibility = 0;  ///< 1 float per point, 0 = hidden; none = all visible.
  std::size_t count = 0;
  /// Draw every stride-th point only (points 0, stride, 2·stride, …): the window's
  /// level of detail while the camera moves. 1 draws them all.
  std::size_t stride = 1;
  PointColorMode mode = PointColorMode::Uniform;
  ColormapId colormap = ColormapId::Viridis;
  ValueRange range;
  float pointSize = 2.f;
  bool round = true;
  Eigen::Vector3f uniformColor{0.8f, 0.8f, 0.8f};
  float muted = 0.f;           ///< 0..1: colours pushed towards light grey (mutedColor)
  bool zeroAsContext = false;  ///< Categorical, with colours bound: id 0 shows the RGB as grey
};

/// One instanced draw of grippers. The template holds 9 floats per vertex (base, perWidth,
/// perDepth; a plain triangle list); each instance 16 floats (rotation columns x, y, z,
/// translation, then width, depth, colour value, flagged).
struct GripperDraw {
  BufferHandle templateVertices = 0;
  std::size_t templateVertexCount = 0;
  BufferHandle instances = 0;
  std::size_t instanceCount = 0;
  ColormapId colormap = ColormapId::GraspNet;
  ValueRange range;
  bool categorical = false;  ///< colour value = palette id (verdicts), not a scalar
  Eigen::Vector3f flaggedColor{1.f, 0.84f, 0.f};
  /// 0, or how far the grippers that are not inspected fade towards dimColor (0–1).
  float dim = 0.f;
  /// Pass the depth test at equal depth (GL_LEQUAL): a second draw over the same faces wins.
  bool overSameDepth = false;
  Eigen::Vector3f dimColor = Eigen::Vector3f::Zero();

  Eigen::Vector3f eye = Eigen::Vector3f::Zero();  ///< for the headlight
};
/// One draw of a plain triangle list (3 floats per vertex) in a single colour.
struct MeshDraw {
  BufferHandle vertices = 0;
  std::size_t vertexCount = 0;
  Eigen::Vector3f color{0.9f, 0.9f, 0.9f};
  Eigen::Vector3f eye = Eigen::Vector3f::Zero();
};

inline constexpr int kGripperTemplateFloats = 9;
inline constexpr int kGripperInstanceFloats = 16;

/// What a backend has done: lets tests prove that a colour change uploads no geometry.
struct BackendCounters {
  std::size_t buffersCreated = 0;
  std::size_t bytesUploaded = 0;
  std::size_t pointDraws = 0;
  std::size_t gripperDraws = 0;
  float lastGripperDim = 0.f;  ///< GripperDraw::dim of the last gripper draw
  std::size_t meshDraws = 0;
  std::size_t frames = 0;
  std::size_t cachedTargetRestores = 0;  ///< frames shown from the cached scene
};

/// The drawing primitives the Renderer needs, with an OpenGL implementation and a mock that
/// only records (so renderer logic is testable on machines without any GL).
class Backend {
 public:
  virtual ~Backend() = default;
  virtual BufferHandle createBuffer(const void* data, std::size_t bytes) = 0;
  virtual void destroyBuffer(BufferHandle buffer) = 0;
  /// Binds an offscreen target of this size and clears it.
  virtual void beginFrame(int width, int height, const Eigen::Vector3f& background) = 0;
  virtual void drawPoints(const PointDraw& draw, const Eigen::Matrix4f& viewProjection) = 0;
  virtual void drawGrippers(const GripperDraw& draw, const Eigen::Matrix4f& viewProjection) = 0;
  virtual void drawMesh(const MeshDraw& draw, const Eigen::Matrix4f& viewProjection) = 0;
  /// Waits until the GPU has finished the frame (for honest timings).
  virtual void finish() = 0;
  /// The current target's pixels, rows top to bottom.
  virtual ImageRgba8 readPixels() = 0;
  /// Draws into the window's default framebuffer instead of the offscreen target (same
  /// RGBA8 colour and 24-bit depth, so the same pixels), saving a copy per frame.
  virtual void setWindowTarget(bool window) = 0;
  /// Keeps a copy of the target's colour as drawn now (the scene and its legends, before the
  /// panels), so a frame in which nothing of the scene changed can show it again.
  virtual void cacheTarget() = 0;
  /// Puts the copy back into the target (same size only); false when there is none.
  virtual bool restoreCachedTarget(int width, int height) = 0;

  virtual std::string name() const = 0;
  virtual BackendCounters counters() const = 0;
};

/// The OpenGL 3.3 backend; needs a current context and compiles every shader program.
std::unique_ptr<Backend> createGlBackend();
/// A backend that records calls and returns blank images.
std::unique_ptr<Backend> createMockBackend();

}  // namespace graspscope::render
