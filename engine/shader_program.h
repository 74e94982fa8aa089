// A linked GLSL program built from embedded shader sources, with cached uniform locations.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <unordered_map>

#include "engine/gl_functions.h"

namespace ql {

class ShaderProgram {
public:
  // Compiles and links shaders/<vert>, shaders/<geom> (may be empty) and shaders/<frag>; throws
  // std::runtime_error with the compiler log on failure.
  ShaderProgram(const GlFunctions& gl, const std::string& vert, const std::string& geom, const std::string& frag);
  ~ShaderProgram();
  ShaderProgram(const ShaderProgram&) = delete;
  ShaderProgram& operator=(const ShaderProgram&) = delete;

  // Binds the program.
  void use() const;
  // Uniform setters (silently ignore uniforms the compiler removed).
  void set(const char* name, int v);
  void set(const char* name, float v);
  void set(const char* name, const glm::vec2& v);
  void set(const char* name, const glm::vec3& v);
  void set(const char* name, const glm::vec4& v);
  void set(const char* name, const glm::mat4& m);

private:
  GLint location(const char* name);
  const GlFunctions& gl_;
  GLuint program_ = 0;
  std::unordered_map<std::string, GLint> locations_;
};

} // namespace ql
