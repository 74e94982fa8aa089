// The OBJ parser: "v" positions and "f" faces, other statements skipped or refused.
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "algo/mesh/mesh_soup.h"

namespace ql {
namespace mesh_io_detail {

namespace {

// Parses one OBJ face corner "a", "a/b", "a/b/c" or "a//c" into the position index a.
bool parseObjCorner(const char* b, const char* e, long long& index) {
  const char* slash = static_cast<const char*>(std::memchr(b, '/', static_cast<size_t>(e - b)));
  if (!slash) return parseInt(b, e, index);
  if (!parseInt(b, slash, index)) return false;
  const char* rest = slash + 1;
  const char* slash2 = static_cast<const char*>(std::memchr(rest, '/', static_cast<size_t>(e - rest)));
  long long unused = 0;
  if (!slash2) return parseInt(rest, e, unused); // a/b
  if (slash2 != rest && !parseInt(rest, slash2, unused)) return false;
  return parseInt(slash2 + 1, e, unused); // a/b/c or a//c
}

} // namespace

Soup parseObj(const std::string& name, const std::string& data) {
  Soup soup;
  LineReader lines(data);
  std::vector<std::pair<const char*, const char*>> tokens;
  const char *b = nullptr, *e = nullptr;
  while (lines.next(b, e)) {
    const char* hash = static_cast<const char*>(std::memchr(b, '#', static_cast<size_t>(e - b)));
    tokenize(b, hash ? hash : e, tokens);
    if (tokens.empty()) continue;
    const std::string keyword(tokens[0].first, tokens[0].second);
    if (keyword == "v") {
      OpenMesh::Vec3d p(0, 0, 0);
      readPosition(name, tokens, 1, static_cast<long long>(soup.points.size()), lines.line(), p);
      soup.points.push_back(p);
    } else if (keyword == "f") {
      const int face = soup.numFaces();
      for (size_t i = 1; i < tokens.size(); ++i) {
        long long index = 0;
        if (!parseObjCorner(tokens[i].first, tokens[i].second, index))
          fail(name, "face " + std::to_string(face) + " (line " + std::to_string(lines.line()) +
                         "): malformed vertex reference '" + excerpt(tokens[i].first, tokens[i].second) +
                         "' (truncated file?)");
        if (index == 0)
          fail(name, "face " + std::to_string(face) + " (line " + std::to_string(lines.line()) +
                         "): vertex index 0 is invalid (OBJ indices start at 1)");
        // Positive indices count from 1; negative ones count back from the last vertex read so far.
        soup.corners.push_back(index > 0 ? index - 1 : static_cast<long long>(soup.points.size()) + index);
      }
      soup.endFace(lines.line());
    } else if (keyword == "vt" || keyword == "vn" || keyword == "vp" || keyword == "g" || keyword == "o" ||
               keyword == "s" || keyword == "usemtl" || keyword == "mtllib") {
      continue;
    } else {
      fail(name, "line " + std::to_string(lines.line()) + ": unknown OBJ statement '" +
                     excerpt(tokens[0].first, tokens[0].second) + "' (not an OBJ file?)");
    }
  }
  return soup;
}

} // namespace mesh_io_detail
} // namespace ql
