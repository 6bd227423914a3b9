// graspscope: viewer/render/gl_context.h
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace graspscope::render {

/// Which EGL platform a headless context uses. Auto takes a hardware device when one exists
/// (EGL_EXT_platform_device) and Mesa's surfaceless platform (llvmpipe) otherwise.
enum class HeadlessPlatform { Auto, Device, Surfaceless };

std::optional<HeadlessPlatform> headlessPlatformFromName(std::string_view name);

/// An OpenGL 3.3 core context. The renderer draws into its own framebuffer object, so it
/// does not care whether the context belongs to a window or to nothing at all.
class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual void makeCurrent() = 0;
  /// "EGL surfaceless (Mesa)", "EGL device NVIDIA", "GLFW window", ...
  virtual std::string description() const = 0;
};

/// Creates a headless context with EGL and no display server, and makes it current.
/// Throws graspscope::Error with what was tried when no platform gives a GL 3.3 core context.
std::unique_ptr<GlContext> createHeadlessContext(
    HeadlessPlatform platform = HeadlessPlatform::Auto);

/// Samples a 2-D texture of the current context with GL_NEAREST (the panels' and legends'
/// font atlas: its glyphs sit on whole pixels, so nearest gives the same picture as linear,
/// and on llvmpipe it fills the panels ~30 % faster). Leaves the texture binding as it was.
void useNearestSampling(unsigned texture);

/// GL_RENDERER, GL_VERSION of the current context.
std::string currentGlRenderer();
std::string currentGlVersion();

}  // namespace graspscope::render
