// graspscope: engine/core/stage_timer.h
#pragma once

#include <chrono>
#include <string>

#include "engine/core/log.h"

namespace graspscope {

/// Logs how long a scope took at debug level (`graspscope -v ...`), so a slow run can be
/// explained without a profiler.
class StageTimer {
 public:
  explicit StageTimer(std::string stage)
      : stage_(std::move(stage)), start_(std::chrono::steady_clock::now()) {}
  ~StageTimer() {
    if (Log::level() < LogLevel::Debug) return;
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start_)
            .count();
    Log::debug(stage_ + ": " + std::to_string(ms).substr(0, std::to_string(ms).find('.') + 2) +
               " ms");
  }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;

 private:
  std::string stage_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace graspscope
