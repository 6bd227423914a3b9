// graspscope: io/formats/view_spec_json.cpp
#include "io/formats/view_spec_json.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <type_traits>
#include <vector>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"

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

std::string viewSpecToJson(const ViewSpec& v) {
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
  return j.dump(2) + "\n";
}

static ViewSpec viewSpecFromJsonUnchecked(const std::string& text, const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse errors and number overflows
    throw Error(source, std::string("is not valid JSON: ") + e.what());
  }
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
  // nlohmann throws type, range and number-overflow errors from deep inside a document
  // (found by tests/fuzz): every one is a damaged file, never an internal error.
  try {
    return viewSpecFromJsonUnchecked(text, source);
  } catch (const json::exception& e) {
    throw Error(source, std::string("is not a valid view file: ") + e.what());
  }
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
void put(json& section, const char* key, const std::optional<T>& v) {
  if (v) section[key] = *v;
}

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

}  // namespace

std::string viewStateToJson(const ViewState& state) {
  json j = json::parse(viewSpecToJson(state.camera));
  const DisplayState& d = state.display;
  json display = json::object(), grasps = json::object(), selection = json::object();
  put(display, "color", d.color);
  put(display, "colormap", d.colormap);
  if (d.range) display["range"] = {d.range->min, d.range->max};
  put(display, "point_size", d.pointSize);
  put(display, "legend", d.legend);
  put(display, "hide_background", d.hideBackground);
  if (d.background)
    display["background"] = {d.background->x(), d.background->y(), d.background->z()};
  put(grasps, "nms", d.nms);
  put(grasps, "collision", d.collision);
  put(grasps, "show_collided", d.showCollided);
  put(grasps, "top", d.top);
  put(grasps, "per_object", d.perObject);
  put(grasps, "grasp_color", d.graspColor);
  put(grasps, "min_score", d.minScore);
  if (d.landscapeAt)
    selection["landscape_at"] = {d.landscapeAt->x(), d.landscapeAt->y(), d.landscapeAt->z()};
  put(selection, "grasp", d.inspectGrasp);
  if (state.frame)
    j["frame"] = {{"scene", state.frame->scene},
                  {"frame", state.frame->frame},
                  {"camera", state.frame->camera}};
  if (!display.empty()) j["display"] = display;
  if (!grasps.empty()) j["grasps"] = grasps;
  if (!selection.empty()) j["selection"] = selection;
  return j.dump(2) + "\n";
}

namespace {

Eigen::Vector3f vec3f(const json& a, const char* key, const std::string& source) {
  if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
    throw Error(source, std::string("view state '") + key + "' must hold 3 numbers");
  return Eigen::Vector3f(a[0].get<float>(), a[1].get<float>(), a[2].get<float>());
}

void readDisplaySection(const json& d, DisplayState& out, const std::string& source) {
  take(d, "color", out.color, source);
  take(d, "colormap", out.colormap, source);
  if (d.contains("range")) {
    const json& r = d["range"];
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
      throw Error(source, "view state 'range' must be [min, max]");
    out.range = ValueRange{r[0].get<float>(), r[1].get<float>()};
  }
  take(d, "point_size", out.pointSize, source);
  take(d, "legend", out.legend, source);
  take(d, "hide_background", out.hideBackground, source);
  if (d.contains("background")) out.background = vec3f(d["background"], "background", source);
}

void readGraspSection(const json& g, DisplayState& out, const std::string& source) {
  take(g, "nms", out.nms, source);
  take(g, "collision", out.collision, source);
  take(g, "show_collided", out.showCollided, source);
  take(g, "top", out.top, source);
  take(g, "per_object", out.perObject, source);
  take(g, "grasp_color", out.graspColor, source);
  if (out.graspColor && *out.graspColor != "score" && *out.graspColor != "friction")
    throw Error(source, "grasp_color must be score or friction, not '" + *out.graspColor + "'");
  take(g, "min_score", out.minScore, source);
}

void readSelectionSection(const json& sel, DisplayState& out, const std::string& source) {
  if (sel.contains("landscape_at"))
    out.landscapeAt = vec3f(sel["landscape_at"], "landscape_at", source);
  take(sel, "grasp", out.inspectGrasp, source);
}

}  // namespace

static ViewState viewStateFromJsonUnchecked(const std::string& text, const std::string& source) {
  ViewState s;
  s.camera = viewSpecFromJson(text, source);
  const json j = json::parse(text);
  for (const char* section : {"display", "grasps", "selection", "frame"})
    if (j.contains(section) && !j[section].is_object())
      throw Error(source, std::string("view state '") + section + "' must be an object");
  if (j.contains("display")) readDisplaySection(j["display"], s.display, source);
  if (j.contains("grasps")) readGraspSection(j["grasps"], s.display, source);
  if (j.contains("selection")) readSelectionSection(j["selection"], s.display, source);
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
  // nlohmann throws type, range and number-overflow errors from deep inside a document
  // (found by tests/fuzz): every one is a damaged file, never an internal error.
  try {
    return viewStateFromJsonUnchecked(text, source);
  } catch (const json::exception& e) {
    throw Error(source, std::string("is not a valid view file: ") + e.what());
  }
}

static DisplayState displayStateFromJsonUnchecked(const std::string& text,
                                                  const std::string& source) {
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {  // parse errors and number overflows
    throw Error(source, std::string("is not valid JSON: ") + e.what());
  }
  if (!j.is_object()) throw Error(source, "display settings must be a JSON object");
  static const std::vector<std::string> known = {
      "color",        "colormap", "range",      "point_size",    "legend", "hide_background",
      "background",   "nms",      "collision",  "show_collided", "top",    "min_score",
      "landscape_at", "grasp",    "per_object", "grasp_color"};
  for (const auto& [key, value] : j.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw Error(source, "unknown display setting '" + key + "'");
  DisplayState d;
  readDisplaySection(j, d, source);
  readGraspSection(j, d, source);
  readSelectionSection(j, d, source);
  return d;
}

DisplayState displayStateFromJson(const std::string& text, const std::string& source) {
  // nlohmann throws type, range and number-overflow errors from deep inside a document
  // (found by tests/fuzz): every one is a damaged file, never an internal error.
  try {
    return displayStateFromJsonUnchecked(text, source);
  } catch (const json::exception& e) {
    throw Error(source, std::string("is not a valid view file: ") + e.what());
  }
}

ViewState readViewState(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return viewStateFromJson(std::string(bytes.begin(), bytes.end()), path);
}

void writeViewState(const std::string& path, const ViewState& state) {
  writeFileAtomic(path, viewStateToJson(state));
}

}  // namespace graspscope::io
