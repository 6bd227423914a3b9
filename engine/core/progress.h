// graspscope: engine/core/progress.h
#pragma once

#include <chrono>
#include <cstddef>
#include <mutex>
#include <string>

namespace graspscope {

/// A progress bar on stderr for long jobs: redrawn in place on a terminal, a line every 10 %
/// otherwise (CI logs), silent with --quiet. Thread-safe.
class Progress {
 public:
  Progress(std::string task, std::size_t total);
  ~Progress();
  void advance(std::size_t steps = 1);
  /// Ends the bar (also done by the destructor) with the elapsed time: "N/N done in T s", or
  /// "K/N stopped after T s" when it ends short of its total.
  void finish();

 private:
  void draw(bool force);
  std::string task_;
  std::size_t total_, done_ = 0;
  int lastDecile_ = -1;
  bool tty_ = false, finished_ = false, quiet_ = false;
  std::chrono::steady_clock::time_point start_, lastDraw_;
  std::mutex mutex_;
};

}  // namespace graspscope
