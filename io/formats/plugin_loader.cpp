// graspscope: io/formats/plugin_loader.cpp
#include "io/formats/plugin_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <vector>

#include "engine/core/error.h"
#include "io/formats/install_layout.h"

namespace graspscope::io {
namespace fs = std::filesystem;

void* pluginSymbol(const std::string& library, const char* symbol) {
  static std::mutex mutex;
  static std::map<std::string, void*> handles;
  std::lock_guard lock(mutex);
  void*& handle = handles[library];
  std::string tried;
  if (!handle) {
    for (const auto& dir : pluginSearchPath()) {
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
    throw Error("cannot load plugin " + library + ":" + tried +
                " rebuild with scripts/setup.sh, or set GRASPSCOPE_PLUGIN_DIR");
  void* fn = ::dlsym(handle, symbol);
  if (!fn) throw Error("plugin " + library + " has no " + symbol + " (stale build?)");
  return fn;
}

}  // namespace graspscope::io
