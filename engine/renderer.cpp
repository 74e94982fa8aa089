#include "engine/renderer.h"

#include <algorithm>

#include "engine/shader_program.h"

namespace ql {

FrameSetup FrameSetup::forCamera(const Camera& camera, int width, int height) {
  FrameSetup f;
  f.width = std::max(width, 1);
  f.height = std::max(height, 1);
  f.view = camera.view();
  f.proj = camera.projection(float(f.width) / float(f.height));
  f.orthographic = camera.orthographic;
  return f;
}

Renderer::Renderer(const GlFunctions& gl) : gl_(gl) {
  surfaceProgram_ = std::make_unique<ShaderProgram>(gl, "surface.vert", "", "surface.frag");
  lineProgram_ = std::make_unique<ShaderProgram>(gl, "overlay.vert", "line.geom", "line.frag");
  arrowProgram_ = std::make_unique<ShaderProgram>(gl, "overlay.vert", "arrow.geom", "flat.frag");
  pointProgram_ = std::make_unique<ShaderProgram>(gl, "overlay.vert", "point.geom", "point.frag");
  gl.GenVertexArrays(1, &surfaceVao_);
  gl.GenBuffers(1, &surfaceVbo_);
  gl.GenBuffers(1, &surfaceColorVbo_);
  gl.GenBuffers(1, &surfaceEbo_);
  gl.GenVertexArrays(1, &piecesVao_);
  gl.GenBuffers(1, &piecesVbo_);
  gl.GenBuffers(1, &piecesColorVbo_);
  gl.GenBuffers(1, &piecesEbo_);
}

Renderer::~Renderer() {
  freeOverlay();
  gl_.DeleteBuffers(1, &surfaceVbo_);
  gl_.DeleteBuffers(1, &surfaceColorVbo_);
  gl_.DeleteBuffers(1, &surfaceEbo_);
  gl_.DeleteVertexArrays(1, &surfaceVao_);
  gl_.DeleteBuffers(1, &piecesVbo_);
  gl_.DeleteBuffers(1, &piecesColorVbo_);
  gl_.DeleteBuffers(1, &piecesEbo_);
  gl_.DeleteVertexArrays(1, &piecesVao_);
}

std::vector<float> packSurfaceVertices(const SurfaceGeometry& g) {
  const size_t n = g.positions.size();
  std::vector<float> data(n * 8);
  float* out = data.data();
  for (size_t i = 0; i < n; ++i, out += 8) {
    const glm::vec3& p = g.positions[i];
    const glm::vec3 nn = i < g.normals.size() ? g.normals[i] : glm::vec3(0, 0, 1);
    const glm::vec2 c = i < g.corners.size() ? g.corners[i] : glm::vec2(0.5f);
    out[0] = p.x, out[1] = p.y, out[2] = p.z, out[3] = nn.x, out[4] = nn.y, out[5] = nn.z, out[6] = c.x, out[7] = c.y;
  }
  return data;
}

void Renderer::setSurface(const SurfaceGeometry& g) {
  setSurface(g, packSurfaceVertices(g));
}

void Renderer::uploadSurfaceBuffers(GLuint vao, GLuint vbo, GLuint ebo, const std::vector<float>& data,
                                    const std::vector<uint32_t>& triangles) {
  gl_.BindVertexArray(vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(data.size() * sizeof(float)), data.data(), GL_STATIC_DRAW);
  const GLsizei stride = 8 * sizeof(float);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  gl_.EnableVertexAttribArray(1);
  gl_.VertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  gl_.EnableVertexAttribArray(2);
  gl_.VertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
  gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
  gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(uint32_t)), triangles.data(),
                 GL_STATIC_DRAW);
  gl_.BindVertexArray(0);
}

void Renderer::uploadSurfaceColors(GLuint vao, GLuint vbo, const std::vector<uint32_t>& colors) {
  gl_.BindVertexArray(vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, vbo);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(colors.size() * sizeof(uint32_t)), colors.data(), GL_DYNAMIC_DRAW);
  gl_.EnableVertexAttribArray(3);
  gl_.VertexAttribPointer(3, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(uint32_t), reinterpret_cast<void*>(0));
  gl_.BindVertexArray(0);
}

