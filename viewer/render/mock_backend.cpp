// graspscope: viewer/render/mock_backend.cpp
#include "viewer/render/backend.h"

#include <utility>

namespace graspscope::render {
namespace {

class MockBackend final : public Backend {
 public:
  BufferHandle createBuffer(const void*, std::size_t bytes) override {
    ++counters_.buffersCreated;
    counters_.bytesUploaded += bytes;
    return ++next_;
  }
  void destroyBuffer(BufferHandle) override {}
  void beginFrame(int width, int height, const Eigen::Vector3f&) override {
    width_ = width;
    height_ = height;
    ++counters_.frames;
  }
  void drawPoints(const PointDraw&, const Eigen::Matrix4f&) override { ++counters_.pointDraws; }
  void drawGrippers(const GripperDraw& d, const Eigen::Matrix4f&) override {
    ++counters_.gripperDraws;
    counters_.lastGripperDim = d.dim;
  }
  void drawMesh(const MeshDraw&, const Eigen::Matrix4f&) override { ++counters_.meshDraws; }

  void finish() override {}
  void setWindowTarget(bool) override {}
  void cacheTarget() override { cached_ = {width_, height_}; }
  bool restoreCachedTarget(int width, int height) override {
    if (cached_ != std::pair{width, height}) return false;
    ++counters_.cachedTargetRestores;
    return true;
  }

  ImageRgba8 readPixels() override { return ImageRgba8(width_, height_); }
  std::string name() const override { return "mock"; }
  BackendCounters counters() const override { return counters_; }

 private:
  BackendCounters counters_;
  BufferHandle next_ = 0;
  int width_ = 0, height_ = 0;
  std::pair<int, int> cached_{0, 0};
};

}  // namespace

std::unique_ptr<Backend> createMockBackend() {
  return std::make_unique<MockBackend>();
}

}  // namespace graspscope::render
