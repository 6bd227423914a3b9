// graspscope: engine/core/log.h
#pragma once

#include <string_view>

namespace graspscope {

/// How much the process reports on stderr.
enum class LogLevel { Quiet = 0, Info = 1, Debug = 2 };

/// A tiny stderr logger. The level is process state on purpose: it is set once by the CLI from
/// --quiet/--verbose and read by every layer, like a terminal setting.
class Log {
 public:
  static void setLevel(LogLevel level);
  static LogLevel level();
  static void info(std::string_view message);
  static void debug(std::string_view message);
  static void warn(std::string_view message);  ///< Always shown, even with --quiet.
};

}  // namespace graspscope
