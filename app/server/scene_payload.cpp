// graspscope: app/server/scene_payload.cpp
#include "app/server/scene_payload.h"

#include <cmath>
#include <cstring>
#include <type_traits>
#include <variant>

#include "engine/annotation/annotations.h"
#include "engine/color/colormap.h"
#include "io/formats/png_io.h"
#include "io/formats/view_spec_json.h"
#include "viewer/render/renderer.h"

namespace graspscope::app {
namespace {

template <class T>
void append(std::string& out, const T& value) {
  out.append(reinterpret_cast<const char*>(&value), sizeof value);
}

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t n = (std::uint32_t(bytes[i]) << 16) |
                            (i + 1 < bytes.size() ? std::uint32_t(bytes[i + 1]) << 8 : 0) |
                            (i + 2 < bytes.size() ? std::uint32_t(bytes[i + 2]) : 0);
    out += kAlphabet[(n >> 18) & 63];
    out += kAlphabet[(n >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(n >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[n & 63] : '=';
  }
  return out;
}

nlohmann::json colormapJson(ColormapId id) {
  const Colormap& map = colormap(id);
  std::vector<float> table;
  table.reserve(Colormap::kSize * 3);
  for (const Eigen::Vector3f& c : map.table())
    for (int k = 0; k < 3; ++k)
      table.push_back(c[k]);
  return {{"name", std::string(map.name())}, {"categorical", map.categorical()}, {"table", table}};
}

nlohmann::json vec3(const Eigen::Vector3f& v) {
  return {v.x(), v.y(), v.z()};
}

// The point draw's uniforms, chosen as Renderer::draw chooses them.
nlohmann::json pointStyleJson(const ResolvedPointStyle& resolved, bool hasColors) {
  const PointStyle& s = resolved.style;
  nlohmann::json j;
  int mode = 2;
  j["field"] = nullptr;
  j["zero_context"] = false;
  switch (s.source) {
    case ColorSource::Rgb:
      mode = 0;
      break;
    case ColorSource::Uniform:
      mode = 2;
      break;
    case ColorSource::Field:
      mode = resolved.field->categorical ? 3 : 1;
      j["field"] = resolved.field->name;
      j["zero_context"] = s.zeroAsContext && mode == 3 && hasColors;
      break;
  }
  j["mode"] = mode;
  j["colormap"] = colormapJson(s.colormap);
  j["range"] = {resolved.range.min, resolved.range.max};
  j["point_size"] = s.pointSize;
  j["round"] = true;
  j["uniform_color"] = {s.uniformColor.r / 255.f, s.uniformColor.g / 255.f,
                        s.uniformColor.b / 255.f};
  j["nan_color"] = {0.5f, 0.5f, 0.5f};
  j["muted"] = s.muted;
  return j;
}

nlohmann::json grippersJson(const Picture& p, const GripperSpec& gripper) {
  if (!p.grasps || p.shownGrasps.empty()) return nullptr;
  const DrawingGripper& drawn = p.drawnGripper ? *p.drawnGripper : gripper.drawing;
  const bool inspected = p.inspectedShown && *p.inspectedShown < p.shownGrasps.size();
  nlohmann::json j;
  j["count"] = p.shownGrasps.size();
  j["template"] = render::gripperTemplateVertices(drawn);
  j["instances"] = render::gripperInstanceData(p.shownGrasps, p.flagged,
                                               p.graspValues.empty() ? nullptr : &p.graspValues,
                                               inspected ? p.inspectedShown : std::nullopt);
  // What a click picks with: the window's gripper, not the one thickened for the picture.
  j["pick_template"] = render::gripperTemplateVertices(gripper.drawing);
  j["inspected"] = inspected ? nlohmann::json(*p.inspectedShown) : nlohmann::json(nullptr);
  j["inspected_template"] =
      inspected ? nlohmann::json(render::gripperTemplateVertices(render::inspectedGripper(drawn)))
                : nlohmann::json(nullptr);
  j["dim"] = inspected ? render::kInspectedGraspDim : 0.f;
  j["colormap"] = colormapJson(p.grasps->style.colormap);
  j["range"] = {p.grasps->range.min, p.grasps->range.max};
  j["flagged_color"] = vec3(p.grasps->style.flaggedColor);
  // The rows these instances draw, so a click on a gripper names the grasp the server knows.
  j["rows"] = p.selection.indices;
  return j;
}

// The overlay as Renderer::draw draws it: sprites (a landscape's discs, a grasp's contents) and
// one mesh in the style's colour (the best-view arrow).
nlohmann::json overlayJson(const Picture& p) {
  const ResolvedOverlayStyle* style = p.overlayStyle();
  const OverlayPoints* points = p.landscape       ? &p.landscape->discs
                                : p.graspContents ? &p.graspContents->points
                                                  : nullptr;
  if (!style || !points) return nullptr;
  std::vector<float> positions, values, triangles;
  const std::size_t n = std::min(points->positions.size(), points->values.size());
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k)
      positions.push_back(points->positions[i][k]);
    values.push_back(points->values[i]);
  }
  if (p.landscape) triangles = render::triangleList(p.landscape->arrow);
  return {{"positions", positions},
          {"values", values},
          {"colormap", colormapJson(style->colormap)},
          {"range", {style->range.min, style->range.max}},
          {"point_size", style->pointSize},
          {"mesh", triangles},
          {"mesh_color", vec3(style->meshColor)}};
}

nlohmann::json tableJson(const AngleDepthTable& t) {
  return {{"title", t.title},
          {"view", t.view},
          {"score", t.score},
          {"width", t.width},
          {"collision", t.collision},
          {"has_collision", t.hasCollision},
          {"score_is_friction", t.scoreIsFriction}};
}

nlohmann::json sphereJson(const LandscapeSphere& s) {
  std::vector<float> views;
  for (const Eigen::Vector3f& v : s.views)
    for (int k = 0; k < 3; ++k)
      views.push_back(v[k]);
  return {{"title", s.title}, {"views", views}, {"values", s.values}, {"best", s.best}};
}

}  // namespace

