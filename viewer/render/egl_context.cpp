// graspscope: viewer/render/egl_context.cpp
// Headless OpenGL through EGL. We never probe eglGetDisplay(EGL_DEFAULT_DISPLAY) first: with
// no X server Mesa's default-display probing fails (or, per Open3D's notes, can crash), while
// the device and surfaceless platforms need no display at all.
#include <EGL/egl.h>
#include <EGL/eglext.h>
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <vector>

#include "engine/core/error.h"
#include "viewer/render/gl_context.h"

#ifndef EGL_PLATFORM_SURFACELESS_MESA
#define EGL_PLATFORM_SURFACELESS_MESA 0x31DD
#endif

namespace graspscope::render {
namespace {

struct EglApi {
  PFNEGLQUERYDEVICESEXTPROC queryDevices = nullptr;
  PFNEGLQUERYDEVICESTRINGEXTPROC queryDeviceString = nullptr;
  PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay = nullptr;
  EglApi() {
    queryDevices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    queryDeviceString = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    getPlatformDisplay = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
        eglGetProcAddress("eglGetPlatformDisplayEXT"));
  }
};

bool hasExtension(const char* list, const char* name) {
  if (!list) return false;
  const std::size_t n = std::strlen(name);
  for (const char* p = list; (p = std::strstr(p, name)); p += n)
    if ((p == list || p[-1] == ' ') && (p[n] == ' ' || p[n] == '\0')) return true;
  return false;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context, EGLSurface surface, std::string description)
      : display_(display),
        context_(context),
        surface_(surface),
        description_(std::move(description)) {}
  ~EglContext() override {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
    eglDestroyContext(display_, context_);
    eglTerminate(display_);
  }
  void makeCurrent() override {
    if (!eglMakeCurrent(display_, surface_, surface_, context_))
      throw Error("eglMakeCurrent failed (EGL error 0x" + hex(eglGetError()) + ")");
  }
  std::string description() const override { return description_; }
  static std::string hex(EGLint v) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04x", static_cast<unsigned>(v));
    return buf;
  }

 private:
  EGLDisplay display_;
  EGLContext context_;
  EGLSurface surface_;
  std::string description_;
};

// Initialises `display` and creates a current 3.3 core context on it, or returns nullptr and
// appends the reason to `why`.
std::unique_ptr<GlContext> tryDisplay(EGLDisplay display, const std::string& name,
                                      std::string& why) {
  if (display == EGL_NO_DISPLAY) {
    why += name + ": no display; ";
    return nullptr;
  }
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) {
    why += name + ": eglInitialize failed; ";
    return nullptr;
  }
  const EGLint configAttribs[] = {EGL_SURFACE_TYPE,
                                  EGL_PBUFFER_BIT,
                                  EGL_RENDERABLE_TYPE,
                                  EGL_OPENGL_BIT,
                                  EGL_RED_SIZE,
                                  8,
                                  EGL_GREEN_SIZE,
                                  8,
                                  EGL_BLUE_SIZE,
                                  8,
                                  EGL_ALPHA_SIZE,
                                  8,
                                  EGL_DEPTH_SIZE,
                                  24,
                                  EGL_NONE};
  EGLConfig config = nullptr;
  EGLint count = 0;
  if (!eglChooseConfig(display, configAttribs, &config, 1, &count) || count < 1) {
    why += name + ": no RGBA8/depth24 OpenGL config; ";
    eglTerminate(display);
    return nullptr;
  }
  if (!eglBindAPI(EGL_OPENGL_API)) {
    why += name + ": desktop OpenGL API unavailable; ";
    eglTerminate(display);
    return nullptr;
  }
  const EGLint contextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                   3,
                                   EGL_CONTEXT_MINOR_VERSION,
                                   3,
                                   EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                   EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT,
                                   EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, contextAttribs);
  if (context == EGL_NO_CONTEXT) {
    why += name + ": no OpenGL 3.3 core context; ";
    eglTerminate(display);
    return nullptr;
  }
  // Surfaceless when the driver allows it; otherwise a 1x1 pbuffer (we draw into our own FBO).
  EGLSurface surface = EGL_NO_SURFACE;
  if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context")) {
    const EGLint pb[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, pb);
  }
  if (!eglMakeCurrent(display, surface, surface, context)) {
    why += name + ": eglMakeCurrent failed; ";
    eglDestroyContext(display, context);
    eglTerminate(display);
    return nullptr;
  }
  const char* vendor = eglQueryString(display, EGL_VENDOR);
  return std::make_unique<EglContext>(display, context, surface,
                                      "EGL " + name + " (" + (vendor ? vendor : "?") + ")");
}

}  // namespace

std::optional<HeadlessPlatform> headlessPlatformFromName(std::string_view name) {
  if (name == "auto") return HeadlessPlatform::Auto;
  if (name == "device") return HeadlessPlatform::Device;
  if (name == "surfaceless") return HeadlessPlatform::Surfaceless;
  return std::nullopt;
}

std::unique_ptr<GlContext> createHeadlessContext(HeadlessPlatform platform) {
  const EglApi egl;
  std::string why;
  if (!egl.getPlatformDisplay)
    throw Error("EGL has no eglGetPlatformDisplayEXT: cannot render headless");

  if (platform != HeadlessPlatform::Surfaceless && egl.queryDevices) {
    EGLint n = 0;
    egl.queryDevices(0, nullptr, &n);
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(std::max(n, 0)));
    if (n > 0) egl.queryDevices(n, devices.data(), &n);
    // Hardware first; Mesa's software device only when the caller insists on "device".
    for (int pass = 0; pass < 2; ++pass) {
      for (auto dev : devices) {
        const char* ext =
            egl.queryDeviceString ? egl.queryDeviceString(dev, EGL_EXTENSIONS) : nullptr;
        const bool software = hasExtension(ext, "EGL_MESA_device_software");
        if (software != (pass == 1)) continue;
        if (software && platform == HeadlessPlatform::Auto) continue;
        auto ctx = tryDisplay(egl.getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, dev, nullptr),
                              software ? "device (software)" : "device", why);
        if (ctx) return ctx;
      }
    }
    if (platform == HeadlessPlatform::Device)
      throw Error("no EGL device gives an OpenGL 3.3 core context: " + why);
  }
  if (auto ctx = tryDisplay(
          egl.getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr),
          "surfaceless", why))
    return ctx;
  throw Error("cannot create a headless OpenGL 3.3 context (" + why +
              "); install libegl1 and libgl1-mesa-dri (Mesa llvmpipe) or a GPU driver");
}

void useNearestSampling(unsigned texture) {
  GLint previous = 0;
  glGetIntegerv(GL_TEXTURE_BINDING_2D, &previous);
  glBindTexture(GL_TEXTURE_2D, texture);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(previous));
}

std::string currentGlRenderer() {
  const auto* s = glGetString(GL_RENDERER);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

std::string currentGlVersion() {
  const auto* s = glGetString(GL_VERSION);
  return s ? reinterpret_cast<const char*>(s) : "unknown";
}

}  // namespace graspscope::render
