// graspscope: viewer/render/shader_program.h
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace graspscope::render {

/// A linked GLSL program built from two embedded shader files.
class ShaderProgram {
 public:
  /// Compiles and links; throws graspscope::Error with the driver's log and the file names.
  ShaderProgram(std::string_view vertexFile, std::string_view fragmentFile);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  unsigned id() const { return id_; }
  /// Location of a uniform (-1 when the driver optimised it away).
  int uniform(const char* name) const;

 private:
  unsigned id_ = 0;
};

/// The programs the renderer uses, as (name, vertex file, fragment file).
struct ProgramSpec {
  std::string_view name, vertexFile, fragmentFile;
};
const std::vector<ProgramSpec>& allProgramSpecs();

/// The embedded source of a shader file; throws graspscope::Error if there is none.
std::string_view shaderSource(std::string_view file);

}  // namespace graspscope::render
