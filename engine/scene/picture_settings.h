// graspscope: engine/scene/picture_settings.h — every choice behind a picture as plain values,
// and the one table of its display settings. A display setting is declared here once: its field
// in PictureSettings and its row in displaySettings(). The row alone gives it a view-state JSON
// key (io/formats/view_spec_json), a CLI flag (app/cli) and a Python keyword (python/); its use
// is the one other place that changes.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <set>
#include <string>
#include <variant>
#include <vector>

#include "engine/color/colormap.h"
#include "engine/grasp/model_free_collision.h"

namespace graspscope {

/// What a picture shows and how.
struct PictureSettings {
  std::string color = "auto";  ///< "auto", "rgb" or a field
  std::string colormap = "viridis";
  std::optional<ValueRange> range;
  float pointSize = 0.f;  ///< 0 = automatic
  bool legend = true;
  bool hideBackground = false;
  std::optional<Eigen::Vector3f> background;
  // Grasps.
  bool nms = false, collision = false, showCollided = false;
  std::size_t top = 50;
  std::size_t perObject = 0;  ///< at most this many grasps per object (0: no cap)
  std::optional<double> minScore;
  std::string graspColormap = "graspnet";
  std::optional<ValueRange> graspRange;  ///< unset: the shown scores' range
  /// "score", "friction" (ground truth's mu = 1.1 - score, lower is better), "verdict"
  /// (needs evaluation verdicts) or "transition" (what happened between two runs: --compare).
  std::string graspColor = "score";
  std::string verdictFilter;  ///< VerdictFilter name; empty: "evaluated" with verdicts
  /// With --compare: which run's grasps are drawn, "both", "a" or "b".
  std::string compareRun = "both";

  // Not display settings: the collision model's parameters, shared with `collide` and `detect`.
  double collisionVoxel = 0.01;
  CollisionOptions collisionOptions;
  // Selection.
  std::optional<Eigen::Vector3f> landscapeAt;
  float landscapeRadius = 0.03f;
  std::optional<std::size_t> inspectGrasp;

