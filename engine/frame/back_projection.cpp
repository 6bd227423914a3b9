// graspscope: engine/frame/back_projection.cpp
#include <cmath>
#include <sstream>

#include "engine/core/error.h"
#include "engine/frame/rgbd_frame.h"

namespace graspscope {

void validateFrame(const RgbdFrame& f) {
  const auto fail = [&](const std::string& problem) { throw Error(f.source, problem); };
  if (f.width <= 0 || f.height <= 0) fail("empty depth image");
  if (f.depth.size() != f.pixelCount()) fail("depth buffer does not match its size");
  if (!(f.factorDepth > 0) || !std::isfinite(f.factorDepth)) {
    std::ostringstream os;
    os << "factor_depth is " << f.factorDepth << "; it must be a positive number (1000 for mm)";
    fail(os.str());
  }
  const auto& k = f.intrinsics;
  if (!(k.fx > 0) || !(k.fy > 0) || !std::isfinite(k.cx) || !std::isfinite(k.cy)) {
    std::ostringstream os;
    os << "intrinsic_matrix has fx=" << k.fx << ", fy=" << k.fy
       << "; focal lengths must be positive";
    fail(os.str());
  }
  // GraspNet asserts depth.shape == (camera.height, camera.width). Our intrinsics carry no
  // size, so check that the principal point sits near the image centre: intrinsics for
  // 1280×720 on a 640×480 image (anygrasp_sdk#32) put it far outside that band.
  const bool cxOk = k.cx > 0.25 * f.width && k.cx < 0.75 * f.width;
  const bool cyOk = k.cy > 0.25 * f.height && k.cy < 0.75 * f.height;
  if (!cxOk || !cyOk) {
    std::ostringstream os;
    os << "the intrinsics (cx=" << k.cx << ", cy=" << k.cy << ") do not fit the " << f.width << "x"
       << f.height
       << " depth image: the principal point must lie near the image centre; were they "
          "calibrated for another resolution (about "
       << static_cast<int>(std::lround(2 * k.cx + 1)) << "x"
       << static_cast<int>(std::lround(2 * k.cy + 1)) << ")?";
    fail(os.str());
  }
  const auto sizeCheck = [&](std::size_t n, const char* what) {
    if (n != 0 && n != f.pixelCount()) {
      std::ostringstream os;
      os << what << " has " << n << " pixels but the depth image has " << f.pixelCount() << " ("
         << f.width << "x" << f.height << ")";
      fail(os.str());
    }
  };
  sizeCheck(f.color.size(), "the colour image");
  sizeCheck(f.mask.size(), "the workspace mask");
  sizeCheck(f.label.size(), "the label image");
  if (f.poses.size() != f.clsIndexes.size()) fail("poses and cls_indexes differ in length");
}

BackProjection backProject(const RgbdFrame& f) {
  validateFrame(f);
  BackProjection out;
  auto& cloud = out.cloud;
  cloud.frame = CloudFrame::camera();
  const bool useMask = !f.mask.empty(), hasColor = !f.color.empty(), hasLabel = !f.label.empty();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < f.pixelCount(); ++i)
    kept += (f.depth[i] > 0 && (!useMask || f.mask[i])) ? 1 : 0;
  cloud.positions.reserve(kept);
  out.pixelIndex.reserve(kept);
  if (hasColor) cloud.colors.reserve(kept);
  ScalarField depth{"depth", {}, false}, label{"label", {}, true};
  depth.values.reserve(kept);
  if (hasLabel) label.values.reserve(kept);

  const auto& k = f.intrinsics;
  for (int v = 0; v < f.height; ++v) {
    for (int u = 0; u < f.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * f.width + u;
      if (f.depth[i] == 0 || (useMask && !f.mask[i])) continue;
      const double z = static_cast<double>(f.depth[i]) / f.factorDepth;
      const double x = (static_cast<double>(u) - k.cx) * z / k.fx;
      const double y = (static_cast<double>(v) - k.cy) * z / k.fy;
      cloud.positions.emplace_back(static_cast<float>(x), static_cast<float>(y),
                                   static_cast<float>(z));
      out.pixelIndex.push_back(static_cast<std::int32_t>(i));
      depth.values.push_back(static_cast<float>(z));
      if (hasColor) cloud.colors.push_back(f.color[i]);
      if (hasLabel) label.values.push_back(static_cast<float>(f.label[i]));
    }
  }
  cloud.setField(std::move(depth));
  alignFrameToSupportPlane(cloud);
  addHeightField(cloud);
  if (hasLabel) cloud.setField(std::move(label));
  return out;
}

}  // namespace graspscope
