// graspscope: io/formats/view_spec_json.cpp
#include "io/formats/view_spec_json.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <type_traits>
#include <vector>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"

namespace graspscope::io {
using nlohmann::json;

namespace {

json vec(const Eigen::Vector3d& v) {
  return json::array({v.x(), v.y(), v.z()});
}

Eigen::Vector3d readVec(const json& j, const char* key, const Eigen::Vector3d& fallback,
                        const std::string& source) {
  if (!j.contains(key)) return fallback;
  const json& a = j.at(key);
  if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
    throw Error(source, std::string("view spec '") + key + "' must be an array of 3 numbers");
  return {a[0].get<double>(), a[1].get<double>(), a[2].get<double>()};
}

double readNumber(const json& j, const char* key, double fallback, const std::string& source) {
  if (!j.contains(key)) return fallback;
  if (!j.at(key).is_number())
    throw Error(source, std::string("view spec '") + key + "' must be a number");
  return j.at(key).get<double>();
}

}  // namespace

static json viewSpecJson(const ViewSpec& v) {
  json j;
  j["version"] = 1;
  j["eye"] = vec(v.eye);
  j["target"] = vec(v.target);
  j["up"] = vec(v.up);
  j["fov_y_deg"] = v.fovYDeg;
  j["width"] = v.width;
  j["height"] = v.height;
  j["near"] = v.zNear;
  j["far"] = v.zFar;
  if (v.intrinsics) {
    j["intrinsics"] = {{"fx", v.intrinsics->fx},
                       {"fy", v.intrinsics->fy},
                       {"cx", v.intrinsics->cx},
                       {"cy", v.intrinsics->cy}};
  }
  return j;
}

std::string viewSpecToJson(const ViewSpec& v) {
  return viewSpecJson(v).dump(2) + "\n";
}

static ViewSpec viewSpecFromJsonUnchecked(const std::string& text, const std::string& source) {
  const json j = parseJson(text, source);
  if (!j.is_object()) throw Error(source, "view spec must be a JSON object");
  if (j.contains("version") && j["version"] != 1)
    throw Error(source, "unsupported view spec version " + j["version"].dump());
  ViewSpec v;
  v.eye = readVec(j, "eye", v.eye, source);
  v.target = readVec(j, "target", v.target, source);
  v.up = readVec(j, "up", v.up, source);
  v.fovYDeg = readNumber(j, "fov_y_deg", v.fovYDeg, source);
  if (!j.contains("width") || !j.contains("height"))
    throw Error(source, "view spec needs 'width' and 'height'");
  v.width = static_cast<int>(readNumber(j, "width", v.width, source));
  v.height = static_cast<int>(readNumber(j, "height", v.height, source));
  v.zNear = readNumber(j, "near", v.zNear, source);
  v.zFar = readNumber(j, "far", v.zFar, source);
  if (j.contains("intrinsics")) {
    const json& k = j["intrinsics"];
    PinholeIntrinsics in;
    in.fx = readNumber(k, "fx", 0, source);
    in.fy = readNumber(k, "fy", 0, source);
    in.cx = readNumber(k, "cx", 0, source);
    in.cy = readNumber(k, "cy", 0, source);
    in.width = v.width;
    in.height = v.height;
    if (!(in.fx > 0 && in.fy > 0))
      throw Error(source, "view spec intrinsics need positive fx and fy");
    v.intrinsics = in;
  }
  if (v.width <= 0 || v.height <= 0 || v.width > 16384 || v.height > 16384)
    throw Error(source, "view spec width/height must be between 1 and 16384");
  if (!(v.zNear > 0 && v.zFar > v.zNear)) throw Error(source, "view spec needs 0 < near < far");
  if ((v.target - v.eye).norm() < 1e-12) throw Error(source, "view spec eye and target coincide");
  // An up vector of zero length, or along the viewing direction, leaves the camera's roll
  // undefined: the picture would be a silent guess.
  const Eigen::Vector3d up = v.up.cast<double>(), dir = (v.target - v.eye).cast<double>();
  if (!(up.norm() > 1e-9))
    throw Error(source, "view spec up is the zero vector: give the screen's up direction");
  if (up.normalized().cross(dir.normalized()).norm() < 1e-6)
    throw Error(source, "view spec up is parallel to the viewing direction (target - eye)");
  if (!(v.fovYDeg > 0 && v.fovYDeg < 180))
    throw Error(source, "view spec fov_y_deg must be in (0, 180)");
  return v;
}

ViewSpec viewSpecFromJson(const std::string& text, const std::string& source) {
  return readJsonDocument(source, "view file",
                          [&] { return viewSpecFromJsonUnchecked(text, source); });
}

ViewSpec readViewSpec(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return viewSpecFromJson(std::string(bytes.begin(), bytes.end()), path);
}

void writeViewSpec(const std::string& path, const ViewSpec& view) {
  writeFileAtomic(path, viewSpecToJson(view));
}

namespace {

template <class T>
void take(const json& section, const char* key, std::optional<T>& out, const std::string& source) {
  if (!section.contains(key)) return;
  const json& v = section.at(key);
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    // nlohmann converts 1e111 or -1 to an unsigned count without a word (undefined behaviour
    // for the float, found by fuzz_replay): a count must be a whole number that fits.
    const bool fits =
        (v.is_number_unsigned() &&
         v.get<unsigned long long>() <=
             static_cast<unsigned long long>(std::numeric_limits<T>::max())) ||
        (v.is_number_integer() && !v.is_number_unsigned() &&
         v.get<long long>() >= static_cast<long long>(std::numeric_limits<T>::min()) &&
         static_cast<unsigned long long>(std::max(0ll, v.get<long long>())) <=
             static_cast<unsigned long long>(std::numeric_limits<T>::max())) ||
        (v.is_number_float() && std::isfinite(v.get<double>()) &&
         v.get<double>() == std::floor(v.get<double>()) &&
         v.get<double>() >= double(std::numeric_limits<T>::min()) &&
         v.get<double>() <= double(std::numeric_limits<T>::max()) / 2);
    if (!fits)
      throw Error(source,
                  std::string("view state field '") + key + "' must be a whole number in range");
  }
  try {
    out = v.get<T>();
  } catch (const json::exception&) {
    throw Error(source, std::string("view state field '") + key + "' has the wrong type");
  }
}

template <class T>
struct OptionalValue {
  using type = T;
};
template <class T>
struct OptionalValue<std::optional<T>> {
  using type = T;
};

std::string knownKeys(const char* section) {
  std::string keys;
  for (const DisplaySetting& row : displaySettings())
    if (!section || std::string(row.section) == section)
      keys += (keys.empty() ? "" : ", ") + std::string(row.key);
  return "known: " + keys;
}

Eigen::Vector3f vec3f(const json& a, const char* key, const std::string& source) {
  if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
    throw Error(source, std::string("view state '") + key + "' must hold 3 numbers");
  return Eigen::Vector3f(a[0].get<float>(), a[1].get<float>(), a[2].get<float>());
}

// One display setting's value as JSON, by the type of its field.
json settingJson(const std::string& v) {
  return v;
}
json settingJson(bool v) {
  return v;
}
json settingJson(float v) {
  return v;
}
json settingJson(std::size_t v) {
  return v;
}
json settingJson(const std::optional<double>& v) {
  return *v;
}
json settingJson(const std::optional<std::size_t>& v) {
  return *v;
}
json settingJson(const std::optional<ValueRange>& v) {
  return {v->min, v->max};
}
json settingJson(const std::optional<Eigen::Vector3f>& v) {
  return {v->x(), v->y(), v->z()};
}

template <class T>
void readSetting(const json& j, const char* key, T& out, const std::string& source) {
  if constexpr (std::is_same_v<T, std::optional<ValueRange>>) {
    if (!j.is_array() || j.size() != 2 || !j[0].is_number() || !j[1].is_number())
      throw Error(source, std::string("view state '") + key + "' must be [min, max]");
    out = ValueRange{j[0].get<float>(), j[1].get<float>()};
  } else if constexpr (std::is_same_v<T, std::optional<Eigen::Vector3f>>) {
    out = vec3f(j, key, source);
  } else {
    json section = json::object();
    section[key] = j;
    std::optional<typename OptionalValue<T>::type> v;
    take(section, key, v, source);
    out = *v;
  }
}

// Reads one setting through the table; false for a key that is not one (of `section`).
bool readSettingKey(const json& j, const std::string& key, const char* section, DisplayState& out,
                    const std::string& source) {
  const DisplaySetting* row = displaySetting(key);
  if (!row || (section && std::string(row->section) != section)) return false;
  PictureSettings values;
  std::visit([&](auto member) { readSetting(j, row->key, values.*member, source); }, row->field);
  // A setting's default value is always valid (point_size 0 is automatic sizing: a replay's
  // {"point_size": 0} turns it back on).
  const PictureSettings defaults;
  const bool automatic =
      std::visit([&](auto member) { return values.*member == defaults.*member; }, row->field);
  if (row->problem && !automatic) {
    const std::string problem = row->problem(values);
    if (!problem.empty()) throw Error(source, std::string(row->key) + " " + problem);
  }
  out.setFrom(*row, values);
  return true;
}

}  // namespace

