// The OFF parser (ASCII, with the C, N, ST prefixes of the header): counts, positions, then faces.
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "algo/mesh/mesh_soup.h"

namespace ql {
namespace mesh_io_detail {

Soup parseOff(const std::string& name, const std::string& data) {
  Soup soup;
  LineReader lines(data);
  std::vector<std::pair<const char*, const char*>> tokens;
  const char *b = nullptr, *e = nullptr;
  // Next line with content, comments removed; false at the end of the file.
  auto nextContent = [&]() {
    while (lines.next(b, e)) {
      const char* hash = static_cast<const char*>(std::memchr(b, '#', static_cast<size_t>(e - b)));
      tokenize(b, hash ? hash : e, tokens);
      if (!tokens.empty()) return true;
    }
    return false;
  };
  if (!nextContent()) fail(name, "no OFF header (empty file)");
  const std::string header(tokens[0].first, tokens[0].second);
  const size_t offAt = header.size() >= 3 ? header.size() - 3 : 0;
  const std::string prefix = header.substr(0, offAt);
  const bool knownPrefix = prefix.empty() || prefix == "C" || prefix == "N" || prefix == "CN" || prefix == "ST" ||
                           prefix == "STC" || prefix == "STN" || prefix == "STCN";
  if (header.size() < 3 || header.compare(offAt, 3, "OFF") != 0 || !knownPrefix)
    fail(name, "line " + std::to_string(lines.line()) + ": not an OFF file (header '" +
                   excerpt(tokens[0].first, tokens[0].second) + "', expected 'OFF')");
  size_t first = 1;
  if (tokens.size() > 1 && std::string(tokens[1].first, tokens[1].second) == "BINARY")
    fail(name, "binary OFF files are not supported");
  if (tokens.size() == 1) {
    if (!nextContent()) fail(name, "the OFF header has no vertex and face counts (truncated file?)");
    first = 0;
  }
  long long numVertices = 0, numFaces = 0, numEdges = 0;
  if (tokens.size() < first + 2 || tokens.size() > first + 3 ||
      !parseInt(tokens[first].first, tokens[first].second, numVertices) ||
      !parseInt(tokens[first + 1].first, tokens[first + 1].second, numFaces) ||
      (tokens.size() == first + 3 && !parseInt(tokens[first + 2].first, tokens[first + 2].second, numEdges)))
    fail(name, "line " + std::to_string(lines.line()) + ": expected the counts 'vertices faces edges'");
  const long long bytes = static_cast<long long>(data.size());
  if (numVertices < 0 || numFaces < 0 || numEdges < 0)
    fail(name, "line " + std::to_string(lines.line()) + ": negative element count");
  if (numVertices > bytes || numFaces > bytes)
    fail(name, "the header declares " + std::to_string(numVertices) + " vertices and " + std::to_string(numFaces) +
                   " faces, more than a file of " + std::to_string(bytes) + " bytes can hold (truncated file?)");
  soup.points.reserve(static_cast<size_t>(numVertices));
  for (long long v = 0; v < numVertices; ++v) {
    if (!nextContent())
      fail(name, "the file ends after " + std::to_string(v) + " of " + std::to_string(numVertices) +
                     " vertices (truncated file?)");
    OpenMesh::Vec3d p(0, 0, 0);
    readPosition(name, tokens, 0, v, lines.line(), p);
    soup.points.push_back(p);
  }
  for (long long f = 0; f < numFaces; ++f) {
    if (!nextContent())
      fail(name,
           "the file ends after " + std::to_string(f) + " of " + std::to_string(numFaces) + " faces (truncated file?)");
    long long count = 0;
    if (!parseInt(tokens[0].first, tokens[0].second, count) || count < 0)
      fail(name, "face " + std::to_string(f) + " (line " + std::to_string(lines.line()) + "): '" +
                     excerpt(tokens[0].first, tokens[0].second) + "' is not a vertex count");
    if (static_cast<long long>(tokens.size()) - 1 < count)
      fail(name, "face " + std::to_string(f) + " (line " + std::to_string(lines.line()) + ") declares " +
                     std::to_string(count) + " vertices but lists " + std::to_string(tokens.size() - 1) +
                     " (truncated file?)");
    for (size_t i = 1; i < tokens.size(); ++i) {
      long long index = 0;
      double colour = 0;
      const bool isIndex = static_cast<long long>(i) <= count;
      if (isIndex ? !parseInt(tokens[i].first, tokens[i].second, index)
                  : !parseDouble(tokens[i].first, tokens[i].second, colour))
        fail(name, "face " + std::to_string(f) + " (line " + std::to_string(lines.line()) + "): '" +
                       excerpt(tokens[i].first, tokens[i].second) + "' is not a number");
      if (isIndex) soup.corners.push_back(index);
    }
    soup.endFace(lines.line());
  }
  if (nextContent())
    fail(name, "line " + std::to_string(lines.line()) + ": unexpected content after the last face (wrong counts?)");
  return soup;
}

} // namespace mesh_io_detail
} // namespace ql
