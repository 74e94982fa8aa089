#include "algo/mesh/default_mesh.h"

#include "algo/mesh/generators.h"

namespace ql {

// The spiral blob: eight corners whose initial separatrices wind round the surface, so the base complex is
// far finer than the optimal layout (the paper's "CubeBlob" situation).
Mesh defaultMesh() { return makeSpiralBlob(SpiralBlobOptions{}); }

std::string defaultMeshName() { return "default (spiral blob)"; }

} // namespace ql
