// graspscope: io/plugin_loader.cpp
#include "io/plugin_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

#include "engine/core/error.h"

namespace graspscope::io {
namespace fs = std::filesystem;

namespace {
std::vector<std::string> searchPath() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("GRASPSCOPE_PLUGIN_DIR")) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "lib").string());
  // Inside the Python module the executable is python3: look beside the shared object this
  // code was linked into (build/python/graspscope/_graspscope*.so → build/lib) instead.
  Dl_info self{};
  if (::dladdr(reinterpret_cast<void*>(&searchPath), &self) && self.dli_fname) {
    const fs::path object = fs::weakly_canonical(self.dli_fname, ec);
    if (!ec && object != exe) {
      dirs.push_back((object.parent_path().parent_path() / "lib").string());
      dirs.push_back((object.parent_path().parent_path().parent_path() / "lib").string());
    }
  }
#ifdef GRASPSCOPE_BUILD_PLUGIN_DIR
  dirs.emplace_back(GRASPSCOPE_BUILD_PLUGIN_DIR);
#endif
  return dirs;
}
}  // namespace

void* pluginSymbol(const std::string& library, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;
  std::lock_guard lock(mutex);
  void*& handle = handles[library];
  std::string tried;
  if (!handle) {
    for (const auto& dir : searchPath()) {
      const std::string path = (fs::path(dir) / library).string();
      if (!fs::exists(path)) {
        tried += " " + path + " (missing);";
        continue;
      }
      handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
      if (handle) break;
      tried += " " + path + " (" + ::dlerror() + ");";
    }
  }
  if (!handle)
    throw Error("cannot load plugin " + library + ":" + tried + " rebuild with scripts/setup.sh");
  void* fn = ::dlsym(handle, symbol);
  if (!fn) throw Error("plugin " + library + " has no " + symbol + " (stale build?)");
  return fn;
}

}  // namespace graspscope::io
