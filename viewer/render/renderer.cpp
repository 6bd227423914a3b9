// graspscope: viewer/render/renderer.cpp
#include "viewer/render/renderer.h"

#include "engine/scene/level_of_detail.h"

namespace graspscope::render {

std::vector<float> triangleList(const Mesh& mesh) {
  std::vector<float> tris;
  tris.reserve(mesh.triangles.size() * 9);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c)
        tris.push_back(mesh.vertices[static_cast<std::size_t>(t[k])][c]);
  return tris;
}

std::vector<float> gripperTemplateVertices(const DrawingGripper& gripper) {
  const GripperTemplate t = gripperTemplate(gripper);
  std::vector<float> vertices;
  for (const auto& tri : t.triangles)
    for (int k = 0; k < 3; ++k)
      for (const auto* v : {&t.base, &t.perWidth, &t.perDepth})
        for (int c = 0; c < 3; ++c)
          vertices.push_back((*v)[tri[k]][c]);
  return vertices;
}

std::vector<float> gripperInstanceData(const GraspGroup& grasps, const std::vector<bool>& flagged,
                                       const std::vector<float>* values,
                                       std::optional<std::size_t> inspected) {
  std::vector<float> instances;
  instances.reserve(grasps.size() * kGripperInstanceFloats);
  for (std::size_t i = 0; i < grasps.size(); ++i) {
    const Grasp& g = grasps[i];
    for (int col = 0; col < 3; ++col)
      for (int r = 0; r < 3; ++r)
        instances.push_back(static_cast<float>(g.rotation(r, col)));
    for (int c = 0; c < 3; ++c)
      instances.push_back(static_cast<float>(g.translation[c]));
    instances.push_back(static_cast<float>(g.width));
    instances.push_back(static_cast<float>(g.depth));
    instances.push_back(values && i < values->size() ? (*values)[i] : static_cast<float>(g.score));
    const bool isFlagged = i < flagged.size() && flagged[i];
    const bool isInspected = inspected && i == *inspected;
    instances.push_back((isFlagged ? 1.f : 0.f) + (isInspected ? 2.f : 0.f));
  }
  return instances;
}

DrawingGripper inspectedGripper(const DrawingGripper& gripper) {
  DrawingGripper bold = gripper;
  bold.fingerWidth *= kInspectedGripperThickening;
  bold.height *= kInspectedGripperThickening;
  return bold;
}

Renderer::~Renderer() {
  release();
  backend_.destroyBuffer(gripperTemplate_);
  backend_.destroyBuffer(gripperInstances_);
  backend_.destroyBuffer(inspectedTemplate_);
  backend_.destroyBuffer(inspectedInstance_);
  backend_.destroyBuffer(overlayPositions_);
  backend_.destroyBuffer(overlayValues_);
  backend_.destroyBuffer(overlayMesh_);
  for (const ColouredMesh& m : colouredMeshes_)
    backend_.destroyBuffer(m.vertices);
}

void Renderer::setOverlay(const OverlayPoints& points, const Mesh& mesh,
                          const std::vector<OverlayMesh>& coloured) {
  for (BufferHandle* b : {&overlayPositions_, &overlayValues_, &overlayMesh_}) {
    backend_.destroyBuffer(*b);
    *b = 0;
  }
  for (const ColouredMesh& m : colouredMeshes_)
    backend_.destroyBuffer(m.vertices);
  colouredMeshes_.clear();
  for (const OverlayMesh& m : coloured) {
    const std::vector<float> tris = triangleList(m.mesh);
    if (tris.empty()) continue;
    colouredMeshes_.push_back({backend_.createBuffer(tris.data(), tris.size() * sizeof(float)),
                               tris.size() / 3, m.color});
  }
  overlayPointCount_ = std::min(points.positions.size(), points.values.size());
  if (overlayPointCount_) {
    overlayPositions_ = backend_.createBuffer(points.positions.data(),
                                              overlayPointCount_ * sizeof(Eigen::Vector3f));
    overlayValues_ =
        backend_.createBuffer(points.values.data(), overlayPointCount_ * sizeof(float));
  }
  const std::vector<float> tris = triangleList(mesh);
  overlayMeshVertices_ = tris.size() / 3;
  if (overlayMeshVertices_)
    overlayMesh_ = backend_.createBuffer(tris.data(), tris.size() * sizeof(float));
}

