#include "engine/scene.h"

#include <algorithm>

namespace ql {

uint32_t packColor(const glm::vec4& c) {
  auto byte = [](float v) { return uint32_t(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f); };
  return byte(c.r) | (byte(c.g) << 8) | (byte(c.b) << 16) | (byte(c.a) << 24);
}

glm::vec4 unpackColor(uint32_t c) {
  return glm::vec4(float(c & 255), float((c >> 8) & 255), float((c >> 16) & 255), float(c >> 24)) / 255.0f;
}

void LineLayer::addPolyline(const std::vector<glm::vec3>& points, uint32_t color) {
  if (points.size() < 2) return;
  uint32_t base = uint32_t(positions.size());
  for (const glm::vec3& p : points) {
    positions.push_back(p);
    colors.push_back(color);
  }
  for (uint32_t i = 0; i + 1 < points.size(); ++i) {
    segments.push_back(base + i);
    segments.push_back(base + i + 1);
  }
}

} // namespace ql
