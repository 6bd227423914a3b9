// graspscope: io/formats/grasp_files.cpp
#include "io/formats/grasp_files.h"

#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "graspscope_assets.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"
#include "io/formats/npy.h"

namespace graspscope::io {

GraspGroup readGraspGroup(const std::string& path) {
  const NpyArray a = readNpy(path);
  if (a.shape.size() != 2 || a.shape[1] != static_cast<std::size_t>(kGraspRowLength)) {
    const bool empty1d = a.shape.size() == 1 && a.shape[0] == 0;
    if (!empty1d)
      throw Error(path, "grasp array is " + a.describe() +
                            "; a GraspGroup is (N, 17): score, width, height, depth, "
                            "rotation (9), translation (3), object_id");
  }
  if (!a.isFloating())
    throw Error(path, "grasp array is " + a.describe() + "; expected float32 or float64");
  const std::size_t n = a.shape.size() == 2 ? a.shape[0] : 0;
  return graspsFromRows(a.toDouble(), n, path);
}

void writeGraspGroup(const std::string& path, const GraspGroup& grasps) {
  const std::vector<double> rows = graspRows(grasps);
  writeNpy(path, DType::Float64, {grasps.size(), static_cast<std::size_t>(kGraspRowLength)},
           rows.data());
}

static GripperSpec parseGripperSpecUnchecked(const std::string& text, const std::string& source) {
  const nlohmann::json j = parseJson(text, source);
  const auto number = [&](const nlohmann::json& obj, const char* section, const char* key) {
    if (!obj.contains(key) || !obj[key].is_number())
      throw Error(source, std::string("gripper spec needs a number ") + section + "." + key);
    const double v = obj[key].get<double>();
    if (!(v >= 0))
      throw Error(source, std::string("gripper spec ") + section + "." + key + " must be >= 0");
    return v;
  };
  // A count read as a double: casting one beyond int's range would be undefined.
  const auto countOf = [&](double v, const char* key) {
    if (!(v <= 1e6)) throw Error(source, std::string("gripper spec ") + key + " must be <= 1e6");
    return static_cast<int>(v);
  };
  const auto section = [&](const char* name) -> const nlohmann::json& {
    if (!j.contains(name) || !j[name].is_object())
      throw Error(source, std::string("gripper spec has no '") + name + "'");
    return j[name];
  };
  GripperSpec s;
  s.name = j.value("name", "unnamed");
  const auto& d = section("drawing");
  s.drawing = {number(d, "drawing", "height"), number(d, "drawing", "finger_width"),
               number(d, "drawing", "tail_length"), number(d, "drawing", "depth_base")};
  const auto& e = section("evaluation");
  s.evaluation = {
      number(e, "evaluation", "height"), number(e, "evaluation", "finger_width"),
      number(e, "evaluation", "depth_base"),
      countOf(number(e, "evaluation", "empty_min_points"), "evaluation.empty_min_points"),
      number(e, "evaluation", "crop_margin")};
  const auto& m = section("model_free_detector");
  s.detector = {number(m, "model_free_detector", "finger_width"),
                number(m, "model_free_detector", "finger_length")};
  if (!j.contains("max_width") || !j["max_width"].is_number())
    throw Error(source, "gripper spec needs max_width");
  s.maxWidth = j["max_width"].get<double>();
  return s;
}

GripperSpec parseGripperSpec(const std::string& text, const std::string& source) {
  return readJsonDocument(source, "gripper spec",
                          [&] { return parseGripperSpecUnchecked(text, source); });
}

const GripperSpec& defaultGripperSpec() {
  static const GripperSpec spec = [] {
    for (const auto& f : assets::kAllFiles)
      if (f.name == "graspnet.json")
        return parseGripperSpec(std::string(f.source), "assets/grippers/graspnet.json");
    throw Error("assets/grippers/graspnet.json is not embedded in this build");
  }();
  return spec;
}

GripperSpec readGripperSpec(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return parseGripperSpec(std::string(bytes.begin(), bytes.end()), path);
}

}  // namespace graspscope::io
