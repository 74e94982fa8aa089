// Picking in framebuffer pixels (y down), on the CPU: ports (their arrows) and candidate polylines. GL-free.
#pragma once
#include <glm/glm.hpp>
#include <vector>

#include "app/scene/render_scene.h"
#include "engine/camera.h"

namespace ql {

// Projects world points to framebuffer pixels of a view (the same matrices the renderer uses).
struct ScreenProjector {
  glm::mat4 viewProj{1};
  glm::vec3 eye{0};
  bool orthographic = false;
  glm::vec3 viewDir{0, 0, -1}; // orthographic: direction the camera looks
  int width = 1, height = 1;   // framebuffer pixels
  // Pixel position (x right, y down); false when behind the eye.
  bool project(const glm::vec3& p, glm::vec2* px) const;
  // True when a surface point with normal n faces the camera.
  bool facing(const glm::vec3& p, const glm::vec3& n) const;
  // The projector of a camera drawn into a framebuffer (projection = the given matrix, e.g. shifted).
  static ScreenProjector from(const Camera& camera, const glm::mat4& projection, int width, int height);
};

// Distance in pixels from `p` to the segment a-b.
float distanceToSegment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b);

// The port whose arrow (its first half-edge) is nearest to `px` within `maxDistance` pixels, among ports
// whose face towards the camera; -1 when none.
int pickPort(const LayoutPipeline& pipeline, const MeshDisplay& display, const ScreenProjector& proj,
             const glm::vec2& px, float maxDistance);

// The candidate (among `ids`) whose 3D polyline passes nearest to `px` within `maxDistance`; -1 when none. With
// `display`, the parts of polylines on faces turned away from the camera (hidden behind the surface) are skipped.
int pickCandidate(const LayoutPipeline& pipeline, const std::vector<int>& ids, const ScreenProjector& proj,
                  const glm::vec2& px, float maxDistance, const MeshDisplay* display = nullptr);

// Picking takes what lies within this many window pixels of the cursor, or nothing.
constexpr float kPickRadiusPixels = 6.0f;

// Click versus drag: a press and release closer than this (framebuffer pixels, scaled by the UI scale) is a click.
constexpr float kClickSlopPixels = 4.0f;

} // namespace ql
