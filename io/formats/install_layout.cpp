// graspscope: io/formats/install_layout.cpp
#include "io/formats/install_layout.h"

#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {

constexpr int kAncestorLevels = 5;  // P/lib/python3/dist-packages/graspscope → P

// The executable, then the shared object this code was linked into when that is another file
// (inside Python the executable is python3).
std::vector<fs::path> binaries() {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe);
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&binaries), &self) && self.dli_fname) {
    const fs::path object = fs::weakly_canonical(self.dli_fname, ec);
    if (!ec && std::find(out.begin(), out.end(), object) == out.end()) out.push_back(object);
  }
  return out;
}

std::vector<fs::path> ancestors() {
  std::vector<fs::path> out;
  for (const fs::path& b : binaries()) {
    fs::path a = b.parent_path();
    for (int i = 0; i < kAncestorLevels && !a.empty(); ++i, a = a.parent_path()) {
      if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
      if (a == a.root_path()) break;
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> pluginSearchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("GRASPSCOPE_PLUGIN_DIR")) dirs.emplace_back(env);
  for (const fs::path& a : ancestors()) {
    dirs.push_back((a / "lib" / "graspscope").string());
    dirs.push_back((a / "lib").string());
  }
  return dirs;
}

std::string findDataFile(const std::string& relative, std::string* tried) {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("GRASPSCOPE_DATA_DIR")) roots.emplace_back(env);
  for (const fs::path& a : ancestors())
    roots.push_back(a / "share" / "graspscope");
  std::error_code ec;
  for (const fs::path& r : roots) {
    const fs::path p = r / relative;
    if (fs::is_regular_file(p, ec)) return p.string();
    if (tried) *tried += (tried->empty() ? "" : ", ") + p.string();
  }
  return "";
}

}  // namespace graspscope::io
