#include "engine/shader_program.h"

#include <glm/gtc/type_ptr.hpp>
#include <stdexcept>
#include <vector>

#include "engine/shader_sources.h"

namespace ql {
namespace {

// The info log of a shader or a program (getIv / getLog: the matching glGet*iv and glGet*InfoLog).
template <class GetIv, class GetLog>
std::string infoLog(GetIv getIv, GetLog getLog, GLuint object) {
  GLint len = 0;
  getIv(object, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> log(size_t(len > 1 ? len : 1), '\0');
  getLog(object, GLsizei(log.size()), nullptr, log.data());
  return std::string(log.data());
}

GLuint compile(const GlFunctions& gl, GLenum type, const std::string& name) {
  const std::string& text = shaderSource(name);
  GLuint shader = gl.CreateShader(type);
  const char* src = text.c_str();
  gl.ShaderSource(shader, 1, &src, nullptr);
  gl.CompileShader(shader);
  GLint ok = 0;
  gl.GetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(gl.GetShaderiv, gl.GetShaderInfoLog, shader);
    gl.DeleteShader(shader);
    throw std::runtime_error("shader " + name + " does not compile: " + log);
  }
  return shader;
}

} // namespace

ShaderProgram::ShaderProgram(const GlFunctions& gl, const std::string& vert, const std::string& geom,
                             const std::string& frag)
    : gl_(gl) {
  std::vector<GLuint> shaders;
  try {
    shaders.push_back(compile(gl, GL_VERTEX_SHADER, vert));
    if (!geom.empty()) shaders.push_back(compile(gl, GL_GEOMETRY_SHADER, geom));
    shaders.push_back(compile(gl, GL_FRAGMENT_SHADER, frag));
  } catch (...) {
    for (GLuint s : shaders)
      gl.DeleteShader(s);
    throw;
  }
  program_ = gl.CreateProgram();
  for (GLuint s : shaders)
    gl.AttachShader(program_, s);
  gl.LinkProgram(program_);
  for (GLuint s : shaders)
    gl.DeleteShader(s);
  GLint ok = 0;
  gl.GetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) {
    const std::string log = infoLog(gl.GetProgramiv, gl.GetProgramInfoLog, program_);
    gl.DeleteProgram(program_);
    throw std::runtime_error("program " + vert + "+" + frag + " does not link: " + log);
  }
}

ShaderProgram::~ShaderProgram() {
  if (program_) gl_.DeleteProgram(program_);
}

void ShaderProgram::use() const {
  gl_.UseProgram(program_);
}

GLint ShaderProgram::location(const char* name) {
  auto it = locations_.find(name);
  if (it != locations_.end()) return it->second;
  GLint loc = gl_.GetUniformLocation(program_, name);
  locations_.emplace(name, loc);
  return loc;
}

void ShaderProgram::set(const char* name, int v) {
  gl_.Uniform1i(location(name), v);
}
void ShaderProgram::set(const char* name, float v) {
  gl_.Uniform1f(location(name), v);
}
void ShaderProgram::set(const char* name, const glm::vec2& v) {
  gl_.Uniform2f(location(name), v.x, v.y);
}
void ShaderProgram::set(const char* name, const glm::vec3& v) {
  gl_.Uniform3f(location(name), v.x, v.y, v.z);
}
void ShaderProgram::set(const char* name, const glm::vec4& v) {
  gl_.Uniform4f(location(name), v.x, v.y, v.z, v.w);
}
void ShaderProgram::set(const char* name, const glm::mat4& m) {
  gl_.UniformMatrix4fv(location(name), 1, GL_FALSE, glm::value_ptr(m));
}

} // namespace ql
