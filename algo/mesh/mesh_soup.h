// Internal parts of the mesh loader (mesh_io.cpp), shared by the format parsers (read_obj.cpp, read_off.cpp,
// read_ply.cpp, read_om.cpp, read_common.cpp) and the soup checks (mesh_soup.cpp): the polygon soup a parser
// produces, the error helper and the token and number parsing. Not part of the library's interface.
#pragma once
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "algo/mesh/mesh.h"
#include "algo/mesh/mesh_io.h"

namespace ql {
namespace mesh_io_detail {

// Positions and polygons as the file lists them, before any check.
struct Soup {
  std::vector<OpenMesh::Vec3d> points;
  std::vector<int> faceStart{0};  // face f has the corners [faceStart[f], faceStart[f + 1])
  std::vector<long long> corners; // vertex index of each corner, 0-based (may be out of range until validated)
  std::vector<int> faceLine;      // file line of each face (empty when the format has no lines)
  int numFaces() const { return static_cast<int>(faceStart.size()) - 1; }
  void endFace(int line) {
    faceStart.push_back(static_cast<int>(corners.size()));
    if (line > 0) faceLine.push_back(line);
  }
};

// Makes a message one line long.
std::string oneLine(std::string s);

// Throws the InputError "<name>: <what>".
[[noreturn]] void fail(const std::string& name, const std::string& what);

// A short printable excerpt of raw file bytes for messages.
std::string excerpt(const char* b, const char* e);

inline bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Parses the whole token [b, e) as a floating-point number (overflow gives infinity).
inline bool parseDouble(const char* b, const char* e, double& out) {
  if (b < e && *b == '+') ++b;
  if (b == e || *b == '+') return false;
  const auto r = std::from_chars(b, e, out, std::chars_format::general);
  if (r.ptr != e) return false;
  if (r.ec == std::errc::result_out_of_range) {
    const std::string token(b, e);
    out = std::strtod(token.c_str(), nullptr);
    return true;
  }
  return r.ec == std::errc();
}

// Parses the whole token [b, e) as a decimal integer.
inline bool parseInt(const char* b, const char* e, long long& out) {
  if (b < e && *b == '+') ++b;
  if (b == e || *b == '+') return false;
  const auto r = std::from_chars(b, e, out);
  return r.ptr == e && r.ec == std::errc();
}

// Splits a line into whitespace-separated tokens.
inline void tokenize(const char* b, const char* e, std::vector<std::pair<const char*, const char*>>& tokens) {
  tokens.clear();
  const char* p = b;
  while (true) {
    while (p < e && isSpace(*p))
      ++p;
    if (p >= e) break;
    const char* start = p;
    while (p < e && !isSpace(*p))
      ++p;
    tokens.emplace_back(start, p);
  }
}

// Iterates the lines of a text buffer (without the line break), counting them from 1.
class LineReader {
public:
  LineReader(const std::string& data) : p_(data.data()), end_(data.data() + data.size()) {}
  bool next(const char*& b, const char*& e) {
    if (p_ >= end_) return false;
    b = p_;
    const void* nl = std::memchr(p_, '\n', static_cast<size_t>(end_ - p_));
    e = nl ? static_cast<const char*>(nl) : end_;
    p_ = nl ? e + 1 : end_;
    ++line_;
    return true;
  }
  int line() const { return line_; }

private:
  const char* p_;
  const char* end_;
  int line_ = 0;
};

// Reads three coordinates from tokens [first, end); extra numbers (w, colours) are allowed.
void readPosition(const std::string& name, const std::vector<std::pair<const char*, const char*>>& tokens, size_t first,
                  long long vertex, int line, OpenMesh::Vec3d& p);

// The parsers: the soup of a file's bytes, or an InputError naming the file, the element and the problem.
Soup parseObj(const std::string& name, const std::string& data);
Soup parseOff(const std::string& name, const std::string& data);
Soup parsePly(const std::string& name, const std::string& data);
Soup parseOm(const std::string& name, const std::string& data);

// Face lists of an OpenMesh mesh, walking each face loop with bounds checks (the connectivity may be corrupt).
Soup soupOfMesh(const Mesh& mesh, const std::string& name);

// Checks everything ALGORITHM.md section 1 asks for, exactly; the first offending element is named.
void validateSoup(const Soup& s, const std::string& name, const LoadOptions& options);

// Builds the mesh of a validated soup; face i and vertex i keep their file positions.
Mesh buildMesh(const Soup& s);

} // namespace mesh_io_detail
} // namespace ql
