#include "app/scene/render_palette.h"

#include <algorithm>
#include <cmath>

namespace ql {
namespace {

glm::vec4 hex(uint32_t rgb) {
  return glm::vec4(float((rgb >> 16) & 255), float((rgb >> 8) & 255), float(rgb & 255), 255.0f) / 255.0f;
}

} // namespace

const std::vector<glm::vec4>& patchPalette() {
  static const std::vector<glm::vec4> palette = {
      hex(0x8ecae6), hex(0xffb703), hex(0x90be6d), hex(0xf4a3a8), hex(0xb8a1d9), hex(0xf9d77e),
      hex(0x7fc8b8), hex(0xf6a56f), hex(0xa3b9e8), hex(0xd4e09b), hex(0xe5a4cb), hex(0xc9b79c),
  };
  return palette;
}

std::vector<int> greedyColoring(const std::vector<std::vector<int>>& adjacency, int paletteSize) {
  const int n = int(adjacency.size());
  paletteSize = std::max(paletteSize, 1);
  std::vector<int> color(size_t(n), -1), used(size_t(paletteSize), 0);
  // Most-constrained first: nodes by decreasing degree (ties by index), which keeps neighbours distinct more often.
  std::vector<int> order(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i)
    order[size_t(i)] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return adjacency[size_t(a)].size() > adjacency[size_t(b)].size(); });
  std::vector<char> taken(static_cast<size_t>(paletteSize));
  for (int v : order) {
    std::fill(taken.begin(), taken.end(), 0);
    for (int u : adjacency[size_t(v)])
      if (u >= 0 && u < n && color[size_t(u)] >= 0) taken[size_t(color[size_t(u)])] = 1;
    int best = -1;
    for (int c = 0; c < paletteSize; ++c)
      if (!taken[size_t(c)] && (best < 0 || used[size_t(c)] < used[size_t(best)])) best = c;
    if (best < 0) best = v % paletteSize; // more neighbours than colours: a clash is unavoidable
    color[size_t(v)] = best;
    ++used[size_t(best)];
  }
  return color;
}

std::vector<std::vector<int>> patchAdjacency(const std::vector<int>& patchOfFace, int numPatches,
                                             const std::vector<std::vector<int>>& faceNeighbors) {
  std::vector<std::vector<int>> adj(size_t(std::max(numPatches, 0)));
  for (size_t f = 0; f < patchOfFace.size() && f < faceNeighbors.size(); ++f) {
    int a = patchOfFace[f];
    if (a < 0 || a >= numPatches) continue;
    for (int g : faceNeighbors[f]) {
      if (g < 0 || size_t(g) >= patchOfFace.size()) continue;
      int b = patchOfFace[size_t(g)];
      if (b >= 0 && b < numPatches && b != a) adj[size_t(a)].push_back(b);
    }
  }
  for (auto& list : adj) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return adj;
}

glm::vec4 valenceColor(int valence) {
  switch (valence) {
  case 3:
    return hex(0x2f6fd0);
  case 5:
    return hex(0xe04a3a);
  case 6:
    return hex(0x8e44ad);
  case 2:
    return hex(0x1f9e89);
  case 1:
    return hex(0x555555);
  default:
    return valence >= 7 ? hex(0xf0a020) : hex(0x777777);
  }
}

glm::vec4 rampColor(float t) {
  t = std::clamp(t, 0.0f, 1.0f);
  static const glm::vec3 stops[] = {{0.16f, 0.07f, 0.47f},
                                    {0.49f, 0.05f, 0.62f},
                                    {0.78f, 0.24f, 0.47f},
                                    {0.95f, 0.50f, 0.25f},
                                    {0.98f, 0.76f, 0.16f}};
  float x = t * 4.0f;
  int i = std::min(int(x), 3);
  float f = x - float(i);
  glm::vec3 c = stops[i] * (1.0f - f) + stops[i + 1] * f;
  return glm::vec4(c, 1.0f);
}

glm::vec4 pickedPortColor() {
  return glm::vec4(1.0f, 0.9f, 0.0f, 1);
}

} // namespace ql
