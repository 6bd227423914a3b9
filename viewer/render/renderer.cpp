// graspscope: viewer/render/renderer.cpp
#include "viewer/render/renderer.h"

namespace graspscope::render {

Renderer::~Renderer() {
  release();
}

void Renderer::release() {
  backend_.destroyBuffer(positions_);
  backend_.destroyBuffer(colors_);
  for (auto& [name, buffer] : fields_)
    backend_.destroyBuffer(buffer);
  positions_ = colors_ = 0;
  fields_.clear();
}

void Renderer::setCloud(const PointCloud& cloud) {
  release();
  cloud_ = &cloud;
  if (cloud.empty()) return;
  positions_ =
      backend_.createBuffer(cloud.positions.data(), cloud.size() * sizeof(Eigen::Vector3f));
  if (cloud.hasColors())
    colors_ = backend_.createBuffer(cloud.colors.data(), cloud.size() * sizeof(Rgb8));
}

void Renderer::invalidateField(const std::string& name) {
  auto it = fields_.find(name);
  if (it == fields_.end()) return;
  backend_.destroyBuffer(it->second);
  fields_.erase(it);
}

BufferHandle Renderer::fieldBuffer(const ScalarField& field) {
  auto it = fields_.find(field.name);
  if (it != fields_.end()) return it->second;
  const BufferHandle b =
      backend_.createBuffer(field.values.data(), field.values.size() * sizeof(float));
  fields_[field.name] = b;
  return b;
}

void Renderer::draw(const ResolvedPointStyle& resolved, const ViewSpec& view,
                    const Eigen::Vector3f& background) {
  backend_.beginFrame(view.width, view.height, background);
  if (!cloud_ || cloud_->empty()) return;
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "positions upload as packed floats");
  static_assert(sizeof(Rgb8) == 3, "colours upload as packed bytes");

  const PointStyle& s = resolved.style;
  PointDraw d;
  d.positions = positions_;
  d.count = cloud_->size();
  d.pointSize = s.pointSize;
  d.colormap = s.colormap;
  d.range = resolved.range;
  switch (s.source) {
    case ColorSource::Rgb:
      d.mode = PointColorMode::Rgb;
      d.colors = colors_;
      break;
    case ColorSource::Uniform:
      d.mode = PointColorMode::Uniform;
      d.uniformColor =
          Eigen::Vector3f(s.uniformColor.r, s.uniformColor.g, s.uniformColor.b) / 255.f;
      break;
    case ColorSource::Field:
      d.mode = resolved.field->categorical ? PointColorMode::Categorical : PointColorMode::Scalar;
      d.scalars = fieldBuffer(*resolved.field);
      break;
  }
  backend_.drawPoints(d, viewProjection(view));
}

}  // namespace graspscope::render
