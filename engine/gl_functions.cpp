#include "engine/gl_functions.h"

namespace ql {

bool loadGlFunctions(GlFunctions& gl, GlProcLoader loader, std::string* error) {
  if (!loader) {
    if (error) *error = "no GL loader";
    return false;
  }
#define QL_GL_LOAD(UPPER, Name)                                                                                        \
  gl.Name = reinterpret_cast<PFNGL##UPPER##PROC>(loader("gl" #Name));                                                  \
  if (!gl.Name) {                                                                                                      \
    if (error) *error = "OpenGL function gl" #Name " is missing";                                                      \
    return false;                                                                                                      \
  }
  QL_GL_FUNCTIONS(QL_GL_LOAD)
#undef QL_GL_LOAD
  return true;
}

std::string glContextDescription(const GlFunctions& gl) {
  auto str = [&](GLenum e) {
    const GLubyte* s = gl.GetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_VENDOR) + " / " + str(GL_RENDERER) + " / " + str(GL_VERSION);
}

} // namespace ql
