// graspscope: app/server/viewer_api.cpp
#include "app/server/viewer_api.h"

#include <cmath>
#include <cstdio>

#include "app/server/scene_payload.h"
#include "engine/annotation/annotations.h"
#include "engine/core/error.h"
#include "io/formats/view_spec_json.h"

namespace graspscope::app {
namespace {

ApiReply jsonReply(int status, const nlohmann::json& j, bool close = false) {
  return {status, "application/json", std::make_shared<const std::string>(j.dump()), close};
}

ApiReply errorReply(int status, const std::string& message, bool close = false) {
  return jsonReply(status, {{"error", message}}, close);
}

std::string keyOf(const std::vector<std::uint8_t>& bytes) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a
  for (const std::uint8_t b : bytes)
    h = (h ^ b) * 1099511628211ull;
  char text[40];
  std::snprintf(text, sizeof text, "%016llx-%zu", static_cast<unsigned long long>(h), bytes.size());
  return text;
}

nlohmann::json legendJson(const std::optional<LegendSpec>& l) {
  if (!l) return nullptr;
  nlohmann::json swatches = nlohmann::json::array();
  for (const auto& [name, colour] : l->swatches)
    swatches.push_back({name, colour.x(), colour.y(), colour.z()});
  return {l->title,         static_cast<int>(l->colormap),
          l->range.min,     l->range.max,
          l->categories,    l->clippedLow,
          l->clippedHigh,   swatches,
          l->categoryNames, l->muted,
          l->unit};
}

// Everything a picture's legends depend on: their specs, whether grasps are drawn, the
// picture's size and layout. Equal keys draw equal legends.
std::string legendsKey(const Picture& p, const ViewSpec& view) {
  const ResolvedOverlayStyle* overlay = p.overlayStyle();
  const bool grasps = p.grasps && !p.shownGrasps.empty();
  const auto& area = p.style.legendArea;
  return nlohmann::json{view.width,
                        view.height,
                        p.style.legend,
                        static_cast<int>(p.style.legendPlacement),
                        p.style.legendTextScale,
                        area ? nlohmann::json{area->x0, area->y0, area->x1, area->y1} : nullptr,
                        legendJson(p.points.legend),
                        grasps ? legendJson(p.grasps->legend) : nullptr,
                        overlay ? legendJson(overlay->legend) : nullptr}
      .dump();
}

// A grasp's annotation as the page shows it (inspectionJson's "annotation"), or null.
nlohmann::json graspAnnotationJson(const AnnotationDocument& doc, std::size_t row) {
  const auto it = doc.grasps.find(row);
  if (it == doc.grasps.end() || it->second.verdict == GraspVerdict::Unset) return nullptr;
  return {{"verdict", graspVerdictKey(it->second.verdict)},
          {"reason", badReasonKey(it->second.reason)},
          {"note", it->second.note}};
}

// Raised for a request the server understood but must refuse with another status than 400.
struct Refusal {
  int status;
  nlohmann::json body;
};

}  // namespace

