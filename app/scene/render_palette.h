// Colours of the figures: patch palette with greedy graph colouring, valence colours, an energy ramp.
#pragma once
#include <cstdint>
#include <glm/glm.hpp>
#include <vector>

namespace ql {

// The pastel patch palette (12 colours, distinct in hue and lightness).
const std::vector<glm::vec4>& patchPalette();

// Greedy colouring: colour index per node such that adjacent nodes differ (when the palette size allows),
// choosing among the free colours the one used least so far. adjacency[i] lists the neighbours of node i.
std::vector<int> greedyColoring(const std::vector<std::vector<int>>& adjacency, int paletteSize);

// Patch adjacency from a per-face patch label and face neighbours across edges (faceNeighbors[f]).
std::vector<std::vector<int>> patchAdjacency(const std::vector<int>& patchOfFace, int numPatches,
                                             const std::vector<std::vector<int>>& faceNeighbors);

// The colour of the picked port's marker (bright yellow), used for nothing else.
glm::vec4 pickedPortColor();

// Colour of an irregular vertex of the given valence (3 blue, 5 red, 6 purple, 2 teal, >= 7 amber).
glm::vec4 valenceColor(int valence);

// A plasma-like ramp (deep purple -> magenta -> orange -> amber) for t in [0, 1].
glm::vec4 rampColor(float t);

} // namespace ql
