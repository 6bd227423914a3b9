// graspscope: app/session/scene_annotation_script.cpp
#include "app/session/scene_annotation_script.h"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"

namespace graspscope::app {
namespace {

constexpr double kDegree = M_PI / 180.0;

std::vector<double> numbers(const nlohmann::json& v, std::size_t n, const std::string& what) {
  if (!v.is_array() || v.size() != n)
    throw Error(what + " needs " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const auto& x : v) {
    if (!x.is_number() || !std::isfinite(x.get<double>()))
      throw Error(what + " holds something that is not a finite number");
    out.push_back(x.get<double>());
  }
  return out;
}

Eigen::Matrix4d matrix(const nlohmann::json& v, const std::string& what) {
  const auto n = numbers(v, 16, what);
  Eigen::Matrix4d m;
  for (int i = 0; i < 16; ++i)
    m(i / 4, i % 4) = n[static_cast<std::size_t>(i)];
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>();
  // Poses copied from files with a few digits (an XML quaternion) are nearly orthonormal: they
  // are taken as the nearest rotation; anything further off is refused.
  if ((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-3 ||
      r.determinant() < 0 || (m.row(3) - Eigen::RowVector4d(0, 0, 0, 1)).cwiseAbs().maxCoeff() > 0)
    throw Error(what + " is not a rigid transform (row by row, last row 0 0 0 1)");
  m.topLeftCorner<3, 3>() = Eigen::Quaterniond(r).normalized().toRotationMatrix();
  return m;
}

int wholeNumber(const nlohmann::json& v, const std::string& what) {
  if (!v.is_number_integer() || v.get<long long>() < 0 || v.get<long long>() > 1000000)
    throw Error(what + " needs a whole number >= 0");
  return static_cast<int>(v.get<long long>());
}

const char* kKeys[] = {"add",   "select",       "slide",  "turn", "move", "set_pose",   "snap",
                       "frame", "refine_frame", "remove", "undo", "redo", "write_scene"};

std::string keyOf(const nlohmann::json& a) {
  if (!a.is_object() || a.size() != 1) throw Error("an action is an object with one key");
  const std::string key = a.begin().key();
  for (const char* k : kKeys)
    if (key == k) return key;
  std::string known;
  for (const char* k : kKeys)
    known += std::string(known.empty() ? "" : ", ") + k;
  throw Error("unknown action \"" + key + "\" (known: " + known + ")");
}

// Checks (run = nullptr) or runs an action: one code path, so the check cannot drift.
std::string act(SceneAnnotation* s, const nlohmann::json& a) {
  const std::string key = keyOf(a);
  const nlohmann::json& v = a.begin().value();
  char buf[256];
  if (key == "add") {
    if (!v.is_object() || !v.contains("model"))
      throw Error("add needs {\"model\": id, \"pixel\": [u, v]} or a \"pose\"");
    const int model = wholeNumber(v.at("model"), "add's model");
    if (v.contains("pixel") == v.contains("pose"))
      throw Error("add needs either \"pixel\" [u, v] or \"pose\" [16 numbers]");
    if (v.contains("pixel")) {
      const auto uv = numbers(v.at("pixel"), 2, "add's pixel");
      if (!s) return {};
      const std::size_t i = s->add(model, uv[0], uv[1]);
      std::snprintf(buf, sizeof buf, "add: model %03d dropped at (%.0f, %.0f), object %zu", model,
                    uv[0], uv[1], i);
      return buf;
    }
    const Eigen::Matrix4d m = matrix(v.at("pose"), "add's pose");
    if (!s) return {};
    std::snprintf(buf, sizeof buf, "add: model %03d posed, object %zu", model, s->addAt(model, m));
    return buf;
  }
  if (key == "select") {
    const int i = wholeNumber(v, "select");
    if (!s) return {};
    s->select(static_cast<std::size_t>(i));
    return "select: object " + std::to_string(i);
  }
  if (key == "slide") {
    const auto d = numbers(v, 2, "slide");
    if (!s) return {};
    s->slide(d[0], d[1]);
    return "slide";
  }
  if (key == "turn") {
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw Error("turn needs degrees");
    if (!s) return {};
    s->turn(v.get<double>() * kDegree);
    return "turn";
  }
  if (key == "move") {
    if (!v.is_object())
      throw Error("move needs {\"rotation_deg\": [x, y, z], \"shift\": [x, y, z]}");
    const auto r = v.contains("rotation_deg")
                       ? numbers(v.at("rotation_deg"), 3, "move's rotation_deg")
                       : std::vector<double>(3, 0.0);
    const auto t = v.contains("shift") ? numbers(v.at("shift"), 3, "move's shift")
                                       : std::vector<double>(3, 0.0);
    if (!s) return {};
    s->move(Eigen::Vector3d(r[0], r[1], r[2]) * kDegree, Eigen::Vector3d(t[0], t[1], t[2]));
    return "move";
  }
  if (key == "set_pose") {
    const Eigen::Matrix4d m = matrix(v, "set_pose");
    if (!s) return {};
    s->setPose(m);
    return "set_pose";
  }
  if (key == "frame") {
    const int f = wholeNumber(v, "frame");
    if (!s) return {};
    s->setFrame(f);
    return "frame " + std::to_string(f);
  }
  if (key == "refine_frame") {
    if (!v.is_boolean()) throw Error("refine_frame needs true or false");
    if (!s) return {};
    s->setRefineFrame(v.get<bool>());
    return std::string("refine_frame ") + (v.get<bool>() ? "on" : "off");
  }
  if (key == "write_scene") {
    bool collision = true;
    if (v.is_object()) {
      if (v.contains("collision_labels")) {
        if (!v.at("collision_labels").is_boolean())
          throw Error("write_scene's collision_labels needs true or false");
        collision = v.at("collision_labels").get<bool>();
      }
    } else if (!v.is_boolean() || !v.get<bool>()) {
      throw Error("write_scene needs true or {\"collision_labels\": false}");
    }
    if (!s) return {};
    const io::SceneWriteSummary w = s->writeScene(collision);
    std::snprintf(buf, sizeof buf, "write_scene: %d frame(s), %zu objects; images %.2f s, ",
                  w.frames, w.objects, w.imageSeconds);
    std::string line = buf;
    std::snprintf(buf, sizeof buf, "collision labels %.2f s", w.collisionSeconds);
    line += w.collisionLabels ? buf : "collision labels skipped";
    line += "; " + std::to_string(w.issues.size()) + " pose(s) flagged";
    for (const auto& issue : w.issues)
      line += "\n  object " + std::to_string(issue.object) + ": " + issue.what;
    return line;
  }
  // snap, remove, undo, redo: true only.
  if (!v.is_boolean() || !v.get<bool>()) throw Error(key + " needs true");
  if (!s) return {};
  if (key == "snap") {
    const auto t0 = std::chrono::steady_clock::now();
    const IcpResult r = s->snap();
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::snprintf(buf, sizeof buf,
                  "snap: object %zu, fitness %.3f, RMSE %.2f mm, %d iterations, %.0f ms",
                  *s->selected(), r.fitness, r.rmse * 1000, r.iterations, ms);
    return buf;
  }
  if (key == "remove") {
    s->removeSelected();
    return "remove";
  }
  if (key == "undo") return s->undo() ? "undo" : "undo: nothing to undo";
  return s->redo() ? "redo" : "redo: nothing to redo";
}

}  // namespace

bool isSceneAction(const nlohmann::json& a) {
  if (!a.is_object() || a.size() != 1) return false;
  for (const char* k : kKeys)
    if (a.begin().key() == k) return true;
  return false;
}

void checkSceneAction(const nlohmann::json& action, const std::string& source, std::size_t index) {
  try {
    act(nullptr, action);
  } catch (const Error& e) {
    throw Error(source, "action " + std::to_string(index) + ": " + e.what());
  }
}

std::string runSceneAction(SceneAnnotation& annotation, const nlohmann::json& action) {
  return act(&annotation, action);
}

std::vector<nlohmann::json> readSceneScript(const std::string& path) {
  const nlohmann::json j = io::readJsonFile(path);
  if (!j.is_object() || !j.contains("actions") || !j.at("actions").is_array())
    throw Error(path, "is not an annotation script ({\"version\": 1, \"actions\": [...]})");
  std::vector<nlohmann::json> actions(j.at("actions").begin(), j.at("actions").end());
  for (std::size_t i = 0; i < actions.size(); ++i)
    checkSceneAction(actions[i], path, i);
  return actions;
}

}  // namespace graspscope::app
