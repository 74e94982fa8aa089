// What the renderer draws: plain arrays (positions, index lists, colours), nothing of the algorithm.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace ql {

// Packs a colour with components in [0, 1] as RGBA8 (r in the lowest byte).
uint32_t packColor(const glm::vec4& c);
// Inverse of packColor.
glm::vec4 unpackColor(uint32_t c);

// Surface triangles with a per-vertex position in its quad's frame ((0,0), (1,0), (1,1), (0,1) at the
// corners), which the fragment shader turns into an anti-aliased quad wireframe without the diagonals.
struct SurfaceGeometry {
  std::vector<glm::vec3> positions; // one per face corner
  std::vector<glm::vec3> normals;   // smooth normals, same count
  std::vector<glm::vec2> corners;   // quad-frame coordinate, same count
  std::vector<uint32_t> triangles;  // 3 indices per triangle
  glm::vec3 boundsMin{0}, boundsMax{0};
  // Centre and radius of the bounding box's sphere.
  glm::vec3 center() const { return 0.5f * (boundsMin + boundsMax); }
  float radius() const { return 0.5f * glm::length(boundsMax - boundsMin); }
};

// Screen-space thick anti-aliased lines (segments as index pairs), drawn over the surface.
struct LineLayer {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> colors;   // one per position (packColor)
  std::vector<uint32_t> segments; // 2 indices per segment
  float widthPx = 3;              // full width in pixels (times the frame's pixel scale)
  float outlinePx = 0;            // dark rim inside the width (0: none)
  glm::vec4 outlineColor{0.05f, 0.05f, 0.08f, 1};
  float depthBias = 0; // world units the line is moved towards the eye, to stay over the surface
  // Appends a polyline with one colour.
  void addPolyline(const std::vector<glm::vec3>& points, uint32_t color);
};

// Round points (shaded discs with a rim).
struct PointLayer {
  std::vector<glm::vec3> positions;
  std::vector<uint32_t> colors;
  float radiusPx = 5;
  float outlinePx = 1;
  glm::vec4 outlineColor{0.08f, 0.08f, 0.1f, 1};
  float depthBias = 0;
};

// Arrows from tail to tip: a shaft and a triangular head in screen space.
struct ArrowLayer {
  std::vector<glm::vec3> tails, tips;
  std::vector<uint32_t> colors; // one per arrow
  float widthPx = 2.5f;         // shaft width (the head is about three times wider)
  float depthBias = 0;
};

// Everything drawn over the surface, in this order: lines, arrows, points.
struct Overlay {
  std::vector<LineLayer> lines;
  std::vector<ArrowLayer> arrows;
  std::vector<PointLayer> points;
};

enum class Shading { Flat, Smooth };

struct DrawStyle {
  Shading shading = Shading::Smooth; // flat (per-triangle normal) or smooth (vertex normals)
  bool showSurface = true;           // draw the surface
  bool wireframe = true;             // quad edges on the surface
  float wireWidthPx = 1.0f;          // wireframe width in pixels (times pixelScale)
  glm::vec4 wireColor{0.12f, 0.13f, 0.16f, 0.45f};
  glm::vec4 background{1, 1, 1, 1};   // clear colour (straight alpha)
  bool transparentBackground = false; // clear to alpha 0 (background ignored)
  float pixelScale = 1;               // multiplies every width and radius (HiDPI, screenshot resolution)
};

} // namespace ql