void Renderer::setSurface(const SurfaceGeometry& g, const std::vector<float>& data) {
  const size_t n = data.size() / 8;
  uploadSurfaceBuffers(surfaceVao_, surfaceVbo_, surfaceEbo_, data, g.triangles);
  surfaceIndices_ = GLsizei(g.triangles.size());
  if (n != surfaceVertices_) {
    surfaceVertices_ = n;
    setSurfaceColors(std::vector<uint32_t>(n, packColor(glm::vec4(0.8f, 0.8f, 0.8f, 1))));
  }
  pieceIndices_ = 0;
}

void Renderer::setSurfaceColors(const std::vector<uint32_t>& colors) {
  if (colors.size() != surfaceVertices_) return;
  uploadSurfaceColors(surfaceVao_, surfaceColorVbo_, colors);
}

void Renderer::setSurfacePieces(const SurfaceGeometry& pieces, const std::vector<uint32_t>& colors) {
  pieceIndices_ = 0;
  if (pieces.triangles.empty() || colors.size() != pieces.positions.size()) return;
  uploadSurfaceBuffers(piecesVao_, piecesVbo_, piecesEbo_, packSurfaceVertices(pieces), pieces.triangles);
  uploadSurfaceColors(piecesVao_, piecesColorVbo_, colors);
  pieceIndices_ = GLsizei(pieces.triangles.size());
}

void Renderer::uploadLayer(LayerDraw& d, const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& colors,
                           const std::vector<uint32_t>* indices) {
  gl_.GenVertexArrays(1, &d.vao);
  gl_.GenBuffers(2, d.vbo);
  gl_.BindVertexArray(d.vao);
  gl_.BindBuffer(GL_ARRAY_BUFFER, d.vbo[0]);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(pos.size() * sizeof(glm::vec3)), pos.data(), GL_STATIC_DRAW);
  gl_.EnableVertexAttribArray(0);
  gl_.VertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), reinterpret_cast<void*>(0));
  gl_.BindBuffer(GL_ARRAY_BUFFER, d.vbo[1]);
  gl_.BufferData(GL_ARRAY_BUFFER, GLsizeiptr(colors.size() * sizeof(uint32_t)), colors.data(), GL_STATIC_DRAW);
  gl_.EnableVertexAttribArray(1);
  gl_.VertexAttribPointer(1, 4, GL_UNSIGNED_BYTE, GL_TRUE, sizeof(uint32_t), reinterpret_cast<void*>(0));
  if (indices) {
    gl_.GenBuffers(1, &d.ebo);
    gl_.BindBuffer(GL_ELEMENT_ARRAY_BUFFER, d.ebo);
    gl_.BufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(indices->size() * sizeof(uint32_t)), indices->data(),
                   GL_STATIC_DRAW);
    d.count = GLsizei(indices->size());
  } else {
    d.count = GLsizei(pos.size());
  }
  gl_.BindVertexArray(0);
}

void Renderer::freeLayer(LayerDraw& d) {
  if (d.ebo) gl_.DeleteBuffers(1, &d.ebo);
  gl_.DeleteBuffers(2, d.vbo);
  gl_.DeleteVertexArrays(1, &d.vao);
  d = LayerDraw();
}

void Renderer::freeOverlay() {
  for (auto* list : {&lines_, &arrows_, &points_}) {
    for (LayerDraw& d : *list)
      freeLayer(d);
    list->clear();
  }
}

void Renderer::setOverlay(const Overlay& overlay) {
  freeOverlay();
  for (const LineLayer& l : overlay.lines) {
    if (l.segments.empty() || l.colors.size() != l.positions.size()) continue;
    LayerDraw d;
    uploadLayer(d, l.positions, l.colors, &l.segments);
    d.size = l.widthPx, d.outline = l.outlinePx, d.outlineColor = l.outlineColor, d.depthBias = l.depthBias;
    lines_.push_back(d);
  }
  for (const ArrowLayer& a : overlay.arrows) {
    if (a.tails.empty() || a.tails.size() != a.tips.size() || a.colors.size() != a.tails.size()) continue;
    std::vector<glm::vec3> pos;
    std::vector<uint32_t> colors;
    for (size_t i = 0; i < a.tails.size(); ++i) {
      pos.push_back(a.tails[i]);
      pos.push_back(a.tips[i]);
      colors.push_back(a.colors[i]);
      colors.push_back(a.colors[i]);
    }
    LayerDraw d;
    uploadLayer(d, pos, colors, nullptr);
    d.size = a.widthPx, d.depthBias = a.depthBias;
    arrows_.push_back(d);
  }
  for (const PointLayer& p : overlay.points) {
    if (p.positions.empty() || p.colors.size() != p.positions.size()) continue;
    LayerDraw d;
    uploadLayer(d, p.positions, p.colors, nullptr);
    d.size = p.radiusPx, d.outline = p.outlinePx, d.outlineColor = p.outlineColor, d.depthBias = p.depthBias;
    points_.push_back(d);
  }
}

