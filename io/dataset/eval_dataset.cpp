// graspscope: io/dataset/eval_dataset.cpp
#include "io/dataset/eval_dataset.h"

#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/geometry/voxel_grid.h"
#include "io/dataset/graspness_files.h"
#include "io/formats/annotation_xml.h"
#include "io/formats/cloud_files.h"
#include "io/formats/grasp_files.h"
#include "io/formats/mesh_files.h"
#include "io/formats/sdf_file.h"

namespace graspscope::io {
namespace fs = std::filesystem;

std::vector<Eigen::Vector3d> referenceTableGrid() {
  std::vector<Eigen::Vector3d> t;
  t.reserve(125 * 125 * 6);
  // meshgrid(x, y, z, indexing='xy') flattened: y outermost, then x, then z.
  for (int iy = 0; iy < 125; ++iy)
    for (int ix = 0; ix < 125; ++ix)
      for (int iz = 0; iz < 6; ++iz)
        t.emplace_back(ix * (1.0 / 124) - 0.5, iy * (1.0 / 124) - 0.5, iz * (0.05 / 5) - 0.05);
  return t;
}

EvalSceneModels::EvalSceneModels(const GraspNetLayout& layout, int scene, const std::string& camera,
                                 const EvalOptions& options)
    : layout_(layout), scene_(scene), camera_(camera), table_(referenceTableGrid()) {
  for (const AnnotatedObject& o : readAnnotations(layout.annotationPath(scene, camera, 0))) {
    ids_.push_back(o.objId);
    if (models_.count(o.objId)) continue;
    EvalModel m;
    m.modelId = o.objId;
    const std::string ply = layout.modelPlyPath(o.objId), obj = layout.modelObjPath(o.objId);
    const std::string sdf = (fs::path(layout.modelDir(o.objId)) / "textured.sdf").string();
    if (!fs::exists(ply))
      throw Error(ply, "is missing: the evaluation samples the model's points from it");
    const bool haveSdf = fs::exists(sdf);
    if (!haveSdf && !fs::exists(obj))
      throw Error(obj,
                  "is missing, and so is textured.sdf beside it: the evaluation finds the "
                  "contacts on one of them");
    const PointCloud cloud = readPly(ply);
    std::vector<Eigen::Vector3d> points;
    points.reserve(cloud.size());
    for (const auto& p : cloud.positions)
      points.push_back(p.cast<double>());
    m.sampledPoints = voxelDownSample(points, options.modelVoxel);
    if (m.sampledPoints.empty()) throw Error(ply, "has no points");
    if (haveSdf) {
      // The reference's contact model; the mesh is then not needed.
      m.sdf = std::make_shared<DexnetSdf>(std::make_shared<const SdfGrid>(readSdf(sdf)));
    } else {
      auto caster = std::make_shared<RayCaster>();
      const Mesh mesh = readObj(obj);
      if (mesh.triangles.empty()) throw Error(obj, "has no triangles");
      caster->addMesh(mesh);
      caster->commit();
      m.mesh = std::move(caster);
    }
    models_.emplace(o.objId, std::move(m));
  }
  if (ids_.empty()) throw Error(layout.annotationPath(scene, camera, 0), "lists no objects");
}

std::map<int, std::string> EvalSceneModels::contactModels() const {
  std::map<int, std::string> out;
  for (const auto& [id, m] : models_)
    out[id] = contactModelName(m.sdf ? ContactModel::DexnetSdf : ContactModel::MeshRays);
  return out;
}

EvalFrame EvalSceneModels::frame(int frame) const {
  EvalFrame f;
  const std::string xml = layout_.annotationPath(scene_, camera_, frame);
  const std::vector<AnnotatedObject> objects = readAnnotations(xml);
  for (const AnnotatedObject& o : objects) {
    const auto it = models_.find(o.objId);
    if (it == models_.end())
      throw Error(
          xml, "lists model " + std::to_string(o.objId) + ", which frame 0 of the scene does not");
    f.objects.push_back(&it->second);
    f.poses.push_back(o.pose());
  }
  const Eigen::Matrix4d tableToCamera = cameraToTable(layout_, scene_, camera_, frame).inverse();
  const Eigen::Matrix3d R = tableToCamera.block<3, 3>(0, 0);
  const Eigen::Vector3d t = tableToCamera.block<3, 1>(0, 3);
  f.tablePoints.reserve(table_.size());
  for (const auto& p : table_)
    f.tablePoints.push_back(R * p + t);
  return f;
}

std::string dumpPath(const std::string& dump, int scene, const std::string& camera, int frame) {
  char rel[64];
  std::snprintf(rel, sizeof rel, "scene_%04d/%s/%04d.npy", scene, camera.c_str(), frame);
  return (fs::path(dump) / rel).string();
}

GraspGroup readDump(const std::string& path) {
  if (!fs::exists(path))
    throw Error(path, "is missing from the dump (pass --missing-as-empty to score it zero)");
  return readGraspGroup(path);
}

}  // namespace graspscope::io