std::string viewStateToJson(const ViewState& state) {
  json j = viewSpecJson(state.camera);
  std::map<std::string, json> sections;
  const PictureSettings& values = state.display.values();
  for (const DisplaySetting& row : displaySettings())
    if (state.display.has(row.key))
      std::visit([&](auto member) { sections[row.section][row.key] = settingJson(values.*member); },
                 row.field);
  if (state.frame)
    j["frame"] = {{"scene", state.frame->scene},
                  {"frame", state.frame->frame},
                  {"camera", state.frame->camera}};
  for (const char* section : {"display", "grasps", "selection"})
    if (sections.count(section)) j[section] = sections[section];
  return j.dump(2) + "\n";
}

static ViewState viewStateFromJsonUnchecked(const std::string& text, const std::string& source) {
  ViewState s;
  s.camera = viewSpecFromJson(text, source);
  const json j = parseJson(text, source);
  for (const char* section : {"display", "grasps", "selection", "frame"})
    if (j.contains(section) && !j[section].is_object())
      throw Error(source, std::string("view state '") + section + "' must be an object");
  for (const char* section : {"display", "grasps", "selection"}) {
    if (!j.contains(section)) continue;
    for (const auto& [key, value] : j[section].items())
      if (!readSettingKey(value, key, section, s.display, source))
        throw Error(source, "unknown " + std::string(section) + " setting '" + key +
                                "' in view state (" + knownKeys(section) + ")");
  }
  if (j.contains("frame")) {
    const json& f = j["frame"];
    std::optional<int> scene, frame;
    std::optional<std::string> camera;
    take(f, "scene", scene, source);
    take(f, "frame", frame, source);
    take(f, "camera", camera, source);
    if (!scene || !frame || !camera)
      throw Error(source, "view state 'frame' needs scene, frame and camera");
    s.frame = FrameRef{*scene, *frame, *camera};
  }
  return s;
}
ViewState viewStateFromJson(const std::string& text, const std::string& source) {
  return readJsonDocument(source, "view file",
                          [&] { return viewStateFromJsonUnchecked(text, source); });
}

static DisplayState displayStateFromJsonUnchecked(const std::string& text,
                                                  const std::string& source) {
  const json j = parseJson(text, source);
  if (!j.is_object()) throw Error(source, "display settings must be a JSON object");
  DisplayState d;
  for (const auto& [key, value] : j.items())
    if (!readSettingKey(value, key, nullptr, d, source))
      throw Error(source, "unknown display setting '" + key + "' (" + knownKeys(nullptr) + ")");
  return d;
}

DisplayState displayStateFromJson(const std::string& text, const std::string& source) {
  return readJsonDocument(source, "view file",
                          [&] { return displayStateFromJsonUnchecked(text, source); });
}

ViewState readViewState(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return viewStateFromJson(std::string(bytes.begin(), bytes.end()), path);
}

void writeViewState(const std::string& path, const ViewState& state) {
  writeFileAtomic(path, viewStateToJson(state));
}

}  // namespace graspscope::io
