// graspscope: io/formats/annotation_xml.h — GraspNet's annotations/NNNN.xml (reference §1.2).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace graspscope::io {

/// One <obj> of an annotation file: a 0-based model id and its pose in this frame's camera.
struct AnnotatedObject {
  int objId = 0;
  std::string name;
  std::string path;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< object → camera

  /// The 4×4 object → camera transform.
  Eigen::Matrix4d pose() const;
};

/// Reads <scene><obj><obj_id/><obj_name/><obj_path/><pos_in_world/><ori_in_world/></obj>...
/// The children are read by position, as graspnetAPI's xmlReader does. The quaternion is
/// "w x y z". Throws graspscope::Error naming the file, the object and the problem.
std::vector<AnnotatedObject> readAnnotations(const std::string& path);

/// Writes the same layout with graspnetAPI's precision (4 decimals), atomically.
void writeAnnotations(const std::string& path, const std::vector<AnnotatedObject>& objects);

}  // namespace graspscope::io