void applyTabState(ViewerContext& c, const nlohmann::json& state) {
  ViewerController& controller = c.controller;
  SceneSession& session = controller.session();
  if (state.contains("frame") && !state["frame"].is_null()) {
    const nlohmann::json& f = state["frame"];
    if (!f.is_object()) throw Error("\"frame\" must be an object {frame, camera}");
    const int frame = f.value("frame", session.frame());
    const std::string camera = f.value("camera", session.camera());
    if (frame != session.frame() || camera != session.camera()) {
      controller.model().requests.frame = frame;
      controller.model().requests.camera = camera;
      controller.update();
      if (session.frame() != frame || session.camera() != camera)
        throw Error("frame " + std::to_string(frame) + " (" + camera +
                    "): " + controller.model().status);
    }
  }
  PictureSettings settings = c.options.settings;
  if (state.contains("display") && !state["display"].is_null()) {
    if (!state["display"].is_object()) throw Error("\"display\" must be an object of settings");
    io::displayStateFromJson(state["display"].dump(), "the page's display settings")
        .applyTo(settings);
  }
  controller.model().settings = settings;
  if ((!state.contains("view") || state["view"].is_null()) && state.contains("size")) {
    // A page without a camera yet: the opening view at the page's picture size.
    const nlohmann::json& size = state["size"];
    if (!size.is_array() || size.size() != 2) throw Error("\"size\" must be [width, height]");
    const int w = size[0].get<int>(), h = size[1].get<int>();
    if (w < 16 || h < 16 || w > 8192 || h > 8192)
      throw Error("\"size\": width and height must be between 16 and 8192 pixels");
    // Fitted, not stretched: a sensor view keeps its pixels square in a page of any shape.
    controller.setView(fitView(controller.view(), w, h));
  }
  if (state.contains("view") && !state["view"].is_null()) {
    const ViewSpec v = io::viewSpecFromJson(state["view"].dump(), "the page's camera");
    if (v.width < 16 || v.height < 16 || v.width > 8192 || v.height > 8192)
      throw Error("the page's camera: width and height must be between 16 and 8192 pixels");
    if (!v.eye.allFinite() || !v.target.allFinite() || !v.up.allFinite() || !(v.zNear > 0) ||
        !(v.zFar > v.zNear))
      throw Error("the page's camera: eye, target and up must be finite, 0 < near < far");
    controller.setView(v);
  }
}

ViewerApi::ViewerApi(ViewerOptions options) : service_(std::move(options)) {}

nlohmann::json ViewerApi::pictureOf(ViewerContext& c) {
  ViewerController& controller = c.controller;
  const Picture& p = controller.picture();
  std::string key;
  if (!p.visibility.empty()) {
    key = keyOf(p.visibility);
    std::lock_guard lock(cacheMutex_);
    if (!visibility_.count(key)) {
      if (visibility_.size() >= 8) visibility_.erase(visibility_.begin());
      visibility_[key] =
          std::make_shared<const std::string>(p.visibility.begin(), p.visibility.end());
    }
  }
  const std::uint64_t generation = controller.session().generation();
  {
    std::lock_guard lock(cacheMutex_);
    if (generation != cachedGeneration_) {
      cachedGeneration_ = generation;
      cloud_ = std::make_shared<const std::string>(encodeCloud(controller.session().cloud()));
      fields_.clear();
    }
    if (const ScalarField* f = p.points.field; f && !fields_.count(f->name))
      fields_[f->name] = std::make_shared<const std::string>(encodeField(*f));
  }
  nlohmann::json j = pictureJson(controller, key);
  // The legends, drawn by the one renderer over the background alone, as render draws them;
  // a camera move changes none of them, so they are drawn again only when what they show does.
  const ViewSpec view = controller.view();
  const std::string legendKey = legendsKey(p, view);
  if (legendKey != legendsKey_) {
    uploadPicture(c.renderer, p, c.options.gripper);
    const ImageRgba8 legends = c.renderer.renderLegends(
        &p.points, p.style, view, p.grasps ? &*p.grasps : nullptr, p.overlayStyle());
    legends_ = legendsJson(legends, c.renderer.legendRects());
    legendsKey_ = legendKey;
  }
  j["legends"] = legends_;
  return j;
}

ApiReply ViewerApi::withState(
    const std::string& body,
    const std::function<nlohmann::json(ViewerContext&, const nlohmann::json&)>& job) {
  nlohmann::json request;
  try {
    request = nlohmann::json::parse(body.empty() ? std::string("{}") : body);
  } catch (const nlohmann::json::exception& e) {
    return errorReply(400, std::string("the request body is not JSON: ") + e.what(), true);
  }
  if (!request.is_object()) return errorReply(400, "the request body must be a JSON object", true);
  nlohmann::json answer;
  try {
    service_.run([&](ViewerContext& c) {
      applyTabState(c, request);
      answer = job(c, request);
    });
  } catch (const Refusal& r) {
    return jsonReply(r.status, r.body);
  } catch (const Error& e) {
    return errorReply(400, e.what());
  } catch (const nlohmann::json::exception& e) {
    return errorReply(400, std::string("a request value has the wrong type: ") + e.what(), true);
  }
  return jsonReply(200, answer);
}

