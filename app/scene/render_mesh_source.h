// Mesh sources accepted by `render` and `view`: a file, "default", or a procedural mesh by name
// ("gen:cube:N", "gen:large:QUADS", "gen:torus", "gen:blob:N", "gen:zigzag:N") for demos, tests and timing.
#pragma once
#include <string>

#include "algo/mesh/mesh.h"

namespace ql {

// Loads or generates the mesh named by `source`; throws InputError (one line) on a bad name or file.
Mesh loadMeshSource(const std::string& source);

// A short display name: the file name, "default", or the generator spec.
std::string meshSourceName(const std::string& source);

} // namespace ql
