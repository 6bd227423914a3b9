// graspscope: io/dataset/graspnet_layout.cpp
#include "io/dataset/graspnet_layout.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/npy.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {
std::string pad(int v, int digits) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%0*d", digits, v);
  return buf;
}
}  // namespace

std::string GraspNetLayout::sceneDir(int scene) const {
  return root_ + "/scenes/scene_" + pad(scene, 4);
}
std::string GraspNetLayout::cameraDir(int scene, const std::string& camera) const {
  return sceneDir(scene) + "/" + camera;
}
std::string GraspNetLayout::rgbPath(int s, const std::string& c, int f) const {
  return cameraDir(s, c) + "/rgb/" + pad(f, 4) + ".png";
}
std::string GraspNetLayout::depthPath(int s, const std::string& c, int f) const {
  return cameraDir(s, c) + "/depth/" + pad(f, 4) + ".png";
}
std::string GraspNetLayout::labelPath(int s, const std::string& c, int f) const {
  return cameraDir(s, c) + "/label/" + pad(f, 4) + ".png";
}
std::string GraspNetLayout::metaPath(int s, const std::string& c, int f) const {
  return cameraDir(s, c) + "/meta/" + pad(f, 4) + ".mat";
}
std::string GraspNetLayout::annotationPath(int s, const std::string& c, int f) const {
  return cameraDir(s, c) + "/annotations/" + pad(f, 4) + ".xml";
}
std::string GraspNetLayout::workspaceMaskPath(int s, const std::string& c, int f) const {
  return cameraDir(s, c) + "/workspace_mask/" + pad(f, 4) + ".png";
}
std::string GraspNetLayout::cameraPosesPath(int s, const std::string& c) const {
  return cameraDir(s, c) + "/camera_poses.npy";
}
std::string GraspNetLayout::cam0WrtTablePath(int s, const std::string& c) const {
  return cameraDir(s, c) + "/cam0_wrt_table.npy";
}
std::string GraspNetLayout::camKPath(int s, const std::string& c) const {
  return cameraDir(s, c) + "/camK.npy";
}
std::string GraspNetLayout::objectIdListPath(int s) const {
  return sceneDir(s) + "/object_id_list.txt";
}
std::string GraspNetLayout::rsWrtKnPath(int s) const {
  return sceneDir(s) + "/rs_wrt_kn.npy";
}
std::string GraspNetLayout::modelDir(int m) const {
  return root_ + "/models/" + pad(m, 3);
}
std::string GraspNetLayout::modelPlyPath(int m) const {
  return modelDir(m) + "/nontextured.ply";
}
std::string GraspNetLayout::modelObjPath(int m) const {
  return modelDir(m) + "/textured.obj";
}
std::string GraspNetLayout::modelSdfPath(int m) const {
  return modelDir(m) + "/textured.sdf";
}
std::string GraspNetLayout::graspLabelPath(int m) const {
  return root_ + "/grasp_label/" + pad(m, 3) + "_labels.npz";
}
std::string GraspNetLayout::collisionLabelPath(int s) const {
  return root_ + "/collision_label/scene_" + pad(s, 4) + "/collision_labels.npz";
}
std::string GraspNetLayout::graspnessPath(int s, const std::string& c, int f) const {
  return root_ + "/graspness/scene_" + pad(s, 4) + "/" + c + "/" + pad(f, 4) + ".npy";
}

std::vector<int> GraspNetLayout::scenes() const {
  std::vector<int> ids;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root_ + "/scenes", ec)) {
    const std::string name = e.path().filename().string();
    if (e.is_directory() && name.rfind("scene_", 0) == 0 && name.size() == 10 &&
        std::all_of(name.begin() + 6, name.end(), ::isdigit))
      ids.push_back(std::stoi(name.substr(6)));
  }
  std::sort(ids.begin(), ids.end());
  return ids;
}

int GraspNetLayout::frameCount(int scene, const std::string& camera) const {
  int n = 0;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(cameraDir(scene, camera) + "/depth", ec))
    n += e.path().extension() == ".png" ? 1 : 0;
  return n;
}

bool GraspNetLayout::looksLikeDataset(const std::string& root) {
  return fs::is_directory(root + "/scenes");
}

PinholeIntrinsics graspNetIntrinsics(const std::string& camera) {
  if (camera == "kinect") return kinectIntrinsics();
  if (camera == "realsense") return realsenseIntrinsics();
  throw Error("unknown camera '" + camera + "' (GraspNet has kinect and realsense)");
}

std::vector<int> readObjectIdList(const std::string& path) {
  const auto bytes = readFileBytes(path);
  std::istringstream in(std::string(bytes.begin(), bytes.end()));
  std::vector<int> ids;
  std::string line;
  int lineNo = 0;
  while (std::getline(in, line)) {
    ++lineNo;
    line.erase(std::remove_if(line.begin(), line.end(), ::isspace), line.end());
    if (line.empty()) continue;
    if (!std::all_of(line.begin(), line.end(), ::isdigit))
      throw Error(path,
                  "line " + std::to_string(lineNo) + " is not a 0-based model id: '" + line + "'");
    ids.push_back(std::stoi(line));
  }
  return ids;
}

void writeObjectIdList(const std::string& path, const std::vector<int>& ids) {
  std::string text;
  for (int id : ids)
    text += std::to_string(id) + "\n";
  writeFileAtomic(path, text);
}

std::vector<Eigen::Matrix4d> readTransforms(const std::string& path) {
  const NpyArray a = readNpy(path);
  const bool single = a.shape == std::vector<std::size_t>{4, 4};
  if (!a.isFloating() || !(single || (a.shape.size() == 3 && a.shape[1] == 4 && a.shape[2] == 4)))
    throw Error(path,
                "transform array is " + a.describe() + "; expected (N, 4, 4) or (4, 4) floats");
  const auto v = a.toDouble();
  std::vector<Eigen::Matrix4d> out(single ? 1 : a.shape[0]);
  for (std::size_t i = 0; i < out.size(); ++i)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        out[i](r, c) = v[16 * i + 4 * r + c];
  return out;
}

Eigen::Matrix4d readTransform(const std::string& path) {
  const auto all = readTransforms(path);
  if (all.size() != 1) throw Error(path, "expected one 4x4 transform");
  return all.front();
}

void writeTransforms(const std::string& path, const std::vector<Eigen::Matrix4d>& transforms) {
  std::vector<double> v;
  for (const auto& m : transforms)
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        v.push_back(m(r, c));
  writeNpy(path, DType::Float64, {transforms.size(), 4, 4}, v.data());
}

void writeTransform(const std::string& path, const Eigen::Matrix4d& m) {
  std::vector<double> v;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      v.push_back(m(r, c));
  writeNpy(path, DType::Float64, {4, 4}, v.data());
}

PinholeIntrinsics readCamK(const std::string& path, int width, int height) {
  const NpyArray a = readNpy(path);
  if (a.shape != std::vector<std::size_t>{3, 3} || !a.isFloating())
    throw Error(path, "camK is " + a.describe() + "; expected (3, 3) floats");
  const auto v = a.toDouble();
  return {v[0], v[4], v[2], v[5], width, height};
}

void writeCamK(const std::string& path, const PinholeIntrinsics& k) {
  const double v[9] = {k.fx, 0, k.cx, 0, k.fy, k.cy, 0, 0, 1};
  writeNpy(path, DType::Float64, {3, 3}, v);
}

}  // namespace graspscope::io