void Renderer::clear(const DrawStyle& style) {
  glm::vec4 bg = style.transparentBackground ? glm::vec4(0) : style.background;
  gl_.ClearColor(bg.r * bg.a, bg.g * bg.a, bg.b * bg.a, bg.a);
  gl_.ClearDepth(1.0);
  gl_.DepthMask(GL_TRUE);
  gl_.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  gl_.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw(const FrameSetup& frame, const DrawStyle& style) {
  gl_.Viewport(0, 0, frame.width, frame.height);
  clear(style);
  drawScene(frame, style);
}

void Renderer::setCommon(ShaderProgram& p, const FrameSetup& frame, float depthBias) {
  p.use();
  p.set("uView", frame.view);
  p.set("uProj", frame.proj);
  p.set("uOrtho", frame.orthographic ? 1 : 0);
  p.set("uDepthBias", depthBias);
  p.set("uViewport", glm::vec2(float(frame.width), float(frame.height)));
}

void Renderer::drawScene(const FrameSetup& frame, const DrawStyle& style) {
  const float s = std::max(style.pixelScale, 0.05f);
  gl_.Viewport(0, 0, frame.width, frame.height);
  gl_.Enable(GL_DEPTH_TEST);
  gl_.DepthFunc(GL_LEQUAL);
  gl_.Disable(GL_CULL_FACE);
  gl_.Disable(GL_SCISSOR_TEST);
  gl_.Enable(GL_BLEND);
  // Premultiplied colours throughout; destination alpha accumulates coverage for transparent backgrounds.
  gl_.BlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);

  if (style.showSurface && surfaceIndices_ > 0) {
    gl_.DepthMask(GL_TRUE);
    setCommon(*surfaceProgram_, frame, 0);
    surfaceProgram_->set("uFlat", style.shading == Shading::Flat ? 1 : 0);
    surfaceProgram_->set("uWire", style.wireframe ? 1 : 0);
    surfaceProgram_->set("uWireWidth", style.wireWidthPx * s);
    surfaceProgram_->set("uWireColor", style.wireColor);
    gl_.BindVertexArray(surfaceVao_);
    gl_.DrawElements(GL_TRIANGLES, surfaceIndices_, GL_UNSIGNED_INT, nullptr);
    if (pieceIndices_ > 0) {
      gl_.BindVertexArray(piecesVao_);
      gl_.DrawElements(GL_TRIANGLES, pieceIndices_, GL_UNSIGNED_INT, nullptr);
    }
  }
  // Overlays test against the surface but do not write depth, so their soft edges never hide one another.
  gl_.DepthMask(GL_FALSE);
  for (const LayerDraw& d : lines_) {
    setCommon(*lineProgram_, frame, d.depthBias);
    lineProgram_->set("uHalfWidth", 0.5f * d.size * s);
    lineProgram_->set("uOutline", d.outline * s);
    lineProgram_->set("uOutlineColor", d.outlineColor);
    gl_.BindVertexArray(d.vao);
    gl_.DrawElements(GL_LINES, d.count, GL_UNSIGNED_INT, nullptr);
  }
  for (const LayerDraw& d : arrows_) {
    setCommon(*arrowProgram_, frame, d.depthBias);
    arrowProgram_->set("uHalfWidth", 0.5f * d.size * s);
    gl_.BindVertexArray(d.vao);
    gl_.DrawArrays(GL_LINES, 0, d.count);
  }
  for (const LayerDraw& d : points_) {
    setCommon(*pointProgram_, frame, d.depthBias);
    pointProgram_->set("uRadius", d.size * s);
    pointProgram_->set("uOutline", d.outline * s);
    pointProgram_->set("uOutlineColor", d.outlineColor);
    gl_.BindVertexArray(d.vao);
    gl_.DrawArrays(GL_POINTS, 0, d.count);
  }
  gl_.BindVertexArray(0);
  gl_.DepthMask(GL_TRUE);
  gl_.UseProgram(0);
}

} // namespace ql
