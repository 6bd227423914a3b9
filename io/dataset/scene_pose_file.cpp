// graspscope: io/dataset/scene_pose_file.cpp
#include "io/dataset/scene_pose_file.h"

#include <Eigen/LU>
#include <cmath>
#include <filesystem>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"

namespace graspscope::io {
namespace {

nlohmann::json matrixJson(const Eigen::Matrix4d& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      a.push_back(m(r, c));
  return a;
}

Eigen::Matrix4d matrixFrom(const nlohmann::json& a, const std::string& source,
                           const std::string& where) {
  if (!a.is_array() || a.size() != 16)
    throw Error(source, where + " is not 16 numbers (a 4x4 pose, row by row)");
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i) {
    const auto& v = a[static_cast<std::size_t>(i)];
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw Error(source, where + " holds a value that is not a finite number");
    m(i / 4, i % 4) = v.get<double>();
  }
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-5 ||
      r.determinant() < 0 || (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 0)
    throw Error(source, where + " is not a rigid transform");
  return m;
}

}  // namespace

std::string scenePosesToJson(const std::vector<PosedObject>& objects) {
  nlohmann::json j;
  j["version"] = 1;
  j["objects"] = nlohmann::json::array();
  for (const auto& o : objects) {
    nlohmann::json e;
    e["model"] = o.modelId;
    e["to_camera0"] = matrixJson(o.toCamera0);
    e["refined"] = nlohmann::json::object();
    for (const auto& [frame, pose] : o.refined)
      e["refined"][std::to_string(frame)] = matrixJson(pose);
    j["objects"].push_back(e);
  }
  return j.dump(1) + "\n";
}

std::vector<PosedObject> scenePosesFromJson(const std::string& text, const std::string& source) {
  const nlohmann::json j = parseJson(text, source);
  return readJsonDocument(source, "pose annotation", [&] {
    if (!j.is_object() || !j.contains("objects") || !j.at("objects").is_array())
      throw Error(source, "has no \"objects\" list");
    if (j.value("version", 0) != 1) throw Error(source, "is not a version 1 pose annotation");
    std::vector<PosedObject> out;
    for (const auto& e : j.at("objects")) {
      const std::string where = "object " + std::to_string(out.size());
      if (!e.is_object() || !e.contains("model") || !e.at("model").is_number_integer() ||
          e.at("model").get<long long>() < 0 || e.at("model").get<long long>() > 999)
        throw Error(source, where + " has no \"model\" id 0-999");
      PosedObject o;
      o.modelId = static_cast<int>(e.at("model").get<long long>());
      o.toCamera0 = matrixFrom(e.at("to_camera0"), source, where + "'s to_camera0");
      if (e.contains("refined")) {
        if (!e.at("refined").is_object())
          throw Error(source, where + "'s \"refined\" is not an object of frames");
        for (const auto& [key, pose] : e.at("refined").items()) {
          std::size_t used = 0;
          int frame = -1;
          try {
            frame = std::stoi(key, &used);
          } catch (const std::exception&) {
          }
          if (used != key.size() || frame < 0)
            throw Error(source, where + " refines \"" + key + "\", which is not a frame number");
          o.refined[frame] = matrixFrom(pose, source, where + "'s frame " + key);
        }
      }
      out.push_back(std::move(o));
    }
    return out;
  });
}

std::vector<PosedObject> readScenePoses(const std::string& path) {
  if (!std::filesystem::exists(path)) return {};
  const auto bytes = readFileBytes(path);
  return scenePosesFromJson(std::string(bytes.begin(), bytes.end()), path);
}

void writeScenePoses(const std::string& path, const std::vector<PosedObject>& objects) {
  writeFileAtomic(path, scenePosesToJson(objects));
}

}  // namespace graspscope::io
