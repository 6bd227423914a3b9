// graspscope: engine/core/progress.cpp
#include "engine/core/progress.h"

#include <unistd.h>

#include <cstdio>

#include "engine/core/log.h"

namespace graspscope {

Progress::Progress(std::string task, std::size_t total)
    : task_(std::move(task)),
      total_(total),
      start_(std::chrono::steady_clock::now()),
      lastDraw_(start_) {
  tty_ = ::isatty(STDERR_FILENO) != 0;
  quiet_ = Log::level() == LogLevel::Quiet;
  draw(true);
}

Progress::~Progress() {
  finish();
}

void Progress::advance(std::size_t steps) {
  std::lock_guard lock(mutex_);
  done_ += steps;
  draw(false);
}

void Progress::finish() {
  std::lock_guard lock(mutex_);
  if (finished_) return;
  finished_ = true;
  if (quiet_) return;
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (tty_) std::fprintf(stderr, "\r\033[K");
  // A bar ended short of its total (an interrupted job, an error) must not read as complete.
  const char* how = done_ >= total_ ? "done in" : "stopped after";
  std::fprintf(stderr, "graspscope: %s: %zu/%zu %s %.1f s\n", task_.c_str(), done_, total_, how, s);
}

void Progress::draw(bool force) {
  if (quiet_ || finished_) return;
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double fraction = total_ ? static_cast<double>(done_) / static_cast<double>(total_) : 1.0;
  if (tty_) {
    if (!force && now - lastDraw_ < std::chrono::milliseconds(100) && done_ < total_) return;
    lastDraw_ = now;
    const int width = 30, filled = static_cast<int>(fraction * width);
    const double eta = fraction > 0 ? elapsed * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r\033[Kgraspscope: %s [%.*s%*s] %zu/%zu  %.0f s left", task_.c_str(),
                 filled, "##############################", width - filled, "", done_, total_, eta);
    std::fflush(stderr);
  } else {
    const int decile = static_cast<int>(fraction * 10);
    if (decile == lastDecile_ && !force) return;
    lastDecile_ = decile;
    std::fprintf(stderr, "graspscope: %s: %zu/%zu (%d%%) after %.1f s\n", task_.c_str(), done_,
                 total_, decile * 10, elapsed);
  }
}

}  // namespace graspscope
