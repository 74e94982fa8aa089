// The OpenGL 3.3 core function table, loaded from the active context's GetProcAddress. Engine code calls GL only
// through this table, so libGL's and libOSMesa's exported gl* symbols are never linked (two GL providers pitfall).
#pragma once
#include <GL/glcorearb.h>
#include <string>

namespace ql {

// Resolves a GL function by name in the current context (glfwGetProcAddress, OSMesaGetProcAddress, ...).
using GlProcLoader = void* (*)(const char* name);

#define QL_GL_FUNCTIONS(X)                                                                                             \
  X(ACTIVETEXTURE, ActiveTexture)                                                                                      \
  X(ATTACHSHADER, AttachShader)                                                                                        \
  X(BINDBUFFER, BindBuffer)                                                                                            \
  X(BINDFRAMEBUFFER, BindFramebuffer)                                                                                  \
  X(BINDRENDERBUFFER, BindRenderbuffer)                                                                                \
  X(BINDTEXTURE, BindTexture)                                                                                          \
  X(BINDVERTEXARRAY, BindVertexArray)                                                                                  \
  X(BLENDFUNC, BlendFunc)                                                                                              \
  X(BLENDFUNCSEPARATE, BlendFuncSeparate)                                                                              \
  X(BLITFRAMEBUFFER, BlitFramebuffer)                                                                                  \
  X(BUFFERDATA, BufferData)                                                                                            \
  X(CHECKFRAMEBUFFERSTATUS, CheckFramebufferStatus)                                                                    \
  X(CLEAR, Clear)                                                                                                      \
  X(CLEARCOLOR, ClearColor)                                                                                            \
  X(CLEARDEPTH, ClearDepth)                                                                                            \
  X(COLORMASK, ColorMask)                                                                                              \
  X(COMPILESHADER, CompileShader)                                                                                      \
  X(CREATEPROGRAM, CreateProgram)                                                                                      \
  X(CREATESHADER, CreateShader)                                                                                        \
  X(DELETEBUFFERS, DeleteBuffers)                                                                                      \
  X(DELETEFRAMEBUFFERS, DeleteFramebuffers)                                                                            \
  X(DELETEPROGRAM, DeleteProgram)                                                                                      \
  X(DELETERENDERBUFFERS, DeleteRenderbuffers)                                                                          \
  X(DELETESHADER, DeleteShader)                                                                                        \
  X(DELETETEXTURES, DeleteTextures)                                                                                    \
  X(DELETEVERTEXARRAYS, DeleteVertexArrays)                                                                            \
  X(DEPTHFUNC, DepthFunc)                                                                                              \
  X(DEPTHMASK, DepthMask)                                                                                              \
  X(DISABLE, Disable)                                                                                                  \
  X(DRAWARRAYS, DrawArrays)                                                                                            \
  X(DRAWELEMENTS, DrawElements)                                                                                        \
  X(ENABLE, Enable)                                                                                                    \
  X(ENABLEVERTEXATTRIBARRAY, EnableVertexAttribArray)                                                                  \
  X(FINISH, Finish)                                                                                                    \
  X(FRAMEBUFFERRENDERBUFFER, FramebufferRenderbuffer)                                                                  \
  X(GENBUFFERS, GenBuffers)                                                                                            \
  X(GENFRAMEBUFFERS, GenFramebuffers)                                                                                  \
  X(GENRENDERBUFFERS, GenRenderbuffers)                                                                                \
  X(GENVERTEXARRAYS, GenVertexArrays)                                                                                  \
  X(GETERROR, GetError)                                                                                                \
  X(GETINTEGERV, GetIntegerv)                                                                                          \
  X(GETPROGRAMINFOLOG, GetProgramInfoLog)                                                                              \
  X(GETPROGRAMIV, GetProgramiv)                                                                                        \
  X(GETSHADERINFOLOG, GetShaderInfoLog)                                                                                \
  X(GETSHADERIV, GetShaderiv)                                                                                          \
  X(GETSTRING, GetString)                                                                                              \
  X(GETUNIFORMLOCATION, GetUniformLocation)                                                                            \
  X(LINKPROGRAM, LinkProgram)                                                                                          \
  X(PIXELSTOREI, PixelStorei)                                                                                          \
  X(READBUFFER, ReadBuffer)                                                                                            \
  X(READPIXELS, ReadPixels)                                                                                            \
  X(RENDERBUFFERSTORAGE, RenderbufferStorage)                                                                          \
  X(RENDERBUFFERSTORAGEMULTISAMPLE, RenderbufferStorageMultisample)                                                    \
  X(SCISSOR, Scissor)                                                                                                  \
  X(SHADERSOURCE, ShaderSource)                                                                                        \
  X(UNIFORM1F, Uniform1f)                                                                                              \
  X(UNIFORM1I, Uniform1i)                                                                                              \
  X(UNIFORM2F, Uniform2f)                                                                                              \
  X(UNIFORM3F, Uniform3f)                                                                                              \
  X(UNIFORM4F, Uniform4f)                                                                                              \
  X(UNIFORMMATRIX4FV, UniformMatrix4fv)                                                                                \
  X(USEPROGRAM, UseProgram)                                                                                            \
  X(VERTEXATTRIBPOINTER, VertexAttribPointer)                                                                          \
  X(VIEWPORT, Viewport)

// One pointer per GL entry point used by the engine: gl.Clear(...), gl.DrawElements(...).
struct GlFunctions {
#define QL_GL_DECLARE(UPPER, Name) PFNGL##UPPER##PROC Name = nullptr;
  QL_GL_FUNCTIONS(QL_GL_DECLARE)
#undef QL_GL_DECLARE
};

// Loads every entry point through `loader`; returns false and names the first missing one in `error`.
bool loadGlFunctions(GlFunctions& gl, GlProcLoader loader, std::string* error = nullptr);

// Human-readable "vendor / renderer / version" of the current context.
std::string glContextDescription(const GlFunctions& gl);

} // namespace ql
