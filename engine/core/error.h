// graspscope: engine/core/error.h
#pragma once

#include <stdexcept>
#include <string>

namespace graspscope {

/// An error a user can act on. When it concerns a file, the message starts with the file's path,
/// so every layer reports "PATH: problem" the same way and the CLI only has to print it.
class Error : public std::runtime_error {
 public:
  /// An error that concerns no particular file.
  explicit Error(const std::string& problem) : std::runtime_error(problem) {}
  /// An error about `path`; what() is "path: problem".
  Error(const std::string& path, const std::string& problem)
      : std::runtime_error(path + ": " + problem), path_(path) {}

  /// The file the error is about, or empty.
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace graspscope
