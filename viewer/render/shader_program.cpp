// graspscope: viewer/render/shader_program.cpp
#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

#include "engine/core/error.h"
#include "graspscope_shaders.h"
#include "viewer/render/shader_program.h"

namespace graspscope::render {
namespace {

unsigned compile(GLenum stage, std::string_view file) {
  const std::string_view src = shaderSource(file);
  const unsigned shader = glCreateShader(stage);
  const char* text = src.data();
  const GLint length = static_cast<GLint>(src.size());
  glShaderSource(shader, 1, &text, &length);
  glCompileShader(shader);
  GLint ok = 0;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    GLint logLength = 0;
    glGetShaderiv(shader, GL_INFO_LOG_LENGTH, &logLength);
    std::string log(static_cast<std::size_t>(std::max(logLength, 1)), '\0');
    glGetShaderInfoLog(shader, logLength, nullptr, log.data());
    glDeleteShader(shader);
    throw Error("shaders/" + std::string(file), "does not compile: " + log);
  }
  return shader;
}

}  // namespace

std::string_view shaderSource(std::string_view file) {
  for (const auto& s : shaders::kAllFiles)
    if (s.name == file) return s.source;
  throw Error("shaders/" + std::string(file), "is not embedded in this build");
}

const std::vector<ProgramSpec>& allProgramSpecs() {
  static const std::vector<ProgramSpec> specs = {
      {"points", "points.vert.glsl", "points.frag.glsl"},
      {"grippers", "grippers.vert.glsl", "shaded.frag.glsl"},
      {"mesh", "mesh.vert.glsl", "shaded.frag.glsl"},
  };
  return specs;
}

ShaderProgram::ShaderProgram(std::string_view vertexFile, std::string_view fragmentFile) {
  const unsigned vs = compile(GL_VERTEX_SHADER, vertexFile);
  unsigned fs = 0;
  try {
    fs = compile(GL_FRAGMENT_SHADER, fragmentFile);
  } catch (...) {
    glDeleteShader(vs);
    throw;
  }
  id_ = glCreateProgram();
  glAttachShader(id_, vs);
  glAttachShader(id_, fs);
  glLinkProgram(id_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(id_, GL_LINK_STATUS, &ok);
  if (!ok) {
    GLint logLength = 0;
    glGetProgramiv(id_, GL_INFO_LOG_LENGTH, &logLength);
    std::string log(static_cast<std::size_t>(std::max(logLength, 1)), '\0');
    glGetProgramInfoLog(id_, logLength, nullptr, log.data());
    glDeleteProgram(id_);
    id_ = 0;
    throw Error("shaders/" + std::string(vertexFile) + " + " + std::string(fragmentFile),
                "do not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (id_) glDeleteProgram(id_);
}

int ShaderProgram::uniform(const char* name) const {
  return glGetUniformLocation(id_, name);
}

}  // namespace graspscope::render
