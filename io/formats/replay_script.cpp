// graspscope: io/formats/replay_script.cpp
#include "io/formats/replay_script.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "engine/core/error.h"
#include "io/formats/atomic_file.h"
#include "io/formats/json_text.h"
#include "io/formats/view_spec_json.h"

namespace graspscope::io {
using nlohmann::json;

const std::vector<std::string>& keyNames() {
  static const std::vector<std::string> names = {"next_frame",
                                                 "previous_frame",
                                                 "reset_camera",
                                                 "sensor_view",
                                                 "toggle_ui",
                                                 "undo",
                                                 "redo",
                                                 "toggle_brush",
                                                 "clear_selection",
                                                 "brush_graspable",
                                                 "brush_not_graspable",
                                                 "brush_ignore",
                                                 "brush_erase",
                                                 "verdict_good",
                                                 "verdict_bad",
                                                 "quit",
                                                 "snap",
                                                 "delete_object",
                                                 "write_scene",
                                                 "next_object"};
  return names;
}

namespace {

struct Reader {
  std::string source;
  std::string where;

  [[noreturn]] void fail(const std::string& what) const {
    throw Error(source, where + ": " + what);
  }

  Eigen::Vector2d pixel(const json& a) const {
    if (!a.is_array() || a.size() != 2 || !a[0].is_number() || !a[1].is_number())
      fail("a pixel must be [u, v], got " + a.dump());
    const Eigen::Vector2d p(a[0].get<double>(), a[1].get<double>());
    if (!std::isfinite(p.x()) || !std::isfinite(p.y())) fail("a pixel must be finite");
    return p;
  }
  double number(const json& j, const char* key, double fallback) const {
    if (!j.contains(key)) return fallback;
    if (!j[key].is_number()) fail(std::string("'") + key + "' must be a number");
    return j[key].get<double>();
  }
  std::string text(const json& j, const char* key) const {
    if (!j.contains(key) || !j[key].is_string())
      fail(std::string("'") + key + "' must be a string");
    return j[key].get<std::string>();
  }
  MouseButton button(const json& j) const {
    if (!j.contains("button")) return MouseButton::Left;
    const std::string b = text(j, "button");
    if (b == "left") return MouseButton::Left;
    if (b == "right") return MouseButton::Right;
    if (b == "middle") return MouseButton::Middle;
    fail("button must be left, right or middle, got '" + b + "'");
  }
};

InputEvent mouse(InputEvent::Kind kind, const Eigen::Vector2d& at,
                 MouseButton b = MouseButton::Left) {
  InputEvent e;
  e.kind = kind;
  e.pixel = at;
  e.button = b;
  return e;
}

// A press and release without moving; a double click is two of them close in time.
void addClick(std::vector<InputEvent>& events, const Eigen::Vector2d& at, bool shift, double time) {
  for (auto kind : {InputEvent::Kind::Move, InputEvent::Kind::Press, InputEvent::Kind::Release}) {
    InputEvent e = mouse(kind, at);
    e.shift = shift;
    e.time = time;
    events.push_back(e);
  }
}

ReplayAction parseAction(const json& a, const Reader& r, double& clock) {
  if (!a.is_object() || a.size() != 1)
    r.fail("an action must be an object with one key, got " + a.dump());
  const std::string key = a.begin().key();
  const json& v = a.begin().value();
  ReplayAction out;
  out.where = r.where;
  using K = ReplayAction::Kind;
  clock += 1.0;  // actions are a second apart unless they are one gesture
  if (key == "click" || key == "double_click") {
    out.kind = K::Events;
    const bool shift = v.is_object() && v.contains("shift") && v["shift"].get<bool>();
    const Eigen::Vector2d at = r.pixel(v.is_object() ? v.value("at", json()) : v);
    addClick(out.events, at, shift, clock);
    if (key == "double_click") addClick(out.events, at, shift, clock + 0.1);
  } else if (key == "move") {
    out.kind = K::Events;
    out.events.push_back(mouse(InputEvent::Kind::Move, r.pixel(v)));
  } else if (key == "drag") {
    if (!v.is_object()) r.fail("drag needs {\"from\": [u, v], \"to\": [u, v]}");
    out.kind = K::Events;
    const Eigen::Vector2d from = r.pixel(v.value("from", json())),
                          to = r.pixel(v.value("to", json()));
    const MouseButton b = r.button(v);
    // Checked as a double first: casting 5.9e115 to int is undefined (fuzz_replay).
    const double stepsWanted = r.number(v, "steps", 8);
    if (!(stepsWanted >= 1 && stepsWanted <= 1000)) r.fail("drag steps must be in [1, 1000]");
    const int steps = static_cast<int>(stepsWanted);
    out.events.push_back(mouse(InputEvent::Kind::Move, from, b));
    out.events.push_back(mouse(InputEvent::Kind::Press, from, b));
    for (int i = 1; i <= steps; ++i)
      out.events.push_back(
          mouse(InputEvent::Kind::Move, from + (to - from) * (double(i) / steps), b));
    out.events.push_back(mouse(InputEvent::Kind::Release, to, b));
    // Held keys: a Shift+drag or Ctrl+drag (annotate-scene turns the object with them).
    const auto held = [&](const char* k) {
      if (!v.contains(k)) return false;
      if (!v[k].is_boolean()) r.fail(std::string("drag's \"") + k + "\" must be true or false");
      return v[k].get<bool>();
    };
    const bool shift = held("shift"), control = held("control");
    for (auto& e : out.events) {
      e.time = clock;
      e.shift = shift;
      e.control = control;
    }
  } else if (key == "scroll") {
    if (!v.is_object()) r.fail("scroll needs {\"at\": [u, v], \"steps\": s}");
    out.kind = K::Events;
    InputEvent e = mouse(InputEvent::Kind::Scroll, r.pixel(v.value("at", json())));
    e.scrollSteps = r.number(v, "steps", 1);
    out.events.push_back(mouse(InputEvent::Kind::Move, e.pixel));
    out.events.push_back(e);
  } else if (key == "key") {
    if (!v.is_string()) r.fail("key needs a name");
    const auto& names = keyNames();
    const auto it = std::find(names.begin(), names.end(), v.get<std::string>());
    if (it == names.end()) r.fail("unknown key '" + v.get<std::string>() + "'");
    InputEvent e;
    e.kind = InputEvent::Kind::Key;
    e.key = static_cast<ViewerKey>(static_cast<int>(it - names.begin()) +
                                   static_cast<int>(ViewerKey::NextFrame));
    out.kind = K::Events;
    out.events.push_back(e);
  } else if (key == "set") {
    out.kind = K::Set;
    out.display = displayStateFromJson(v.dump(), r.source + " " + r.where);
  } else if (key == "tool") {
    out.kind = K::Tool;
    const std::string name = v.is_string()   ? v.get<std::string>()
                             : v.is_object() ? r.text(v, "name")
                                             : "";
    if (name != "inspect" && name != "paint")
      r.fail("tool must be \"inspect\", \"paint\" or {\"name\": ...}");
    out.paint = name == "paint";
    if (v.is_object()) {
      const double radius = r.number(v, "radius", 0);
      if (!(radius >= 0 && radius <= 500)) r.fail("brush radius must be in [0, 500] pixels");
      out.radius = static_cast<float>(radius);
      if (v.contains("label")) {
        const std::string l = r.text(v, "label");
        const std::vector<std::pair<std::string, PointLabel>> labels = {
            {"graspable", PointLabel::Graspable},
            {"not_graspable", PointLabel::NotGraspable},
            {"ignore", PointLabel::Ignore},
            {"erase", PointLabel::Unlabelled}};
        bool found = false;
        for (const auto& [n, label] : labels)
          if (n == l) out.label = label, found = true;
        if (!found)
          r.fail("label must be graspable, not_graspable, ignore or erase, got '" + l + "'");
      }
    }
  } else if (key == "verdict") {
    if (!v.is_object())
      r.fail("verdict needs {\"verdict\": good|bad|unset, \"reason\": ..., \"note\": ...}");
    out.kind = K::Verdict;
    const auto verdict = parseGraspVerdict(r.text(v, "verdict"));
    if (!verdict) r.fail("verdict must be good, bad or unset");
    out.verdict = *verdict;
    if (v.contains("reason")) {
      const auto reason = parseBadReason(r.text(v, "reason"));
      if (!reason) r.fail("unknown reason '" + v["reason"].dump() + "'");
      out.reason = *reason;
    }
    if (v.contains("note")) out.text = r.text(v, "note");
  } else if (key == "choose_view" || key == "frame" || key == "wait") {
    if (!v.is_number_integer()) r.fail(key + " needs an integer");
    out.kind = key == "choose_view" ? K::ChooseView : key == "frame" ? K::Frame : K::Wait;
    const long long n = v.is_number_unsigned() && v.get<unsigned long long>() > 1000000000ull
                            ? 1000000001ll
                            : v.get<long long>();
    if (n < 0) r.fail(key + " must not be negative");
    if (n > 1000000000ll) r.fail(key + " must be at most 1000000000");
    out.number = static_cast<int>(n);
  } else if (key == "camera" || key == "save_view" || key == "screenshot" || key == "save_layout") {
    if (!v.is_string() || v.get<std::string>().empty()) r.fail(key + " needs a non-empty string");
    out.kind = key == "camera"       ? K::Camera
               : key == "save_view"  ? K::SaveView
               : key == "screenshot" ? K::Screenshot
                                     : K::SaveLayout;
    out.text = v.get<std::string>();
  } else if (key == "navigation") {
    out.kind = K::Navigation;
    const std::string n = v.is_string() ? v.get<std::string>() : "";
    if (n != "turntable" && n != "arcball") r.fail("navigation must be turntable or arcball");
    out.navigation = n == "arcball" ? NavigationStyle::Arcball : NavigationStyle::Turntable;
  } else if (key == "ui") {
    if (!v.is_boolean()) r.fail("ui needs true or false");
    out.kind = K::Ui;
    out.flag = v.get<bool>();
  } else if (key == "export_grasps" || key == "export_labels" || key == "undo" || key == "redo" ||
             key == "quit") {
    out.kind = key == "export_grasps"   ? K::ExportGrasps
               : key == "export_labels" ? K::ExportLabels
                                        : K::Events;
    if (key == "quit") out.kind = K::Quit;
    if (key == "undo" || key == "redo") {
      InputEvent e;
      e.kind = InputEvent::Kind::Key;
      e.key = key == "undo" ? ViewerKey::Undo : ViewerKey::Redo;
      out.events.push_back(e);
    }
  } else {
    r.fail("unknown action '" + key + "'");
  }
  return out;
}

}  // namespace

static std::vector<ReplayAction> parseReplayScriptUnchecked(const std::string& text,
                                                            const std::string& source) {
  const json j = parseJson(text, source);
  if (!j.is_object() || !j.contains("actions") || !j["actions"].is_array())
    throw Error(source, "a replay file is {\"version\": 1, \"actions\": [...]}");
  if (j.contains("version") && j["version"] != 1)
    throw Error(source, "unknown replay version " + j["version"].dump());
  std::vector<ReplayAction> actions;
  double clock = 0;
  for (std::size_t i = 0; i < j["actions"].size(); ++i) {
    Reader r{source, "action " + std::to_string(i)};
    actions.push_back(parseAction(j["actions"][i], r, clock));
  }
  return actions;
}

std::vector<ReplayAction> parseReplayScript(const std::string& text, const std::string& source) {
  return readJsonDocument(source, "replay script",
                          [&] { return parseReplayScriptUnchecked(text, source); });
}

std::vector<ReplayAction> readReplayScript(const std::string& path) {
  const auto bytes = readFileBytes(path);
  return parseReplayScript(std::string(bytes.begin(), bytes.end()), path);
}

}  // namespace graspscope::io
