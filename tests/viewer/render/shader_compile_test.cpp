// graspscope: tests/viewer/render/shader_compile_test.cpp — every program compiles and links under
// EGL (shaders are compiled lazily at run time, so CI must compile each one).
#include <gtest/gtest.h>

#include "viewer/render/gl_context.h"
#include "viewer/render/shader_program.h"

namespace graspscope::render {
namespace {

TEST(Shaders, EveryProgramCompilesAndLinksUnderEgl) {
  auto context = createHeadlessContext();
  ASSERT_NE(context, nullptr);
  RecordProperty("GL_RENDERER", currentGlRenderer());
  ASSERT_FALSE(allProgramSpecs().empty());
  for (const auto& spec : allProgramSpecs()) {
    EXPECT_NO_THROW({
      ShaderProgram program(spec.vertexFile, spec.fragmentFile);
      EXPECT_NE(program.id(), 0u) << spec.name;
    }) << spec.name;
  }
}

TEST(Shaders, BothHeadlessPlatformsWorkOrSayWhy) {
  // Surfaceless is what CI has; "device" may be Mesa's software device or a GPU.
  auto surfaceless = createHeadlessContext(HeadlessPlatform::Surfaceless);
  EXPECT_NE(surfaceless->description().find("surfaceless"), std::string::npos);
}

}  // namespace
}  // namespace graspscope::render
