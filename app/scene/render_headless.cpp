#include "app/scene/render_headless.h"

#include <algorithm>
#include <stdexcept>

namespace ql {

Camera defaultCamera(const MeshDisplay& display, int upAxis, float aspect, bool orthographic) {
  Camera c;
  c.upAxis = upAxis;
  c.orthographic = orthographic;
  c.fitPoints(display.geometry.positions, aspect);
  return c;
}

Camera portCamera(const LayoutPipeline& pipeline, const MeshDisplay& display, int port, int upAxis, float aspect,
                  bool orthographic) {
  Camera c = defaultCamera(display, upAxis, aspect, orthographic);
  const QuadTopology& topo = pipeline.topology();
  if (port < 0 || port >= int(topo.ports.size())) return c;
  const auto& pos = display.geometry.positions;
  std::vector<int> faces;
  for (int id : pipeline.candidates().ofPort[size_t(port)])
    for (int f : staRectangleFaces(topo, pipeline.candidates().candidates[size_t(id)]))
      faces.push_back(f);
  // The faces round the port's vertex, so a port with only Y = 0 candidates still gets a view.
  const int v = topo.from(topo.ports[size_t(port)]);
  for (int h : topo.outgoing(v))
    if (topo.face[size_t(h)] >= 0) faces.push_back(topo.face[size_t(h)]);
  glm::vec3 normal(0);
  std::vector<glm::vec3> points;
  for (int f : faces) {
    const glm::vec3* q = &pos[size_t(f) * 4];
    normal += glm::cross(q[2] - q[0], q[3] - q[1]);
    points.insert(points.end(), q, q + 4);
  }
  if (points.empty() || !(glm::length(normal) > 0)) return c;
  const float wholeMesh = c.distance;
  c.setDirection(normal);
  c.fitPoints(points, aspect, 1.8f);
  c.distance = std::max(c.distance, 0.45f * wholeMesh); // keep some of the surroundings around small STAs
  c.sceneCenter = display.geometry.center();
  c.sceneRadius = display.geometry.radius();
  return c;
}

Camera lookAtPortCamera(const LayoutPipeline& pipeline, const MeshDisplay& display, int port, int upAxis, float aspect,
                        bool orthographic, int rings) {
  Camera c = defaultCamera(display, upAxis, aspect, orthographic);
  const QuadTopology& topo = pipeline.topology();
  if (port < 0 || port >= int(topo.ports.size())) return c;
  const auto& pos = display.geometry.positions;
  const int v = topo.from(topo.ports[size_t(port)]);
  // The faces within `rings` steps of the vertex (across edges), their normals and corners.
  std::vector<int> faces, next;
  std::vector<char> seen(size_t(topo.numFaces), 0);
  for (int h : topo.outgoing(v))
    if (topo.face[size_t(h)] >= 0 && !seen[size_t(topo.face[size_t(h)])]) {
      seen[size_t(topo.face[size_t(h)])] = 1;
      faces.push_back(topo.face[size_t(h)]);
    }
  glm::vec3 normal(0);
  for (int f : faces) {
    const glm::vec3* q = &pos[size_t(f) * 4];
    normal += glm::cross(q[2] - q[0], q[3] - q[1]);
  }
  std::vector<int> frontier = faces;
  for (int r = 1; r < rings; ++r) {
    next.clear();
    for (int f : frontier)
      for (int g : display.faceNeighbors[size_t(f)])
        if (!seen[size_t(g)]) {
          seen[size_t(g)] = 1;
          next.push_back(g);
          faces.push_back(g);
        }
    frontier = next;
  }
  std::vector<glm::vec3> points;
  for (int f : faces)
    points.insert(points.end(), &pos[size_t(f) * 4], &pos[size_t(f) * 4] + 4);
  if (points.empty() || !(glm::length(normal) > 0)) return c;
  c.setDirection(normal);
  c.fitPoints(points, aspect, 1.3f);
  const auto p = pipeline.mesh().point(Mesh::VertexHandle(v));
  c.target = glm::vec3(float(p[0]), float(p[1]), float(p[2]));
  c.sceneCenter = display.geometry.center();
  c.sceneRadius = display.geometry.radius();
  return c;
}

std::unique_ptr<HeadlessRenderer> HeadlessRenderer::create(const std::string& backend, std::string* error) {
  std::unique_ptr<HeadlessRenderer> r(new HeadlessRenderer());
  r->context_ = createOffscreenContext(backend, error);
  if (!r->context_) return nullptr;
  if (!loadGlFunctions(r->gl_, r->context_->procLoader(), error)) return nullptr;
  try {
    r->renderer_ = std::make_unique<Renderer>(r->gl_);
  } catch (const std::exception& e) {
    if (error) *error = e.what();
    return nullptr;
  }
  return r;
}

Image HeadlessRenderer::render(const MeshDisplay& display, const StageScene& scene, const Camera& camera,
                               const DrawStyle& style, const ScreenshotOptions& options) {
  context_->makeCurrent();
  if (uploaded_ != &display || uploadedVertices_ != display.geometry.positions.size()) {
    renderer_->setSurface(display.geometry, display.packedVertices);
    uploaded_ = &display;
    uploadedVertices_ = display.geometry.positions.size();
  }
  renderer_->setSurfaceColors(scene.vertexColors);
  renderer_->setSurfacePieces(scene.pieces, scene.pieceColors);
  renderer_->setOverlay(scene.overlay);
  return renderScreenshot(*renderer_, camera, style, options);
}

std::string HeadlessRenderer::description() const {
  return glContextDescription(gl_);
}

unsigned HeadlessRenderer::glError() {
  context_->makeCurrent();
  return gl_.GetError();
}

} // namespace ql