std::string encodeCloud(const PointCloud& cloud) {
  const std::size_t n = cloud.size();
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(INFINITY),
                  hi = Eigen::Vector3f::Constant(-INFINITY);
  for (const Eigen::Vector3f& p : cloud.positions)
    if (p.allFinite()) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  if (!lo.allFinite()) lo = hi = Eigen::Vector3f::Zero();
  Eigen::Vector3f step = (hi - lo) / 65534.f;
  for (int k = 0; k < 3; ++k)
    if (!(step[k] > 0)) step[k] = 1e-9f;
  std::string out;
  out.reserve(36 + n * (cloud.hasColors() ? 9 : 6));
  out.append("GSC1", 4);
  append(out, static_cast<std::uint32_t>(n));
  append(out, static_cast<std::uint32_t>(cloud.hasColors() ? 1 : 0));
  for (int k = 0; k < 3; ++k)
    append(out, lo[k]);
  for (int k = 0; k < 3; ++k)
    append(out, step[k]);
  for (const Eigen::Vector3f& p : cloud.positions)
    for (int k = 0; k < 3; ++k) {
      const std::uint16_t q = p.allFinite() ? static_cast<std::uint16_t>(std::lround(std::clamp(
                                                  (p[k] - lo[k]) / step[k], 0.f, 65534.f)))
                                            : std::uint16_t(65535);
      append(out, q);
    }
  if (cloud.hasColors())
    out.append(reinterpret_cast<const char*>(cloud.colors.data()), n * sizeof(Rgb8));
  return out;
}

std::string encodeField(const ScalarField& field) {
  std::string out;
  out.reserve(8 + field.values.size() * 4);
  out.append("GSF1", 4);
  append(out, static_cast<std::uint32_t>(field.values.size()));
  out.append(reinterpret_cast<const char*>(field.values.data()), field.values.size() * 4);
  return out;
}

