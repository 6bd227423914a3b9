// graspscope: engine/core/log.cpp
#include "engine/core/log.h"

#include <atomic>
#include <cstdio>

namespace graspscope {
namespace {
std::atomic<int>& levelStorage() {
  static std::atomic<int> level{static_cast<int>(LogLevel::Info)};
  return level;
}
void emit(const char* tag, std::string_view message) {
  std::fprintf(stderr, "graspscope: %s%.*s\n", tag, static_cast<int>(message.size()),
               message.data());
}
}  // namespace

void Log::setLevel(LogLevel level) {
  levelStorage() = static_cast<int>(level);
}
LogLevel Log::level() {
  return static_cast<LogLevel>(levelStorage().load());
}
void Log::info(std::string_view message) {
  if (level() >= LogLevel::Info) emit("", message);
}
void Log::debug(std::string_view message) {
  if (level() >= LogLevel::Debug) emit("debug: ", message);
}
void Log::warn(std::string_view message) {
  emit("warning: ", message);
}

}  // namespace graspscope
