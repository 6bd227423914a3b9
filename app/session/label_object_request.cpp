// graspscope: app/session/label_object_request.cpp
#include "app/session/label_object_request.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/core/error.h"
#include "engine/core/log.h"
#include "engine/geometry/mesh_sampling.h"
#include "io/dataset/graspnet_layout.h"
#include "io/dataset/object_labels.h"
#include "io/formats/grasp_files.h"
#include "io/formats/mesh_files.h"
#include "io/formats/mesh_readers.h"

namespace graspscope::app {
namespace {
namespace fs = std::filesystem;

std::string metres(const Eigen::Vector3d& e) {
  char b[96];
  std::snprintf(b, sizeof b, "%.4g x %.4g x %.4g", e.x(), e.y(), e.z());
  return b;
}

// The object models/NNN holds already, if it is another one than `mesh` (as textured.obj would
// store it: OBJ keeps 7 significant digits).
bool holdsAnotherObject(const std::string& obj, const Mesh& mesh) {
  if (!fs::exists(obj)) return false;
  const Mesh stored = io::readObj(obj);
  if (stored.vertices.size() != mesh.vertices.size() ||
      stored.triangles.size() != mesh.triangles.size())
    return true;
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    if ((stored.vertices[i] - mesh.vertices[i]).norm() > 1e-6f * (1 + mesh.vertices[i].norm()))
      return true;
  return stored.triangles != mesh.triangles;
}

}  // namespace

LabelObjectResult labelObject(const LabelObjectRequest& q) {
  const auto t0 = std::chrono::steady_clock::now();
  if (q.id < 0 || q.id > 999)
    throw Error("--id must be a model id 0-999, not " + std::to_string(q.id));
  if (!(q.scale > 0) || !std::isfinite(q.scale))
    throw Error("--scale must be a positive factor (file units to metres), not " +
                std::to_string(q.scale));
  if (!(q.spacing >= 0.001f && q.spacing <= 0.05f))
    throw Error("--spacing must be between 0.001 and 0.05 m");
  if (q.sdfDim < 13 || q.sdfDim > 1000) throw Error("--sdf-dim must be between 13 and 1000");
  std::error_code ec;
  if (fs::exists(q.dataset, ec) && !fs::is_directory(q.dataset, ec))
    throw Error(q.dataset, "is a file; --dataset names a dataset root (a folder)");
  Mesh mesh = io::readMeshFile(q.mesh);
  if (mesh.triangles.empty()) throw Error(q.mesh, "has no triangles");
  const float scale = static_cast<float>(q.scale);
  for (auto& v : mesh.vertices)
    v *= scale;
  LabelObjectResult r;
  r.repair = repairMesh(mesh);
  if (mesh.triangles.empty())
    throw Error(q.mesh, "has no triangle with an area (all " + std::to_string(r.repair.degenerate) +
                            " are degenerate)");
  const Aabb box = mesh.bounds();
  r.extent = (box.max - box.min).cast<double>();
  if (r.extent.maxCoeff() > 1.0)
    throw Error(q.mesh, "its bounding box is " + metres(r.extent) +
                            " m: an object over 1 m is probably in millimetres; pass --scale "
                            "0.001 (or the factor from its units to metres)");
  if (r.extent.maxCoeff() < 0.01)
    throw Error(q.mesh, "its bounding box is " + metres(r.extent) +
                            " m: under 1 cm, too small for the gripper; is it in metres? pass "
                            "--scale (e.g. 1000 for kilometres, 0.01 for centimetres)");
  const io::GraspNetLayout layout(q.dataset);
  if (holdsAnotherObject(layout.modelObjPath(q.id), mesh))
    throw Error(layout.modelObjPath(q.id),
                "holds another object already; pick another --id, or remove " +
                    layout.modelDir(q.id) + " to replace it");
  if (r.repair.degenerate || r.repair.duplicates || r.repair.welded)
    Log::info(q.mesh + ": removed " + std::to_string(r.repair.degenerate) + " degenerate and " +
              std::to_string(r.repair.duplicates) + " repeated triangles, welded " +
              std::to_string(r.repair.welded) + " vertices");
  if (!r.repair.watertight)
    Log::warn(q.mesh + ": the mesh is not closed (" + std::to_string(r.repair.components) +
              " part(s)); inside and outside of its SDF come from the winding number and "
              "may be wrong near the openings");
  r.triangles = mesh.triangles.size();
  io::ObjectLabelOptions o;
  o.labelSpacing = q.spacing;
  o.sdf.dim = q.sdfDim;
  o.labels.gripper = io::defaultGripperSpec().evaluation;
  o.labels.maxWidth = io::defaultGripperSpec().maxWidth;
  const std::string name =
      q.name.empty() ? fs::path(q.mesh).stem().string() + " (graspscope label-object)" : q.name;
  fs::create_directories(fs::path(layout.graspLabelPath(q.id)).parent_path());
  r.filesWritten = io::writeModelFiles(layout, q.id, mesh, name, o);
  // Labelled on the mesh as textured.obj stores it, the mesh the evaluator and synth read.
  const Mesh stored = io::readObj(layout.modelObjPath(q.id));
  r.labelPoints = sampleSurfaceEven(stored, o.labelSpacing, o.labelPointSeed).size();
  if (!fs::exists(layout.graspLabelPath(q.id))) {
    io::writeObjectGraspLabels(layout, q.id, stored, name, o);
    r.labelled = true;
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace graspscope::app
