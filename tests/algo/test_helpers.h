// Shared helpers of the algo tests: the folder of real meshes and listing its files.
#pragma once
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

namespace qltest {

// The real meshes folder (../shared/meshes of the project), or "" when absent.
inline std::string meshDir() {
  std::filesystem::path p(QL_MESH_DIR);
  return std::filesystem::is_directory(p) ? p.string() : std::string();
}

// Every closed *.obj mesh in the folder with at most maxFaces faces (estimated by file size when > 0), sorted.
inline std::vector<std::string> realMeshes(uintmax_t maxBytes = 0) {
  std::vector<std::string> out;
  std::string dir = meshDir();
  if (dir.empty()) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().extension() != ".obj") continue;
    if (maxBytes > 0 && e.file_size() > maxBytes) continue;
    out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

#define QL_SKIP_WITHOUT_MESHES()                                                                                       \
  if (qltest::meshDir().empty())                                                                                       \
  GTEST_SKIP() << "real meshes folder " << QL_MESH_DIR << " is absent: skipping the real-mesh test"

} // namespace qltest
