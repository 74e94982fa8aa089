// Reading quad meshes (OBJ, OFF, PLY and OpenMesh's binary .om, all with the project's own parsers) with the checks
// of ALGORITHM.md section 1.
#pragma once
#include <string>

#include "algo/mesh/mesh.h"

namespace ql {

struct LoadOptions {
  bool allowBoundary = true;   // accept meshes with a boundary (ALGORITHM.md 9); otherwise reject them
  bool allowComponents = true; // accept several connected components (laid out one by one); otherwise reject them
};

// Loads and validates a mesh; throws InputError with one line naming the element and the problem.
Mesh loadQuadMesh(const std::string& path, const LoadOptions& options = {});

// Validates an in-memory mesh with the same checks (used by the loader and by generators' tests).
void validateQuadMesh(const Mesh& mesh, const std::string& name, const LoadOptions& options = {});

} // namespace ql