nlohmann::json legendsJson(const ImageRgba8& image, const std::vector<PixelRect>& rects) {
  nlohmann::json out = nlohmann::json::array();
  for (const PixelRect& r : rects) {
    const int x0 = std::clamp(static_cast<int>(std::floor(r.x0)), 0, image.width),
              y0 = std::clamp(static_cast<int>(std::floor(r.y0)), 0, image.height),
              x1 = std::clamp(static_cast<int>(std::ceil(r.x1)), 0, image.width),
              y1 = std::clamp(static_cast<int>(std::ceil(r.y1)), 0, image.height);
    if (x1 <= x0 || y1 <= y0) continue;
    ImageRgba8 crop(x1 - x0, y1 - y0);
    for (int y = y0; y < y1; ++y)
      std::memcpy(crop.at(0, y - y0), image.at(x0, y), static_cast<std::size_t>(x1 - x0) * 4);
    out.push_back({{"x", x0},
                   {"y", y0},
                   {"width", x1 - x0},
                   {"height", y1 - y0},
                   {"png", "data:image/png;base64," + base64(io::encodePng(crop))}});
  }
  return out;
}

nlohmann::json viewStateObject(const ViewState& state) {
  return nlohmann::json::parse(io::viewStateToJson(state));
}

nlohmann::json flatDisplay(const ViewState& state) {
  const nlohmann::json full = viewStateObject(state);
  nlohmann::json flat = nlohmann::json::object();
  for (const char* section : {"display", "grasps", "selection"})
    if (full.contains(section))
      for (const auto& [key, value] : full[section].items())
        flat[key] = value;
  return flat;
}

nlohmann::json pictureJson(ViewerController& controller, const std::string& visibilityKey) {
  const Picture& p = controller.picture();
  const ViewerModel& m = controller.model();
  const SceneSession& session = controller.session();
  nlohmann::json j;
  j["generation"] = session.generation();
  j["points"] = session.cloud().size();
  j["view"] = nlohmann::json::parse(io::viewSpecToJson(controller.view()));
  j["background"] = vec3(p.style.background);
  j["point_style"] = pointStyleJson(p.points, session.cloud().hasColors());
  j["visibility"] = visibilityKey.empty() ? nlohmann::json(nullptr) : nlohmann::json(visibilityKey);
  j["grippers"] = grippersJson(p, controller.options().gripper);
  j["overlay"] = overlayJson(p);
  // What the tab asked for, automatic choices left automatic (the point size follows the view
  // as in the window); Save view resolves them, as the window's does.
  ViewState asked = controller.viewState();
  asked.display = DisplayState::savedFrom(m.settings);
  j["display"] = flatDisplay(asked);
  nlohmann::json fields = nlohmann::json::array();
  for (const FieldChoice& f : m.fields)
    fields.push_back(
        {{"name", f.name}, {"label", f.label}, {"available", f.available}, {"why", f.why}});
  j["model"] = {{"title", m.title},
                {"fields", fields},
                {"color", m.resolvedColor},
                {"range", {m.resolvedRange.min, m.resolvedRange.max}},
                {"grasps", m.grasps},
                {"grasps_after_nms", m.graspsAfterNms},
                {"grasps_after_collision", m.graspsAfterCollision},
                {"grasps_shown", p.shownGrasps.size()},
                {"grasps_notice", m.graspsNotice},
                {"status", m.status},
                {"dataset", m.dataset},
                {"scene", session.options().input.scene},
                {"frame", m.frame},
                {"frame_count", m.frameCount},
                {"camera", m.camera},
                {"cameras", m.cameras},
                {"has_verdicts", m.hasVerdicts}};
  const AnnotationSession* a = controller.annotations();
  j["annotations"] = {{"sidecar", m.annotation.sidecar}, {"revision", a ? a->revision() : 0},
                      {"good", m.annotation.good},       {"bad", m.annotation.bad},
                      {"saved", m.annotation.saved},     {"error", m.annotation.lastError}};
  nlohmann::json reasons = nlohmann::json::array();
  for (const BadReason r : allBadReasons())
    reasons.push_back({badReasonKey(r), badReasonName(r)});
  j["bad_reasons"] = reasons;
  const CameraController& c = controller.camera();
  j["world_up"] = {c.worldUp.x(), c.worldUp.y(), c.worldUp.z()};
  // The frame's own camera at this picture's size (the window's S), fitted as the opening.
  const auto& frame = session.input().frame;
  const ViewSpec now = controller.view();
  j["sensor_view"] = frame ? nlohmann::json::parse(io::viewSpecToJson(
                                 fitView(sensorView(frame->intrinsics), now.width, now.height)))
                           : nlohmann::json(nullptr);
  return j;
}

