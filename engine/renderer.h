// Draws a SurfaceGeometry and an Overlay with OpenGL 3.3 core into the bound framebuffer. Geometry, colours
// and overlays are uploaded separately, so a new stage re-uploads only what changed (programs are built once).
#pragma once
#include <memory>

#include "engine/camera.h"
#include "engine/gl_functions.h"
#include "engine/scene.h"

namespace ql {

class ShaderProgram;

// Interleaved vertex data of a surface (position, normal, quad corner: 8 floats per vertex), ready to upload.
std::vector<float> packSurfaceVertices(const SurfaceGeometry& geometry);

// The matrices and target size of one pass (a window frame, or one tile of a screenshot).
struct FrameSetup {
  glm::mat4 view{1}, proj{1};
  bool orthographic = false;
  int width = 1, height = 1; // framebuffer pixels of the target
  // Builds the setup of a whole target of width x height pixels seen through `camera`.
  static FrameSetup forCamera(const Camera& camera, int width, int height);
};

class Renderer {
public:
  // Builds the shader programs; the GL context of `gl` must be current. Throws std::runtime_error on failure.
  explicit Renderer(const GlFunctions& gl);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Uploads the surface geometry (keeps the colours when the vertex count is unchanged, else sets them grey).
  void setSurface(const SurfaceGeometry& geometry);
  // The same with the vertices already packed by packSurfaceVertices (e.g. on a worker thread).
  void setSurface(const SurfaceGeometry& geometry, const std::vector<float>& packed);
  // Uploads one colour per surface vertex (packColor); ignored when the count does not match.
  void setSurfaceColors(const std::vector<uint32_t>& colors);
  // Uploads surface pieces drawn with the surface (e.g. the cut faces of a layout split along its arcs), one colour
  // per vertex; empty geometry (or a colour count that does not match) removes them. Surface vertices with alpha 0
  // are not drawn, so pieces can replace the faces they cover.
  void setSurfacePieces(const SurfaceGeometry& pieces, const std::vector<uint32_t>& colors);
  // Uploads the overlay layers.
  void setOverlay(const Overlay& overlay);
  // Clears and draws the scene into the bound framebuffer (viewport 0, 0, width, height).
  void draw(const FrameSetup& frame, const DrawStyle& style);
  // Draws without clearing (e.g. into an already cleared window).
  void drawScene(const FrameSetup& frame, const DrawStyle& style);
  // Clears colour (premultiplied) and depth.
  void clear(const DrawStyle& style);

  const GlFunctions& gl() const { return gl_; }
  size_t surfaceVertexCount() const { return surfaceVertices_; }

private:
  struct Buffers;
  struct LayerDraw {
    GLuint vao = 0, vbo[2] = {0, 0}, ebo = 0;
    GLsizei count = 0;
    float size = 0, outline = 0, depthBias = 0;
    glm::vec4 outlineColor{0};
  };
  void uploadLayer(LayerDraw& d, const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& colors,
                   const std::vector<uint32_t>* indices);
  void freeLayer(LayerDraw& d);
  void freeOverlay();
  void setCommon(ShaderProgram& p, const FrameSetup& frame, float depthBias);
  // Uploads interleaved surface vertices (packSurfaceVertices) and triangles into `vao`.
  void uploadSurfaceBuffers(GLuint vao, GLuint vbo, GLuint ebo, const std::vector<float>& data,
                            const std::vector<uint32_t>& triangles);
  void uploadSurfaceColors(GLuint vao, GLuint vbo, const std::vector<uint32_t>& colors);

  const GlFunctions& gl_;
  std::unique_ptr<ShaderProgram> surfaceProgram_, lineProgram_, arrowProgram_, pointProgram_;
  GLuint surfaceVao_ = 0, surfaceVbo_ = 0, surfaceColorVbo_ = 0, surfaceEbo_ = 0;
  size_t surfaceVertices_ = 0;
  GLsizei surfaceIndices_ = 0;
  GLuint piecesVao_ = 0, piecesVbo_ = 0, piecesColorVbo_ = 0, piecesEbo_ = 0;
  GLsizei pieceIndices_ = 0;
  std::vector<LayerDraw> lines_, arrows_, points_;
};

} // namespace ql
