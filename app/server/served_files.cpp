// graspscope: app/server/served_files.cpp
#include "app/server/served_files.h"

#include <system_error>

#include "graspscope_shaders.h"
#include "graspscope_web.h"

namespace graspscope::app {

namespace fs = std::filesystem;

std::optional<std::string_view> webAsset(std::string_view name) {
  for (const auto& f : web::kAllFiles)
    if (f.name == name) return f.source;
  return std::nullopt;
}

std::optional<std::string> webGlShader(std::string_view name) {
  for (const auto& f : shaders::kAllFiles) {
    if (f.name != name) continue;
    std::string source(f.source);
    const std::string desktop = "#version 330 core";
    const auto at = source.find(desktop);
    if (at == std::string::npos) return std::nullopt;
    // WebGL2's GLSL ES 3.00 is GLSL 3.30 for these shaders once precisions are set; highp
    // everywhere, so values and colours round as on the desktop.
    source.replace(at, desktop.size(),
                   "#version 300 es\nprecision highp float;\nprecision highp int;\n"
                   "precision highp sampler2D;");
    return source;
  }
  return std::nullopt;
}

std::string contentTypeFor(std::string_view name) {
  const auto ends = [&](std::string_view ext) {
    return name.size() >= ext.size() && name.substr(name.size() - ext.size()) == ext;
  };
  if (ends(".html")) return "text/html; charset=utf-8";
  if (ends(".js")) return "text/javascript; charset=utf-8";
  if (ends(".css")) return "text/css; charset=utf-8";
  if (ends(".json")) return "application/json";
  if (ends(".png")) return "image/png";
  if (ends(".jpg") || ends(".jpeg")) return "image/jpeg";
  if (ends(".glsl")) return "text/plain; charset=utf-8";
  if (ends(".txt") || ends(".md")) return "text/plain; charset=utf-8";
  return "application/octet-stream";
}

ServedFolder::ServedFolder(const fs::path& root) {
  std::error_code ec;
  if (!root.empty()) root_ = fs::canonical(root, ec);
  if (ec) root_.clear();
}

std::optional<fs::path> ServedFolder::resolve(std::string_view relative, std::string& why) const {
  if (root_.empty()) {
    why = "this server serves no folder";
    return std::nullopt;
  }
  const fs::path rel{std::string(relative)};
  if (relative.empty() || rel.is_absolute() || relative.front() == '/' ||
      relative.find('\0') != std::string_view::npos) {
    why = "only paths relative to the dataset are served";
    return std::nullopt;
  }
  for (const fs::path& part : rel)
    if (part == "..") {
      why = "a path with \"..\" is refused";
      return std::nullopt;
    }
  std::error_code ec;
  // canonical() follows every symlink on the way: whatever it names must still be inside.
  const fs::path real = fs::canonical(root_ / rel, ec);
  if (ec) {
    why = "no such file in the dataset";
    return std::nullopt;
  }
  const auto [rootEnd, realAt] =
      std::mismatch(root_.begin(), root_.end(), real.begin(), real.end());
  if (rootEnd != root_.end()) {
    why = "the path leads out of the dataset (a symlink?)";
    return std::nullopt;
  }
  if (!fs::is_regular_file(real, ec)) {
    why = "not a file";
    return std::nullopt;
  }
  return real;
}

}  // namespace graspscope::app
