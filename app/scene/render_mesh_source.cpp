#include "app/scene/render_mesh_source.h"

#include <cstdlib>

#include "algo/core/error.h"
#include "algo/mesh/default_mesh.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"

namespace ql {
namespace {

int parseCount(const std::string& source, const std::string& text, int lo, int hi) {
  char* end = nullptr;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < lo || v > hi)
    throw InputError("mesh '" + source + "': '" + text + "' is not a number in " + std::to_string(lo) + ".." +
                     std::to_string(hi));
  return int(v);
}

} // namespace

Mesh loadMeshSource(const std::string& source) {
  if (source == "default") return defaultMesh();
  if (source.rfind("gen:", 0) != 0) return loadQuadMesh(source);
  const std::string spec = source.substr(4);
  const size_t colon = spec.find(':');
  const std::string kind = spec.substr(0, colon), arg = colon == std::string::npos ? "" : spec.substr(colon + 1);
  if (kind == "cube") return makeSubdividedCube(arg.empty() ? 8 : parseCount(source, arg, 1, 2000));
  if (kind == "large") return makeLargeCube(arg.empty() ? 1000000 : parseCount(source, arg, 6, 20000000));
  if (kind == "torus") return makeTorusWithDefects(TorusOptions());
  if (kind == "zigzag") {
    ZigzagOptions o;
    if (!arg.empty()) o.steps = parseCount(source, arg, 2, 8);
    return makeZigzag(o);
  }
  if (kind == "blob") {
    SpiralBlobOptions o;
    if (!arg.empty()) o.n = parseCount(source, arg, 3, 400);
    return makeSpiralBlob(o);
  }
  throw InputError("mesh '" + source +
                   "': unknown generator (gen:cube:N, gen:large:QUADS, gen:torus, gen:blob:N, gen:zigzag:N)");
}

std::string meshSourceName(const std::string& source) {
  if (source == "default") return defaultMeshName();
  if (source.rfind("gen:", 0) == 0) return source;
  size_t slash = source.find_last_of('/');
  return slash == std::string::npos ? source : source.substr(slash + 1);
}

} // namespace ql
