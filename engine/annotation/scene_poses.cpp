// graspscope: engine/annotation/scene_poses.cpp
#include "engine/annotation/scene_poses.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>

namespace graspscope {
namespace {

const Eigen::Matrix4d& cameraPose(const std::vector<Eigen::Matrix4d>& poses, int frame) {
  static const Eigen::Matrix4d identity = Eigen::Matrix4d::Identity();
  return frame >= 0 && static_cast<std::size_t>(frame) < poses.size()
             ? poses[static_cast<std::size_t>(frame)]
             : identity;
}

// `change` applied in the table frame about the object's origin.
Eigen::Matrix4d inTable(const Eigen::Matrix4d& toCamera, const Eigen::Matrix4d& cameraToTable,
                        const Eigen::Matrix3d& rotation, const Eigen::Vector3d& shift) {
  Eigen::Matrix4d inT = cameraToTable * toCamera;
  inT.topLeftCorner<3, 3>() = rotation * inT.topLeftCorner<3, 3>();
  inT.topRightCorner<3, 1>() += shift;
  return cameraToTable.inverse() * inT;
}

}  // namespace

void ScenePoses::commit() {
  ++revision_;
  redo_.clear();
}

std::size_t ScenePoses::add(int modelId, const Eigen::Matrix4d& toCamera0) {
  undo_.push_back(objects_);
  objects_.push_back({modelId, toCamera0, {}});
  commit();
  return objects_.size() - 1;
}

void ScenePoses::setPose(std::size_t object, int frame, const Eigen::Matrix4d& toCamera,
                         const std::vector<Eigen::Matrix4d>& cameraPoses, bool refineOnly,
                         bool merge) {
  if (object >= objects_.size()) return;
  if (!merge || undo_.empty()) undo_.push_back(objects_);
  PosedObject& o = objects_[object];
  if (refineOnly) {
    o.refined[frame] = toCamera;
  } else {
    o.toCamera0 = cameraPose(cameraPoses, frame) * toCamera;
    o.refined.erase(frame);
  }
  commit();
}

void ScenePoses::clearRefinement(std::size_t object, int frame) {
  if (object >= objects_.size() || !objects_[object].refined.count(frame)) return;
  undo_.push_back(objects_);
  objects_[object].refined.erase(frame);
  commit();
}

void ScenePoses::remove(std::size_t object) {
  if (object >= objects_.size()) return;
  undo_.push_back(objects_);
  objects_.erase(objects_.begin() + static_cast<long>(object));
  commit();
}

void ScenePoses::reset(std::vector<PosedObject> objects, bool keepHistory) {
  if (keepHistory) {
    undo_.push_back(objects_);
    commit();
  } else {
    undo_.clear();
    redo_.clear();
  }
  objects_ = std::move(objects);
}

bool ScenePoses::undo() {
  if (undo_.empty()) return false;
  redo_.push_back(objects_);
  objects_ = std::move(undo_.back());
  undo_.pop_back();
  ++revision_;
  return true;
}

bool ScenePoses::redo() {
  if (redo_.empty()) return false;
  undo_.push_back(objects_);
  objects_ = std::move(redo_.back());
  redo_.pop_back();
  ++revision_;
  return true;
}

Eigen::Matrix4d ScenePoses::poseIn(std::size_t object, int frame,
                                   const std::vector<Eigen::Matrix4d>& cameraPoses) const {
  const PosedObject& o = objects_.at(object);
  const auto r = o.refined.find(frame);
  if (r != o.refined.end()) return r->second;
  return cameraPose(cameraPoses, frame).inverse() * o.toCamera0;
}

bool dropOnTable(const std::vector<Eigen::Vector3f>& vertices, const Eigen::Matrix3d& rotation,
                 double u, double v, double fx, double fy, double cx, double cy,
                 const Eigen::Matrix4d& cameraToTable, Eigen::Matrix4d& toCamera) {
  const Eigen::Matrix3d r = cameraToTable.topLeftCorner<3, 3>();
  const Eigen::Vector3d origin = cameraToTable.topRightCorner<3, 1>();
  const Eigen::Vector3d dir = r * Eigen::Vector3d((u - cx) / fx, (v - cy) / fy, 1.0);
  if (std::abs(dir.z()) < 1e-9) return false;
  const double t = -origin.z() / dir.z();
  if (!(t > 0)) return false;
  toCamera = restOnTable(vertices, rotation, origin + t * dir, cameraToTable);
  return true;
}

Eigen::Matrix4d restOnTable(const std::vector<Eigen::Vector3f>& vertices,
                            const Eigen::Matrix3d& rotation, const Eigen::Vector3d& tablePoint,
                            const Eigen::Matrix4d& cameraToTable) {
  double lowest = std::numeric_limits<double>::infinity();
  for (const auto& p : vertices)
    lowest = std::min(lowest, (rotation * p.cast<double>()).z());
  if (vertices.empty()) lowest = 0;
  Eigen::Matrix4d inT = Eigen::Matrix4d::Identity();
  inT.topLeftCorner<3, 3>() = rotation;
  inT.topRightCorner<3, 1>() = Eigen::Vector3d(tablePoint.x(), tablePoint.y(), -lowest);
  return cameraToTable.inverse() * inT;
}

Eigen::Matrix4d slideOnTable(const Eigen::Matrix4d& toCamera, const Eigen::Matrix4d& cameraToTable,
                             double dx, double dy) {
  return inTable(toCamera, cameraToTable, Eigen::Matrix3d::Identity(), {dx, dy, 0});
}

Eigen::Matrix4d turnAboutTableNormal(const Eigen::Matrix4d& toCamera,
                                     const Eigen::Matrix4d& cameraToTable, double radians) {
  return inTable(toCamera, cameraToTable,
                 Eigen::AngleAxisd(radians, Eigen::Vector3d::UnitZ()).matrix(),
                 Eigen::Vector3d::Zero());
}

Eigen::Matrix4d moveFreely(const Eigen::Matrix4d& toCamera, const Eigen::Matrix4d& cameraToTable,
                           const Eigen::Vector3d& rotationVector, const Eigen::Vector3d& shift) {
  const double angle = rotationVector.norm();
  const Eigen::Matrix3d rot = angle > 0 ? Eigen::AngleAxisd(angle, rotationVector / angle).matrix()
                                        : Eigen::Matrix3d::Identity();
  return inTable(toCamera, cameraToTable, rot, shift);
}

}  // namespace graspscope
