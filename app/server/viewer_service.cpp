// graspscope: app/server/viewer_service.cpp
#include "app/server/viewer_service.h"

#include <future>

namespace graspscope::app {

ViewerService::ViewerService(ViewerOptions options) : options_(std::move(options)) {
  worker_ = std::thread([this] { loop(); });
  try {
    run([](ViewerContext&) {});  // the first job builds the controller and the renderer
  } catch (...) {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    wake_.notify_all();
    worker_.join();
    throw;
  }
}

ViewerService::~ViewerService() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void ViewerService::run(const std::function<void(ViewerContext&)>& job) {
  std::promise<void> done;
  std::future<void> result = done.get_future();
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back([&] {
      try {
        if (!controller_) {
          controller_ = std::make_unique<ViewerController>(options_);
          renderer_ = std::make_unique<PictureRenderer>();
        }
        ViewerContext context{*controller_, *renderer_, options_};
        job(context);
        done.set_value();
      } catch (...) {
        done.set_exception(std::current_exception());
      }
    });
  }
  wake_.notify_one();
  result.get();
}

void ViewerService::loop() {
  for (;;) {
    std::function<void()> job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) break;  // stopping, with nothing left to do
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    job();
  }
  // The controller saves its annotations and the GL context goes on the thread that made them.
  if (controller_) controller_->flushAnnotationsOrRescue();
  controller_.reset();
  renderer_.reset();
}

}  // namespace graspscope::app