ApiReply ViewerApi::picture(const std::string& body) {
  return withState(body, [&](ViewerContext& c, const nlohmann::json&) {
    c.controller.update();
    return pictureOf(c);
  });
}

ApiReply ViewerApi::inspect(const std::string& body) {
  return withState(body, [&](ViewerContext& c, const nlohmann::json& r) {
    ViewerModel& model = c.controller.model();
    ViewerRequests& asks = model.requests;
    model.status.clear();
    if (r.contains("point") || r.contains("grasp")) {
      // A new inspection: what another request inspected must not answer for a failed one.
      model.seed.reset();
      model.grasp.reset();
    }
    if (r.contains("point")) asks.inspectPoint = r["point"].get<std::size_t>();
    if (r.contains("grasp")) asks.inspectGrasp = r["grasp"].get<std::size_t>();
    if (r.contains("choose_view")) {
      if (!model.seed) throw Error("choose_view needs an inspected point (inspect one first)");
      asks.chooseView = r["choose_view"].get<int>();
    }
    c.controller.update();
    if (!c.controller.model().status.empty() && !c.controller.model().seed &&
        !c.controller.model().grasp)
      throw Error(c.controller.model().status);
    nlohmann::json j = inspectionJson(c.controller.model());
    if (model.seed) {
      // The point's own values, as the window's hover shows them: every field of the cloud.
      nlohmann::json fields = nlohmann::json::object();
      const PointCloud& cloud = c.controller.session().cloud();
      for (const ScalarField& f : cloud.fields())
        if (model.seed->point < f.values.size()) {
          const float v = f.values[model.seed->point];
          fields[f.name] = std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
        }
      j["seed"]["fields"] = fields;
    }
    j["picture"] = pictureOf(c);
    return j;
  });
}

