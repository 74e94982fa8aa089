// The built-in default mesh (procedural, made by the project's own code).
#pragma once
#include <string>

#include "algo/mesh/mesh.h"

namespace ql {

// The mesh that `quadlayout` opens with no file and that `solve default` uses.
Mesh defaultMesh();
// A short human name of the default mesh, for titles and reports.
std::string defaultMeshName();

} // namespace ql
