// Headless figures: an offscreen GL context (OSMesa behind OffscreenContext), the engine's renderer and the
// screenshot path, fed with a MeshDisplay and a StageScene. Used by `quadlayout render` and the render tests.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "algo/pipeline/pipeline.h"

#include "app/scene/render_scene.h"
#include "engine/camera.h"
#include "engine/image.h"
#include "engine/offscreen_context.h"
#include "engine/renderer.h"
#include "engine/screenshot.h"

namespace ql {

// The home view of a mesh: the default direction with the given up axis, framed tightly for `aspect`.
Camera defaultCamera(const MeshDisplay& display, int upAxis = 1, float aspect = 4.0f / 3.0f, bool orthographic = false);

// The points a view of the STAs of `port` frames: their rectangles' corners, their polylines, and the corners of
// the faces round the port's vertex; empty when the mesh has no such port.
std::vector<glm::vec3> portStaPoints(const LayoutPipeline& pipeline, const MeshDisplay& display, int port);

// A view of the STAs of `port`: looking along the mean normal of their rectangles and of the port's faces, with
// the bounding box of portStaPoints centred and filling 80% of the picture's tighter side (at least 2 mean edge
// lengths high); the default camera when the mesh has no such port.
Camera portCamera(const LayoutPipeline& pipeline, const MeshDisplay& display, int port, int upAxis = 1,
                  float aspect = 4.0f / 3.0f, bool orthographic = false);

// "Look at the port": the port's vertex in the middle of the view, seen along the normal of the faces round it, with
// its neighbourhood of about `rings` rings of faces filling the view (the default camera when there is no such port).
Camera lookAtPortCamera(const LayoutPipeline& pipeline, const MeshDisplay& display, int port, int upAxis = 1,
                        float aspect = 4.0f / 3.0f, bool orthographic = false, int rings = 3);

class HeadlessRenderer {
public:
  // Creates the offscreen context (backend "osmesa" or "auto") and the renderer; nullptr and a one-line
  // `error` when that fails.
  static std::unique_ptr<HeadlessRenderer> create(const std::string& backend, std::string* error);

  // Renders `scene` over `display`'s surface. The surface is uploaded only when `display` changes.
  Image render(const MeshDisplay& display, const StageScene& scene, const Camera& camera, const DrawStyle& style,
               const ScreenshotOptions& options);

  // "vendor / renderer / version" of the context.
  std::string description() const;
  // The context's pending OpenGL error (GL_NO_ERROR = 0 when every call so far was fine); clears it.
  unsigned glError();

private:
  HeadlessRenderer() = default;
  std::unique_ptr<OffscreenContext> context_;
  GlFunctions gl_;
  std::unique_ptr<Renderer> renderer_;
  const MeshDisplay* uploaded_ = nullptr;
  size_t uploadedVertices_ = 0;
};

} // namespace ql