  friend bool operator==(const PictureSettings&, const PictureSettings&) = default;
};

/// A field of PictureSettings, by member pointer (one alternative per field type).
using DisplayField =
    std::variant<std::string PictureSettings::*, bool PictureSettings::*, float PictureSettings::*,
                 std::size_t PictureSettings::*, std::optional<double> PictureSettings::*,
                 std::optional<std::size_t> PictureSettings::*,
                 std::optional<ValueRange> PictureSettings::*,
                 std::optional<Eigen::Vector3f> PictureSettings::*>;

/// One display setting: how every caller names it and what a valid value is.
struct DisplaySetting {
  const char* key;      ///< view JSON key and Python keyword; the CLI flag is --key, '-' for '_'
  const char* section;  ///< the view JSON object that holds it: display, grasps or selection
  DisplayField field;
  const char* help;  ///< one line, without caller-specific spelling
  /// What is wrong with the value (e.g. "must be in (0, 256]"), or empty; nullptr: anything.
  std::string (*problem)(const PictureSettings&) = nullptr;
  /// Whether a saved view keeps the value; nullptr: always (optional fields: when set).
  bool (*kept)(const PictureSettings&) = nullptr;
  bool option = true;      ///< a CLI flag and Python keyword (false: view states only)
  bool negatable = false;  ///< a bool that the CLI also takes as --no-key
};

/// "" for a colormap name, else what is wrong (the choices listed).
inline std::string unknownColormap(const std::string& name) {
  if (colormapFromName(name)) return "";
  std::string names;
  for (auto n : colormapNames())
    names += (names.empty() ? "" : ", ") + std::string(n);
  return "names an unknown colormap '" + name + "' (choices: " + names + ")";
}

/// Every display setting, in the order help and view JSON list them (the table: a new setting
/// is a field above and a row here).
inline const std::vector<DisplaySetting>& displaySettings() {
  using S = PictureSettings;
  static const std::vector<DisplaySetting> rows = {
      {"color", "display", &S::color,
       "rgb, depth, height, label, graspness (ground truth), graspness_pred, objectness, error "
       "(pred - GT), annotation (painted labels) or any field of the input (auto: rgb when the "
       "input has colours, else height)"},
      {"colormap", "display", &S::colormap,
       "viridis, turbo, graspnet (s,0,1-s), coolwarm, gray, categorical (default: viridis; "
       "coolwarm, centred at 0, for the colour error)",
       [](const S& s) { return unknownColormap(s.colormap); }},
      {"range", "display", &S::range,
       "Fixed colormap range MIN:MAX (default: the field's min:max)"},
      {"point_size", "display", &S::pointSize,
       "Point sprite diameter in pixels (default: 1 per depth pixel in sensor view, else from "
       "the point density)",
       [](const S& s) -> std::string {
         return s.pointSize > 0 && s.pointSize <= 256
                    ? ""
                    : "must be a diameter in pixels in (0, 256], not " +
                          std::to_string(s.pointSize);
       },
       [](const S& s) { return s.pointSize > 0; }},
      {"legend", "display", &S::legend, "Draw the colour legend"},
      {"hide_background", "display", &S::hideBackground,
       "Hide background points (label 0, or objectness < 0.5)"},
      {"background", "display", &S::background,
       "Background colour R,G,B (0-255), white, black or #rrggbb"},
      {"nms", "grasps", &S::nms,
       "Apply grasp NMS first (0.03 m, 30 degrees, graspnetAPI semantics); the default unless "
       "verdicts are given (the evaluator's own NMS decided those)",
       nullptr, nullptr, true, true},
      {"collision", "grasps", &S::collision,
       "Drop grasps that collide with the scene (model-free detector of graspnet-baseline)"},
      {"show_collided", "grasps", &S::showCollided,
       "With the collision filter: draw collided grasps in a distinct colour instead"},
      {"top", "grasps", &S::top,
       "Draw the K best grasps after NMS and the collision filter "
       "(0 = all)"},
      {"per_object", "grasps", &S::perObject,
       "At most K grasps per object (after NMS, by score; GraspNet's evaluator keeps 10), so "
       "the top-K spread over the objects; 0 = no cap",
       nullptr, [](const S& s) { return s.perObject > 0; }},
      {"min_score", "grasps", &S::minScore, "Drop grasps scoring below this"},
      {"grasp_colormap", "grasps", &S::graspColormap,
       "Colormap of grasp scores (default graspnet: red good, blue bad)",
       [](const S& s) { return unknownColormap(s.graspColormap); },
       [](const S& s) { return s.graspColormap != "graspnet"; }},
      {"grasp_range", "grasps", &S::graspRange,
       "Score range MIN:MAX of the grasp colormap, e.g. 0:1 like graspnetAPI's figures "
       "(default auto: the shown grasps' min to max)"},
      {"grasp_color", "grasps", &S::graspColor,
       "score (through the grasp colormap), friction (ground truth: mu = 1.1 - score, the "
       "smallest friction that closes the grasp; lower is better), verdict (default with "
       "verdicts) or transition (with --compare: kept, fixed, broken, failing, only in A or B; "
       "its default)",
       [](const S& s) -> std::string {
         return s.graspColor == "score" || s.graspColor == "friction" ||
                        s.graspColor == "verdict" || s.graspColor == "transition"
                    ? ""
                    : "must be score, friction, verdict or transition, not '" + s.graspColor + "'";
       },
       // Verdict colours need the verdicts file, which a view state does not name.
       [](const S& s) { return s.graspColor == "friction"; }},
      {"verdict_filter", "grasps", &S::verdictFilter,
       "With verdicts, show only: evaluated (default: the frame's top-50), all, success, "
       "failed, collision, empty, no-contact, no-force-closure, removed, nms, object-cap, "
       "top-k, width-clipped",
       // Not kept either: a view state does not name its verdicts file.
       nullptr, [](const S&) { return false; }},
      {"compare_run", "grasps", &S::compareRun,
       "With --compare: draw run A's grasps, run B's or both (a, b, both)",
       [](const S& s) -> std::string {
         return s.compareRun == "both" || s.compareRun == "a" || s.compareRun == "b"
                    ? ""
                    : "must be a, b or both, not '" + s.compareRun + "'";
       },
       // Not kept: a view state does not name the compared dump.
       [](const S&) { return false; }},
      {"landscape_at", "selection", &S::landscapeAt,
       "The point whose view landscape is drawn (camera frame, m)", nullptr, nullptr, false},
      {"grasp", "selection", &S::inspectGrasp,
       "The grasp (row of the input grasps) whose gripper contents are drawn", nullptr, nullptr,
       false},
  };
  return rows;
}
/// The row called `key`, or nullptr.
const DisplaySetting* displaySetting(const std::string& key);
/// The row of `field`, or nullptr for a field that is not a display setting.
const DisplaySetting* displaySettingOf(const DisplayField& field);

namespace detail {
template <class T>
inline constexpr bool isOptional = false;
template <class U>
inline constexpr bool isOptional<std::optional<U>> = true;
}  // namespace detail

/// Some display settings, by key: a view state's or a caller's choices. Fields not named in
/// `keys` mean nothing; applying the state leaves them as they were.
class DisplayState {
 public:
  /// The value of `field` if it is set. Optional fields come back as themselves.
  template <class T>
  auto get(T PictureSettings::*field) const {
    if constexpr (detail::isOptional<T>) {
      return has(field) ? values_.*field : T{};
    } else {
      return has(field) ? std::optional<T>(values_.*field) : std::nullopt;
    }
  }
  template <class T, class V>
  void set(T PictureSettings::*field, V&& value) {
    values_.*field = T(std::forward<V>(value));
    keys_.insert(keyOf(field));
  }
  /// Copies `key`'s field from `from`.
  void setFrom(const DisplaySetting& row, const PictureSettings& from);
  template <class T>
  bool has(T PictureSettings::*field) const {
    return keys_.count(keyOf(field)) > 0;
  }
  bool has(const std::string& key) const { return keys_.count(key) > 0; }
  bool empty() const { return keys_.empty(); }
  const std::set<std::string>& keys() const { return keys_; }
  /// The values; only the fields of keys() are meaningful.
  const PictureSettings& values() const { return values_; }

  /// The settings a view state keeps of `s` (each row's kept()).
  static DisplayState savedFrom(const PictureSettings& s);
  /// Writes every set field into `s`.
  void applyTo(PictureSettings& s) const;

  friend bool operator==(const DisplayState& a, const DisplayState& b);

 private:
  static std::string keyOf(const DisplayField& field);

  PictureSettings values_;
  std::set<std::string> keys_;
};

/// True for colourings that are signed differences ("error" = predicted − ground-truth
/// graspness): they are drawn with a diverging map centred at 0 over a symmetric range.
bool isSignedDifference(const std::string& color);

/// The colormap a colouring opens with when none was chosen: "coolwarm" (diverging, blue below
/// 0, grey at 0, red above) for signed differences, "viridis" otherwise.
std::string defaultColormapFor(const std::string& color);

}  // namespace graspscope