ApiReply ViewerApi::annotate(const std::string& body) {
  return withState(body, [&](ViewerContext& c, const nlohmann::json& r) {
    ViewerController& controller = c.controller;
    const AnnotationSession* session = controller.annotations();
    if (!session) throw Error("this input has nowhere to keep annotations (no sidecar)");
    const std::uint64_t seen = r.at("revision").get<std::uint64_t>();
    if (r.contains("grasp")) {
      // A grasp's verdict conflicts only with another verdict on the same grasp: two tabs
      // judging different grasps of one frame both go through.
      if (!r.contains("seen"))
        throw Error(
            "annotate: \"seen\" must say this grasp's annotation as the page knows it "
            "(null for none)");
      const nlohmann::json now =
          graspAnnotationJson(session->document(), r.at("grasp").get<std::size_t>());
      if (now != r["seen"])
        throw Refusal{
            409,
            {{"error", "grasp " + r["grasp"].dump() +
                           " was annotated in another tab or window since this page read it: "
                           "nothing was written; its annotation is shown as it is now"},
             {"annotation", now},
             {"revision", session->revision()}}};
    } else if (session->revision() != seen) {
      // Strokes, undo and redo act on the frame as a whole: any change since is a conflict.
      throw Refusal{409,
                    {{"error",
                      "the annotations of this frame changed in another tab or window since this "
                      "page read them: nothing was written; they are shown as they are now"},
                     {"revision", session->revision()}}};
    }
    ViewerRequests& asks = controller.model().requests;
    controller.model().status.clear();
    if (r.contains("undo") || r.contains("redo")) {
      asks.undo = r.value("undo", false);
      asks.redo = r.value("redo", false);
    } else if (r.contains("paint")) {
      const nlohmann::json& p = r["paint"];
      BrushStroke stroke;
      const int label = p.at("label").get<int>();
      if (label < 0 || label > kMaxPointLabel)
        throw Error("paint: label must be 0 (unlabelled) to " + std::to_string(kMaxPointLabel));
      stroke.label = static_cast<PointLabel>(label);
      stroke.radius = p.value("radius", 12.f);
      if (!(stroke.radius >= 1 && stroke.radius <= 200))
        throw Error("paint: radius must be between 1 and 200 pixels");
      const nlohmann::json& pixels = p.at("pixels");
      if (!pixels.is_array() || pixels.empty() || pixels.size() > 10000)
        throw Error("paint: pixels must be a list of 1 to 10000 [x, y]");
      for (const nlohmann::json& xy : pixels) {
        const Eigen::Vector2d px(xy.at(0).get<double>(), xy.at(1).get<double>());
        if (!px.allFinite()) throw Error("paint: pixels must be finite");
        stroke.pixels.push_back(px);
      }
      asks.paintStroke = std::move(stroke);
    } else {
      const std::string verdictKey = r.at("verdict").get<std::string>();
      const auto verdict = parseGraspVerdict(verdictKey);
      if (!verdict) throw Error("verdict must be good, bad or unset, not \"" + verdictKey + "\"");
      BadReason reason = BadReason::None;
      if (r.contains("reason") && !r["reason"].is_null()) {
        const auto parsed = parseBadReason(r["reason"].get<std::string>());
        if (!parsed) throw Error("unknown reason \"" + r["reason"].get<std::string>() + "\"");
        reason = *parsed;
      }
      asks.inspectGrasp = r.at("grasp").get<std::size_t>();
      if (*verdict == GraspVerdict::Unset) {
        asks.clearGraspAnnotation = true;
      } else {
        GraspAnnotation a;
        a.verdict = *verdict;
        a.reason = reason;
        a.note = r.value("note", std::string());
        asks.annotateGrasp = a;
      }
    }
    controller.update();
    controller.flushAnnotations();
    if (!controller.model().annotation.lastError.empty())
      throw Error("the annotation was not saved: " + controller.model().annotation.lastError);
    nlohmann::json j = inspectionJson(controller.model());
    const std::uint64_t now = controller.annotations() ? controller.annotations()->revision() : 0;
    j["status"] = !controller.model().status.empty() ? controller.model().status
                  : now == seen                      ? "nothing to change"
                  : r.value("undo", false)           ? "undid the last edit (saved)"
                  : r.value("redo", false)           ? "redid the edit (saved)"
                                                     : "saved";
    j["picture"] = pictureOf(c);
    return j;
  });
}

ApiReply ViewerApi::saveView(const std::string& body) {
  nlohmann::json text;
  ApiReply reply = withState(body, [&](ViewerContext& c, const nlohmann::json&) {
    c.controller.update();
    return nlohmann::json(io::viewStateToJson(c.controller.viewState()));
  });
  if (reply.status != 200) return reply;
  // The file's own text, byte for byte what the window writes.
  reply.body =
      std::make_shared<const std::string>(nlohmann::json::parse(*reply.body).get<std::string>());
  return reply;
}

ApiReply ViewerApi::cloud(std::uint64_t generation) {
  std::lock_guard lock(cacheMutex_);
  if (generation != cachedGeneration_ || !cloud_)
    return errorReply(409, "the frame changed since this picture: ask for the picture again");
  return {200, "application/octet-stream", cloud_, false};
}

ApiReply ViewerApi::field(std::uint64_t generation, const std::string& name) {
  std::lock_guard lock(cacheMutex_);
  if (generation != cachedGeneration_)
    return errorReply(409, "the frame changed since this picture: ask for the picture again");
  const auto it = fields_.find(name);
  if (it == fields_.end()) return errorReply(404, "no field \"" + name + "\" in this picture");
  return {200, "application/octet-stream", it->second, false};
}

ApiReply ViewerApi::visibility(const std::string& key) {
  std::lock_guard lock(cacheMutex_);
  const auto it = visibility_.find(key);
  if (it == visibility_.end()) return errorReply(404, "no visibility mask " + key);
  return {200, "application/octet-stream", it->second, false};
}

}  // namespace graspscope::app
