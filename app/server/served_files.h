// graspscope: app/server/served_files.h — what `graspscope serve` may send besides its API: the
// page's own files (embedded at build time, never read from disk), the project's shaders in
// their GLSL ES form, and files of the opened dataset, checked so that nothing outside it leaks.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace graspscope::app {

/// An embedded file of the page (assets/web/NAME), or nullopt.
std::optional<std::string_view> webAsset(std::string_view name);
/// A shader of shaders/ as WebGL2 compiles it: "#version 300 es" with default precisions in
/// place of "#version 330 core", the rest unchanged. Nullopt for a name that is not embedded.
std::optional<std::string> webGlShader(std::string_view name);
/// The MIME type a file name's extension says (application/octet-stream when unknown).
std::string contentTypeFor(std::string_view name);

/// The files of one folder that may be served: `relative` (as the URL gave it, already
/// percent-decoded) names a regular file inside the root, reached without leaving it.
class ServedFolder {
 public:
  /// An empty root serves nothing.
  explicit ServedFolder(const std::filesystem::path& root);
  const std::filesystem::path& root() const { return root_; }
  /// The file to send, or nullopt with `why` set: an absolute path, a ".." component, a
  /// symlink (anywhere on the way) that leads out of the root, a folder, a missing file.
  std::optional<std::filesystem::path> resolve(std::string_view relative, std::string& why) const;

 private:
  std::filesystem::path root_;  ///< canonical
};

}  // namespace graspscope::app
