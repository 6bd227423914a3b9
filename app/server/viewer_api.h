// graspscope: app/server/viewer_api.h — the requests of `graspscope serve`'s page, carried out on
// the one ViewerController as a remote panel would: every request says the tab's whole state
// (camera, display settings, frame), so tabs never inherit each other's choices.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <nlohmann/json.hpp>

#include "app/server/viewer_service.h"

namespace graspscope::app {

/// An HTTP answer without HTTP: what the server sends for one request.
struct ApiReply {
  int status = 200;
  std::string contentType = "application/json";
  std::shared_ptr<const std::string> body;
  /// A malformed request: answer it, then close that connection.
  bool closeConnection = false;
};

class ViewerApi {
 public:
  explicit ViewerApi(ViewerOptions options);

  /// POST /api/picture {view, display, frame}: the picture as the browser draws it.
  ApiReply picture(const std::string& body);
  /// POST /api/inspect {..., point | grasp | choose_view}: the inspectors and the new picture.
  ApiReply inspect(const std::string& body);
  /// POST /api/annotate {..., grasp, verdict, reason, note, revision}: a grasp verdict into the
  /// sidecar (saved before the answer); 409 when the sidecar changed since `revision`.
  ApiReply annotate(const std::string& body);
  /// POST /api/view {...}: the view state JSON of this picture, as the window saves it.
  ApiReply saveView(const std::string& body);
  /// GET /api/cloud, /api/field, /api/visibility: binary buffers of the current frame (409 for
  /// another generation: the frame changed meanwhile).
  ApiReply cloud(std::uint64_t generation);
  ApiReply field(std::uint64_t generation, const std::string& name);
  ApiReply visibility(const std::string& key);

 private:
  /// Parses a request body (400 when it is no JSON object) and runs `job` with it applied.
  ApiReply withState(
      const std::string& body,
      const std::function<nlohmann::json(ViewerContext&, const nlohmann::json&)>& job);
  nlohmann::json pictureOf(ViewerContext& context);

  ViewerService service_;
  std::mutex cacheMutex_;
  std::uint64_t cachedGeneration_ = ~0ull;
  std::shared_ptr<const std::string> cloud_;
  std::map<std::string, std::shared_ptr<const std::string>> fields_;
  std::map<std::string, std::shared_ptr<const std::string>> visibility_;  ///< the last few
  std::string legendsKey_;  ///< what the legends below show (worker thread only)
  nlohmann::json legends_;
};

/// Applies a tab's state to the controller: frame (switching when it differs), display
/// settings over the serve's own, then the camera. Throws graspscope::Error naming the key.
void applyTabState(ViewerContext& context, const nlohmann::json& state);

}  // namespace graspscope::app
