// graspscope: app/session/label_object_request.h — `graspscope label-object`'s request for every
// caller: a user's mesh into a GraspNet-layout dataset as model NNN with its grasp labels.
#pragma once

#include <Eigen/Core>
#include <string>

#include "engine/geometry/mesh_repair.h"

namespace graspscope::app {

struct LabelObjectRequest {
  std::string mesh;        ///< .obj, .ply or .stl
  std::string dataset;     ///< root (created if missing)
  int id = -1;             ///< model id NNN, 0–999
  double scale = 1;        ///< file units → metres (0.001 for a mesh in millimetres)
  float spacing = 0.005f;  ///< label points on the surface (m)
  int sdfDim = 100;
  std::string name;  ///< written into textured.obj's header (default: the mesh's file name)
};

struct LabelObjectResult {
  MeshRepairReport repair;
  Eigen::Vector3d extent = Eigen::Vector3d::Zero();  ///< bounding box after --scale (m)
  std::size_t triangles = 0, labelPoints = 0;
  int filesWritten = 0;
  bool labelled = false;  ///< false: the labels were already there, current
  double seconds = 0;
};

/// Checks the request and the mesh (readable, not empty, not over 1 m or under 1 cm after
/// --scale, not another object than models/NNN already holds), repairs it, writes
/// models/NNN/ and grasp_label/NNN_labels.npz (resuming an interrupted run). Throws
/// graspscope::Error naming the option or file and the problem; nothing is written before the
/// checks pass.
LabelObjectResult labelObject(const LabelObjectRequest& request);

}  // namespace graspscope::app
