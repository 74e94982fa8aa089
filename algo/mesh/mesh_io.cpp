// Strict quad-mesh input: the format's parser (read_obj.cpp, read_off.cpp, read_ply.cpp, read_om.cpp) chosen by the
// file's extension turns the file into a polygon soup, mesh_soup.cpp validates the soup exactly and builds the
// ql::Mesh in file order.
#include "algo/mesh/mesh_io.h"

#include <cctype>
#include <filesystem>
#include <string>

#include "algo/core/error.h"
#include "algo/mesh/mesh_soup.h"
#include "util/file_util.h"

namespace ql {
namespace {

// The file's bytes; a file that cannot be read is bad input.
std::string readMeshFile(const std::string& path) {
  try {
    return readWholeFile(path);
  } catch (const FileError& e) {
    throw InputError(e.what());
  }
}

} // namespace

using namespace mesh_io_detail;

Mesh loadQuadMesh(const std::string& path, const LoadOptions& options) {
  std::string extension = std::filesystem::path(path).extension().string();
  for (char& ch : extension)
    ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  const std::string data = readMeshFile(path);
  if (data.empty()) fail(path, "empty file (no vertices or faces)");
  Soup soup;
  if (extension == ".obj")
    soup = parseObj(path, data);
  else if (extension == ".off")
    soup = parseOff(path, data);
  else if (extension == ".ply")
    soup = parsePly(path, data);
  else if (extension == ".om")
    soup = parseOm(path, data);
  else
    fail(path, "unsupported file type '" + extension + "' (expected .obj, .off, .ply or .om)");
  validateSoup(soup, path, options);
  return buildMesh(soup);
}

void validateQuadMesh(const Mesh& mesh, const std::string& name, const LoadOptions& options) {
  validateSoup(soupOfMesh(mesh, name), name, options);
}

} // namespace ql
