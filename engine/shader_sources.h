// GLSL sources of shaders/ embedded into the binary at build time (engine/embed_shaders.cmake).
#pragma once
#include <string>
#include <vector>

namespace ql {

// The text of shaders/<name> (e.g. "surface.frag"); throws std::runtime_error when no such shader was embedded.
const std::string& shaderSource(const std::string& name);

// Names of every embedded shader, sorted.
std::vector<std::string> shaderNames();

} // namespace ql
