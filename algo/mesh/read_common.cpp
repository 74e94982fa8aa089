// The shared helpers of the mesh parsers: the one-line error, excerpts of file bytes, coordinates of a vertex line.
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "algo/core/error.h"
#include "algo/mesh/mesh_soup.h"

namespace ql {
namespace mesh_io_detail {

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw InputError(oneLine(name + ": " + what));
}

std::string excerpt(const char* b, const char* e) {
  std::string out;
  for (const char* p = b; p < e && out.size() < 24; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (e - b > 24) out += "...";
  return out;
}

void readPosition(const std::string& name, const std::vector<std::pair<const char*, const char*>>& tokens, size_t first,
                  long long vertex, int line, OpenMesh::Vec3d& p) {
  auto where = [&]() { return "vertex " + std::to_string(vertex) + " (line " + std::to_string(line) + ")"; };
  if (tokens.size() < first + 3)
    fail(name,
         where() + " has " + std::to_string(tokens.size() - first) + " coordinates, expected 3 (truncated file?)");
  for (size_t i = first; i < tokens.size(); ++i) {
    double value = 0;
    if (!parseDouble(tokens[i].first, tokens[i].second, value))
      fail(name, where() + ": '" + excerpt(tokens[i].first, tokens[i].second) + "' is not a number");
    if (!std::isfinite(value))
      fail(name, where() + " has a non-finite coordinate '" + excerpt(tokens[i].first, tokens[i].second) + "'");
    if (i < first + 3) p[static_cast<int>(i - first)] = value;
  }
}

} // namespace mesh_io_detail
} // namespace ql