void Renderer::setGrasps(const GraspGroup& grasps, const std::vector<bool>& flagged,
                         const DrawingGripper& gripper, const std::vector<float>* values,
                         std::optional<std::size_t> inspected) {
  backend_.destroyBuffer(gripperTemplate_);
  backend_.destroyBuffer(gripperInstances_);
  backend_.destroyBuffer(inspectedTemplate_);
  backend_.destroyBuffer(inspectedInstance_);
  gripperTemplate_ = gripperInstances_ = inspectedTemplate_ = inspectedInstance_ = 0;
  graspCount_ = grasps.size();
  graspInspected_ = inspected && *inspected < grasps.size();
  if (grasps.empty()) return;
  const std::vector<float> vertices = gripperTemplateVertices(gripper);
  gripperTemplateVertices_ = vertices.size() / kGripperTemplateFloats;
  gripperTemplate_ = backend_.createBuffer(vertices.data(), vertices.size() * sizeof(float));
  const std::vector<float> instances =
      gripperInstanceData(grasps, flagged, values, graspInspected_ ? inspected : std::nullopt);
  gripperInstances_ = backend_.createBuffer(instances.data(), instances.size() * sizeof(float));
  if (graspInspected_) {
    // The inspected gripper once more, drawn bolder (fingers and palm thicker, outwards only),
    // so it stands out even when it is small in the picture.
    const std::vector<float> v = gripperTemplateVertices(inspectedGripper(gripper));
    inspectedTemplate_ = backend_.createBuffer(v.data(), v.size() * sizeof(float));
    const float* one = instances.data() + *inspected * kGripperInstanceFloats;
    inspectedInstance_ = backend_.createBuffer(one, kGripperInstanceFloats * sizeof(float));
  }
}

void Renderer::release() {
  backend_.destroyBuffer(positions_);
  backend_.destroyBuffer(colors_);
  backend_.destroyBuffer(visibility_);
  for (auto& [name, buffer] : fields_)
    backend_.destroyBuffer(buffer);
  positions_ = colors_ = visibility_ = 0;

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

void Renderer::setVisibility(const std::vector<std::uint8_t>& visible) {
  backend_.destroyBuffer(visibility_);
  visibility_ = 0;
  if (visible.empty() || !cloud_) return;
  std::vector<float> v(cloud_->size(), 1.f);
  for (std::size_t i = 0; i < v.size() && i < visible.size(); ++i)
    v[i] = visible[i] ? 1.f : 0.f;
  visibility_ = backend_.createBuffer(v.data(), v.size() * sizeof(float));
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

void Renderer::draw(const ResolvedPointStyle* style, const ViewSpec& view,
                    const Eigen::Vector3f& background, const ResolvedGraspStyle* grasps,
                    const ResolvedOverlayStyle* overlay) {
  backend_.beginFrame(view.width, view.height, background);
  if (overlay && overlayPointCount_) {
    PointDraw d;
    d.positions = overlayPositions_;
    d.scalars = overlayValues_;
    d.count = overlayPointCount_;
    d.mode = colormap(overlay->colormap).categorical() ? PointColorMode::Categorical
                                                       : PointColorMode::Scalar;
    d.colormap = overlay->colormap;

    d.range = overlay->range;
    d.pointSize = overlay->pointSize;
    backend_.drawPoints(d, viewProjection(view));
  }
  if (overlay && overlayMeshVertices_) {
    MeshDraw m;
    m.vertices = overlayMesh_;
    m.vertexCount = overlayMeshVertices_;
    m.color = overlay->meshColor;
    m.eye = view.eye.cast<float>();
    backend_.drawMesh(m, viewProjection(view));
  }
  if (overlay)
    for (const ColouredMesh& c : colouredMeshes_) {
      MeshDraw m;
      m.vertices = c.vertices;
      m.vertexCount = c.count;
      m.color = c.color;
      m.eye = view.eye.cast<float>();
      backend_.drawMesh(m, viewProjection(view));
    }

  if (grasps && graspCount_) {
    GripperDraw g;
    g.templateVertices = gripperTemplate_;
    g.templateVertexCount = gripperTemplateVertices_;
    g.instances = gripperInstances_;
    g.instanceCount = graspCount_;
    g.colormap = grasps->style.colormap;
    g.range = grasps->range;
    g.categorical = colormap(g.colormap).categorical();

    g.flaggedColor = grasps->style.flaggedColor;
    if (graspInspected_) {
      g.dim = kInspectedGraspDim;
      g.dimColor = background;
    }
    g.eye = view.eye.cast<float>();
    backend_.drawGrippers(g, viewProjection(view));
    if (graspInspected_) {
      g.templateVertices = inspectedTemplate_;
      g.instances = inspectedInstance_;
      g.instanceCount = 1;
      g.overSameDepth = true;  // its inner faces lie where the faded copy drew them
      backend_.drawGrippers(g, viewProjection(view));
    }
  }
  if (!style || !cloud_ || cloud_->empty()) return;
  const ResolvedPointStyle& resolved = *style;
  static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float), "positions upload as packed floats");
  static_assert(sizeof(Rgb8) == 3, "colours upload as packed bytes");

  const PointStyle& s = resolved.style;
  PointDraw d;
  d.positions = positions_;
  d.visibility = visibility_;
  d.count = cloud_->size();
  d.stride = pointStride_;

  d.pointSize = movingPointSize(s.pointSize, double(pointStride_));
  d.colormap = s.colormap;
  d.range = resolved.range;
  d.muted = s.muted;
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
      if (s.zeroAsContext && d.mode == PointColorMode::Categorical && colors_) {
        d.colors = colors_;
        d.zeroAsContext = true;
      }
      break;
  }
  backend_.drawPoints(d, viewProjection(view));
}

}  // namespace graspscope::render