nlohmann::json settingsJson() {
  nlohmann::json rows = nlohmann::json::array();
  for (const DisplaySetting& d : displaySettings()) {
    const char* type = std::visit(
        [](auto member) -> const char* {
          using T = std::remove_reference_t<decltype(PictureSettings{}.*member)>;
          if constexpr (std::is_same_v<T, std::string>)
            return "text";
          else if constexpr (std::is_same_v<T, bool>)
            return "bool";
          else if constexpr (std::is_same_v<T, float>)
            return "number";
          else if constexpr (std::is_same_v<T, std::size_t>)
            return "count";
          else if constexpr (std::is_same_v<T, std::optional<double>>)
            return "optional number";
          else if constexpr (std::is_same_v<T, std::optional<std::size_t>>)
            return "optional count";
          else if constexpr (std::is_same_v<T, std::optional<ValueRange>>)
            return "range";
          else
            return "colour";
        },
        d.field);
    rows.push_back({{"key", d.key}, {"section", d.section}, {"type", type}, {"help", d.help}});
  }
  nlohmann::json colormaps = nlohmann::json::array();
  for (const std::string_view name : colormapNames())
    colormaps.push_back(std::string(name));
  nlohmann::json labels = nlohmann::json::array();
  for (int l = 0; l <= kMaxPointLabel; ++l)
    labels.push_back({l, pointLabelName(static_cast<PointLabel>(l))});
  return {{"settings", rows}, {"colormaps", colormaps}, {"point_labels", labels}};
}

nlohmann::json inspectionJson(const ViewerModel& m) {
  nlohmann::json j = nlohmann::json::object();
  j["colormap"] = colormapJson(ColormapId::Viridis)["table"];  // the landscapes' colours
  if (m.seed) {
    const SeedInspection& s = *m.seed;
    nlohmann::json seed = {{"point", s.point},
                           {"position", vec3(s.position)},
                           {"ground_truth_note", s.groundTruthNote},
                           {"predicted_note", s.predictedNote},
                           {"chosen_view", s.chosenView}};
    seed["ground_truth"] = s.groundTruth ? sphereJson(*s.groundTruth) : nlohmann::json(nullptr);
    seed["predicted"] = s.predicted ? sphereJson(*s.predicted) : nlohmann::json(nullptr);
    seed["ground_truth_table"] =
        s.groundTruthTable ? tableJson(*s.groundTruthTable) : nlohmann::json(nullptr);
    seed["predicted_table"] =
        s.predictedTable ? tableJson(*s.predictedTable) : nlohmann::json(nullptr);
    j["seed"] = seed;
  }
  if (m.grasp) {
    const GraspInspection& g = *m.grasp;
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& [what, verdict] : g.verdicts)
      rows.push_back({what, verdict});
    j["grasp"] = {
        {"row", g.index},
        {"score", g.grasp.score},
        {"width", g.grasp.width},
        {"depth", g.grasp.depth},
        {"center", {g.grasp.translation.x(), g.grasp.translation.y(), g.grasp.translation.z()}},
        {"verdicts", rows}};
    if (m.annotation.current)
      j["grasp"]["annotation"] = {{"verdict", graspVerdictKey(m.annotation.current->verdict)},
                                  {"reason", badReasonKey(m.annotation.current->reason)},
                                  {"note", m.annotation.current->note}};
  }
  return j;
}

}  // namespace graspscope::app
