// graspscope: app/server/viewer_service.h — the one ViewerController of `graspscope serve`,
// owned by one worker thread: HTTP handlers run on many threads, GL contexts and the session
// belong to one. Every job runs there, in order.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>

#include "app/controller/viewer_controller.h"
#include "viewer/picture_renderer.h"

namespace graspscope::app {

/// What a job may use: the controller (the window's brain, driven as a remote panel) and a
/// headless renderer for what the browser cannot draw the same way (the legends).
struct ViewerContext {
  ViewerController& controller;
  PictureRenderer& renderer;
  const ViewerOptions& options;
};

class ViewerService {
 public:
  /// Loads the input on the worker thread; throws graspscope::Error as the window would.
  explicit ViewerService(ViewerOptions options);
  ~ViewerService();
  ViewerService(const ViewerService&) = delete;
  ViewerService& operator=(const ViewerService&) = delete;

  /// Runs `job` on the worker and waits for it; an exception it throws is rethrown here.
  void run(const std::function<void(ViewerContext&)>& job);

 private:
  void loop();

  ViewerOptions options_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> jobs_;
  bool stopping_ = false;
  std::thread worker_;
  std::unique_ptr<ViewerController> controller_;
  std::unique_ptr<PictureRenderer> renderer_;
};

}  // namespace graspscope::app
