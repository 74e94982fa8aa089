// Strict quad-mesh input: own parsers for OBJ, OFF, PLY and OM into a polygon soup, exact combinatorial
// validation of the soup, then the ql::Mesh built in file order with OpenMesh's add_face.
#include "algo/mesh/mesh_io.h"

#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "algo/core/error.h"
#include "util/file_util.h"

namespace ql {
namespace {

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
std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

// Throws the InputError "<name>: <what>".
[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw InputError(oneLine(name + ": " + what));
}

// A short printable excerpt of raw file bytes for messages.
std::string excerpt(const char* b, const char* e) {
  std::string out;
  for (const char* p = b; p < e && out.size() < 24; ++p) {
    const unsigned char c = static_cast<unsigned char>(*p);
    out += (c >= 32 && c < 127) ? static_cast<char>(c) : '?';
  }
  if (e - b > 24) out += "...";
  return out;
}

std::string faceLabel(const Soup& s, int f) {
  std::string label = "face " + std::to_string(f);
  if (f < static_cast<int>(s.faceLine.size())) label += " (line " + std::to_string(s.faceLine[f]) + ")";
  return label;
}

bool isSpace(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Parses the whole token [b, e) as a floating-point number (overflow gives infinity).
bool parseDouble(const char* b, const char* e, double& out) {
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
bool parseInt(const char* b, const char* e, long long& out) {
  if (b < e && *b == '+') ++b;
  if (b == e || *b == '+') return false;
  const auto r = std::from_chars(b, e, out);
  return r.ptr == e && r.ec == std::errc();
}

// Splits a line into whitespace-separated tokens.
void tokenize(const char* b, const char* e, std::vector<std::pair<const char*, const char*>>& tokens) {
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

// ---- OBJ ----------------------------------------------------------------------------------------------------------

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

// ---- OFF ----------------------------------------------------------------------------------------------------------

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

// ---- PLY ----------------------------------------------------------------------------------------------------------

enum class PlyType { None, Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };

PlyType plyType(const std::string& t) {
  if (t == "char" || t == "int8") return PlyType::Int8;
  if (t == "uchar" || t == "uint8") return PlyType::UInt8;
  if (t == "short" || t == "int16") return PlyType::Int16;
  if (t == "ushort" || t == "uint16") return PlyType::UInt16;
  if (t == "int" || t == "int32") return PlyType::Int32;
  if (t == "uint" || t == "uint32") return PlyType::UInt32;
  if (t == "float" || t == "float32") return PlyType::Float32;
  if (t == "double" || t == "float64") return PlyType::Float64;
  return PlyType::None;
}

int plySize(PlyType t) {
  switch (t) {
  case PlyType::Int8:
  case PlyType::UInt8:
    return 1;
  case PlyType::Int16:
  case PlyType::UInt16:
    return 2;
  case PlyType::Int32:
  case PlyType::UInt32:
  case PlyType::Float32:
    return 4;
  case PlyType::Float64:
    return 8;
  default:
    return 0;
  }
}

bool plyIsFloat(PlyType t) {
  return t == PlyType::Float32 || t == PlyType::Float64;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::None;      // value type (of the entries for a list)
  PlyType countType = PlyType::None; // None for a scalar property
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
};

// Reads the values of a PLY body one by one, ASCII or binary; fails with "truncated" at the end of the data.
class PlyValues {
public:
  PlyValues(const std::string& name, const char* b, const char* e, int format)
      : name_(name), p_(b), end_(e), format_(format) {}
  // Reads one value of type t of item `item` of element `element` (both only for messages).
  double read(PlyType t, const std::string& element, long long item) {
    if (format_ == 0) return readAscii(t, element, item);
    const int size = plySize(t);
    if (end_ - p_ < size) fail(name_, "the data ends in " + where(element, item) + " (truncated file?)");
    unsigned char raw[8];
    for (int i = 0; i < size; ++i)
      raw[i] = static_cast<unsigned char>(p_[format_ == 1 ? i : size - 1 - i]);
    p_ += size;
    switch (t) {
    case PlyType::Int8:
      return static_cast<int8_t>(raw[0]);
    case PlyType::UInt8:
      return raw[0];
    case PlyType::Int16:
      return static_cast<int16_t>(static_cast<uint16_t>(raw[0] | (raw[1] << 8)));
    case PlyType::UInt16:
      return static_cast<uint16_t>(raw[0] | (raw[1] << 8));
    case PlyType::Int32:
    case PlyType::UInt32:
    case PlyType::Float32: {
      const uint32_t u = static_cast<uint32_t>(raw[0]) | (static_cast<uint32_t>(raw[1]) << 8) |
                         (static_cast<uint32_t>(raw[2]) << 16) | (static_cast<uint32_t>(raw[3]) << 24);
      if (t == PlyType::Int32) return static_cast<int32_t>(u);
      if (t == PlyType::UInt32) return u;
      float f = 0;
      std::memcpy(&f, &u, 4);
      return f;
    }
    default: {
      uint64_t u = 0;
      for (int i = 7; i >= 0; --i)
        u = (u << 8) | raw[i];
      double d = 0;
      std::memcpy(&d, &u, 8);
      return d;
    }
    }
  }
  long long remaining() const { return end_ - p_; }
  // True when only whitespace (ASCII) or nothing (binary) is left.
  bool atEnd() {
    if (format_ == 0)
      while (p_ < end_ && (isSpace(*p_) || *p_ == '\n'))
        ++p_;
    return p_ >= end_;
  }

private:
  static std::string where(const std::string& element, long long item) { return element + " " + std::to_string(item); }
  double readAscii(PlyType t, const std::string& element, long long item) {
    while (p_ < end_ && (isSpace(*p_) || *p_ == '\n'))
      ++p_;
    if (p_ >= end_) fail(name_, "the data ends in " + where(element, item) + " (truncated file?)");
    const char* b = p_;
    while (p_ < end_ && !isSpace(*p_) && *p_ != '\n')
      ++p_;
    if (plyIsFloat(t)) {
      double d = 0;
      if (!parseDouble(b, p_, d)) fail(name_, where(element, item) + ": '" + excerpt(b, p_) + "' is not a number");
      return d;
    }
    long long i = 0;
    if (!parseInt(b, p_, i)) fail(name_, where(element, item) + ": '" + excerpt(b, p_) + "' is not an integer");
    return static_cast<double>(i);
  }

  const std::string& name_;
  const char* p_;
  const char* end_;
  int format_; // 0 ascii, 1 binary little endian, 2 binary big endian
};

Soup parsePly(const std::string& name, const std::string& data) {
  // Header: text lines up to "end_header".
  const char* const begin = data.data();
  const char* const end = begin + data.size();
  const char* p = begin;
  int line = 0, format = -1;
  std::vector<PlyElement> elements;
  std::vector<std::pair<const char*, const char*>> tokens;
  bool ended = false;
  while (p < end && !ended) {
    const char* b = p;
    const void* nl = std::memchr(p, '\n', static_cast<size_t>(end - p));
    const char* e = nl ? static_cast<const char*>(nl) : end;
    p = nl ? e + 1 : end;
    ++line;
    tokenize(b, e, tokens);
    const std::string where = "header line " + std::to_string(line);
    if (line == 1) {
      if (tokens.size() != 1 || std::string(tokens[0].first, tokens[0].second) != "ply")
        fail(name, "not a PLY file (it does not start with 'ply')");
      continue;
    }
    if (tokens.empty()) continue;
    const std::string keyword(tokens[0].first, tokens[0].second);
    std::vector<std::string> words;
    for (const auto& t : tokens)
      words.emplace_back(t.first, t.second);
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      ended = true;
    } else if (keyword == "format") {
      if (words.size() != 3 || words[2] != "1.0") fail(name, where + ": unsupported format line");
      if (words[1] == "ascii")
        format = 0;
      else if (words[1] == "binary_little_endian")
        format = 1;
      else if (words[1] == "binary_big_endian")
        format = 2;
      else
        fail(name,
             where + ": unknown PLY format '" + excerpt(words[1].data(), words[1].data() + words[1].size()) + "'");
    } else if (keyword == "element") {
      PlyElement element;
      if (words.size() != 3 || !parseInt(tokens[2].first, tokens[2].second, element.count) || element.count < 0)
        fail(name, where + ": malformed element line");
      element.name = words[1];
      elements.push_back(element);
    } else if (keyword == "property") {
      if (elements.empty()) fail(name, where + ": property before any element");
      PlyProperty property;
      if (words.size() == 5 && words[1] == "list") {
        property.countType = plyType(words[2]);
        property.type = plyType(words[3]);
        property.name = words[4];
        if (property.countType == PlyType::None || plyIsFloat(property.countType) || property.type == PlyType::None)
          fail(name, where + ": unsupported list property types");
      } else if (words.size() == 3) {
        property.type = plyType(words[1]);
        property.name = words[2];
        if (property.type == PlyType::None) fail(name, where + ": unknown property type");
      } else {
        fail(name, where + ": malformed property line");
      }
      elements.back().properties.push_back(property);
    } else {
      fail(name, where + ": unknown header keyword '" + excerpt(tokens[0].first, tokens[0].second) + "'");
    }
  }
  if (!ended) fail(name, "the PLY header has no 'end_header' (truncated file?)");
  if (format < 0) fail(name, "the PLY header has no format line");

  // Locate the vertex coordinates and the face index lists.
  const PlyElement* vertices = nullptr;
  const PlyElement* faces = nullptr;
  for (const PlyElement& el : elements) {
    if (el.name == "vertex") vertices = &el;
    if (el.name == "face") faces = &el;
  }
  if (!vertices || vertices->count == 0) fail(name, "no vertices (empty mesh)");
  if (!faces || faces->count == 0) fail(name, "no faces (empty mesh)");
  std::array<int, 3> xyz{-1, -1, -1};
  for (size_t i = 0; i < vertices->properties.size(); ++i) {
    const PlyProperty& pr = vertices->properties[i];
    const int axis = pr.name == "x" ? 0 : pr.name == "y" ? 1 : pr.name == "z" ? 2 : -1;
    if (axis >= 0 && pr.countType == PlyType::None) xyz[axis] = static_cast<int>(i);
  }
  if (xyz[0] < 0 || xyz[1] < 0 || xyz[2] < 0) fail(name, "the vertex element lacks one of the properties x, y, z");
  int indexProperty = -1;
  for (size_t i = 0; i < faces->properties.size(); ++i) {
    const PlyProperty& pr = faces->properties[i];
    if ((pr.name == "vertex_indices" || pr.name == "vertex_index") && pr.countType != PlyType::None)
      indexProperty = static_cast<int>(i);
  }
  if (indexProperty < 0) fail(name, "the face element has no 'vertex_indices' list");
  if (plyIsFloat(faces->properties[indexProperty].type)) fail(name, "the face vertex indices are not integers");

  // The body must be able to hold what the header declares (also bounds every allocation below).
  const long long bodyBytes = end - p;
  long long minimum = 0;
  for (const PlyElement& el : elements) {
    long long itemBytes = 0;
    for (const PlyProperty& pr : el.properties)
      itemBytes += format == 0 ? 2 : plySize(pr.countType == PlyType::None ? pr.type : pr.countType);
    if (el.count > bodyBytes)
      fail(name, "the header declares " + std::to_string(el.count) + " " + el.name +
                     " elements, but the data is only " + std::to_string(bodyBytes) + " bytes long (truncated file?)");
    minimum += el.count * itemBytes;
  }
  if (minimum > bodyBytes + (format == 0 ? 1 : 0))
    fail(name, "the data is " + std::to_string(bodyBytes) + " bytes long, shorter than the header declares (" +
                   std::to_string(minimum) + " bytes at least; truncated file?)");

  Soup soup;
  PlyValues values(name, p, end, format);
  for (const PlyElement& el : elements) {
    const bool isVertex = &el == vertices, isFace = &el == faces;
    if (isVertex) soup.points.reserve(static_cast<size_t>(el.count));
    for (long long item = 0; item < el.count; ++item) {
      OpenMesh::Vec3d point(0, 0, 0);
      for (size_t i = 0; i < el.properties.size(); ++i) {
        const PlyProperty& pr = el.properties[i];
        if (pr.countType == PlyType::None) {
          const double value = values.read(pr.type, el.name, item);
          if (isVertex) {
            for (int axis = 0; axis < 3; ++axis)
              if (xyz[axis] == static_cast<int>(i)) {
                if (!std::isfinite(value))
                  fail(name, "vertex " + std::to_string(item) + " has a non-finite coordinate");
                point[axis] = value;
              }
          }
          continue;
        }
        const double count = values.read(pr.countType, el.name, item);
        if (count < 0) fail(name, el.name + " " + std::to_string(item) + " has a negative list length");
        if (count > static_cast<double>(values.remaining()))
          fail(name, "the data ends in " + el.name + " " + std::to_string(item) + " (truncated file?)");
        const bool indices = isFace && static_cast<int>(i) == indexProperty;
        for (long long k = 0; k < static_cast<long long>(count); ++k) {
          const double value = values.read(pr.type, el.name, item);
          if (indices) soup.corners.push_back(static_cast<long long>(value));
        }
      }
      if (isVertex) soup.points.push_back(point);
      if (isFace) soup.endFace(0);
    }
  }
  if (!values.atEnd()) fail(name, "unexpected data after the last element (wrong counts in the header?)");
  return soup;
}

// ---- OM and in-memory meshes --------------------------------------------------------------------------------------

// Turns OpenMesh's messages off while alive (add_face prints to std::cerr when it refuses a face).
class OpenMeshSilencer {
public:
  OpenMeshSilencer() : err_(::omerr().is_enabled()), log_(::omlog().is_enabled()), out_(::omout().is_enabled()) {
    ::omerr().disable();
    ::omlog().disable();
    ::omout().disable();
  }
  ~OpenMeshSilencer() {
    if (err_) ::omerr().enable();
    if (log_) ::omlog().enable();
    if (out_) ::omout().enable();
  }

private:
  bool err_, log_, out_;
};

// Face lists of an OpenMesh mesh, walking each face loop with bounds checks (the connectivity may be corrupt).
Soup soupOfMesh(const Mesh& mesh, const std::string& name) {
  Soup soup;
  const int numHalfedges = static_cast<int>(mesh.n_halfedges());
  const int numVertices = static_cast<int>(mesh.n_vertices());
  soup.points.reserve(mesh.n_vertices());
  for (int v = 0; v < numVertices; ++v)
    soup.points.push_back(mesh.point(Mesh::VertexHandle(v)));
  soup.corners.reserve(4 * mesh.n_faces());
  for (int f = 0; f < static_cast<int>(mesh.n_faces()); ++f) {
    const Mesh::HalfedgeHandle h0 = mesh.halfedge_handle(Mesh::FaceHandle(f));
    Mesh::HalfedgeHandle h = h0;
    int steps = 0;
    do {
      if (h.idx() < 0 || h.idx() >= numHalfedges || ++steps > 64)
        fail(name, "face " + std::to_string(f) + " has a broken halfedge loop (corrupt mesh)");
      const int v = mesh.to_vertex_handle(h).idx();
      if (v < 0 || v >= numVertices)
        fail(name, "face " + std::to_string(f) + " refers to a vertex that does not exist");
      soup.corners.push_back(v);
      h = mesh.next_halfedge_handle(h);
    } while (h != h0);
    soup.endFace(0);
  }
  return soup;
}

// A little-endian reader over the bytes of an .om file; reading past the end fails as a truncated file.
class OmBytes {
public:
  OmBytes(const std::string& name, const std::string& data)
      : name_(name), p_(reinterpret_cast<const unsigned char*>(data.data())), end_(p_ + data.size()) {}
  uint64_t unsignedInt(int bytes) {
    need(static_cast<uint64_t>(bytes));
    uint64_t value = 0;
    for (int i = bytes - 1; i >= 0; --i)
      value = (value << 8) | p_[i];
    p_ += bytes;
    return value;
  }
  int64_t signedInt(int bytes) {
    const uint64_t u = unsignedInt(bytes);
    const int shift = 64 - 8 * bytes;
    return static_cast<int64_t>(u << shift) >> shift; // sign-extend
  }
  double real(int bytes) {
    const uint64_t u = unsignedInt(bytes);
    if (bytes == 4) {
      const uint32_t u32 = static_cast<uint32_t>(u);
      float f = 0;
      std::memcpy(&f, &u32, 4);
      return f;
    }
    double d = 0;
    std::memcpy(&d, &u, 8);
    return d;
  }
  void skip(uint64_t bytes) {
    need(bytes);
    p_ += bytes;
  }
  bool atEnd() const { return p_ >= end_; }
  // Fails unless at least `bytes` bytes are left.
  void need(uint64_t bytes) const {
    if (static_cast<uint64_t>(end_ - p_) < bytes) fail(name_, "the .om data ends early (truncated file?)");
  }
  const std::string& name_;
  const unsigned char* p_;
  const unsigned char* end_;
};

constexpr int omVersion(int major, int minor) {
  return (major & 0x07) << 5 | (minor & 0x1f);
}

// Reads OpenMesh's binary .om format (versions up to 2.2, as OpenMesh 9 writes it) without OpenMesh's reader,
// which asserts on corrupt input: positions, and faces either as vertex lists (1.x) or halfedge loops (2.x).
Soup parseOm(const std::string& name, const std::string& data) {
  // Header: "OM", mesh kind, version, then the vertex, face and edge counts.
  if (data.size() < 16 || data[0] != 'O' || data[1] != 'M')
    fail(name, "not an OpenMesh .om file (missing 'OM' header)");
  const char kind = data[2];
  if (kind != 'T' && kind != 'Q' && kind != 'P') fail(name, "unknown .om mesh kind (corrupt file?)");
  const int version = static_cast<unsigned char>(data[3]);
  if (version > omVersion(2, 2))
    fail(name, "the file uses .om version " + std::to_string(version >> 5) + "." + std::to_string(version & 0x1f) +
                   "; versions up to 2.2 are supported");
  OmBytes in(name, data);
  in.skip(4);
  const uint64_t numVertices = in.unsignedInt(4), numFaces = in.unsignedInt(4), numEdges = in.unsignedInt(4);
  if (numVertices == 0) fail(name, "no vertices (empty mesh)");
  if (numFaces == 0) fail(name, "no faces (empty mesh)");
  // Each vertex stores at least a float position, each face and edge at least one byte.
  if (12 * numVertices + numFaces + numEdges > data.size())
    fail(name, "the header declares " + std::to_string(numVertices) + " vertices and " + std::to_string(numFaces) +
                   " faces, more than a file of " + std::to_string(data.size()) + " bytes holds (truncated file?)");

  Soup soup; // positions, and the faces of a 1.x file
  bool positions = false;
  std::vector<int64_t> faceHalfedge, to, next, face; // 2.x topology
  auto unsupported = [&](const char* what) { fail(name, std::string("unsupported .om chunk: ") + what); };
  while (!in.atEnd()) {
    const uint64_t header = in.unsignedInt(2);
    const int entity = (header >> 2) & 7, type = (header >> 5) & 15, dim = ((header >> 11) & 7) + 1;
    const int bits = (header >> 14) & 3, intBytes = 1 << bits;
    if ((header >> 1) & 1) in.skip(in.unsignedInt(1)); // property name
    if (entity == 7) break;                            // sentinel
    uint64_t count = 0;
    switch (entity) {
    case 0:
      count = numVertices;
      break;
    case 1:
      count = 1;
      break;
    case 2:
      count = numFaces;
      break;
    case 4:
      count = numEdges;
      break;
    case 6:
      count = 2 * numEdges;
      break;
    default:
      fail(name, "unknown .om chunk entity (corrupt file?)");
    }
    if (type == 6) { // custom property: its type name (from 2.2 on), then a sized block
      if (version > omVersion(2, 1)) in.skip(in.unsignedInt(1));
      in.skip(in.unsignedInt(4));
      continue;
    }
    if (type == 3) { // status flags, an unsigned int each
      if (entity == 1) unsupported("mesh status");
      in.skip(4 * count);
      continue;
    }
    if (entity == 0 && (type == 0 || type == 1)) { // positions or normals: 3 floats or doubles
      if (dim != 3 || bits > 1) unsupported("vertex vector encoding");
      if (type == 1) {
        in.skip(count * 3 * (bits ? 8 : 4));
        continue;
      }
      in.need(count * 3 * (bits ? 8 : 4));
      soup.points.assign(count, OpenMesh::Vec3d(0, 0, 0));
      for (uint64_t v = 0; v < count; ++v)
        for (int k = 0; k < 3; ++k)
          soup.points[v][k] = in.real(bits ? 8 : 4);
      positions = true;
    } else if ((entity == 0 || entity == 6) && type == 2) { // texture coordinates: 2 floats
      in.skip(count * 8);
    } else if ((entity == 0 || entity == 2) && type == 4) { // colours: 3 bytes
      in.skip(count * 3);
    } else if (entity == 2 && type == 1) { // face normals
      if (dim != 3 || bits > 1) unsupported("face normal encoding");
      in.skip(count * 3 * (bits ? 8 : 4));
    } else if (entity == 0 && type == 7) { // vertex -> outgoing halfedge
      in.skip(count * intBytes);
    } else if (entity == 2 && type == 7 && version < omVersion(2, 0)) { // faces as vertex lists
      soup.corners.clear();
      soup.faceStart.assign(1, 0);
      for (uint64_t f = 0; f < count; ++f) {
        const uint64_t corners = kind == 'P' ? in.unsignedInt(2) : kind == 'Q' ? 4 : 3;
        for (uint64_t k = 0; k < corners; ++k)
          soup.corners.push_back(static_cast<long long>(in.unsignedInt(intBytes)));
        soup.endFace(0);
      }
    } else if (entity == 2 && type == 7) { // face -> halfedge
      in.need(count * intBytes);
      faceHalfedge.resize(count);
      for (uint64_t f = 0; f < count; ++f)
        faceHalfedge[f] = in.signedInt(intBytes);
    } else if (entity == 6 && type == 7) { // per edge: next, to, face of both halfedges
      in.need(count * 3 * intBytes);
      to.resize(count);
      next.resize(count);
      face.resize(count);
      for (uint64_t h = 0; h < count; ++h) {
        next[h] = in.signedInt(intBytes);
        to[h] = in.signedInt(intBytes);
        face[h] = in.signedInt(intBytes);
      }
    } else {
      unsupported("unknown entity/type combination");
    }
  }
  if (!positions) fail(name, "the .om file has no vertex positions");
  if (version < omVersion(2, 0)) {
    if (soup.numFaces() == 0) fail(name, "no faces (the .om file has no face chunk)");
    return soup;
  }
  if (faceHalfedge.empty() || to.empty()) fail(name, "the .om file lacks its face or halfedge topology");
  // Format 2.x: walk each face's halfedge loop, every index checked.
  const int64_t numHalfedges = static_cast<int64_t>(to.size());
  for (int f = 0; f < static_cast<int>(faceHalfedge.size()); ++f) {
    const int64_t h0 = faceHalfedge[f];
    int64_t h = h0;
    int steps = 0;
    do {
      if (h < 0 || h >= numHalfedges || face[h] != f || ++steps > 64)
        fail(name, "face " + std::to_string(f) + " has a broken halfedge loop (corrupt file)");
      soup.corners.push_back(to[h]);
      h = next[h];
    } while (h != h0);
    soup.endFace(0);
  }
  return soup;
}

// ---- validation and construction ----------------------------------------------------------------------------------

std::string polygonName(long long count) {
  if (count == 3) return "a triangle (3 vertices)";
  if (count == 5) return "a pentagon (5 vertices)";
  if (count == 6) return "a hexagon (6 vertices)";
  if (count < 3) return "a degenerate polygon with " + std::to_string(count) + " vertices (truncated file?)";
  return "a polygon with " + std::to_string(count) + " vertices";
}

// Checks everything ALGORITHM.md section 1 asks for, exactly; the first offending element is named.
void validateSoup(const Soup& s, const std::string& name, const LoadOptions& options) {
  const long long numVertices = static_cast<long long>(s.points.size());
  const int numFaces = s.numFaces();
  if (numVertices == 0) fail(name, "no vertices (empty mesh)");
  if (numFaces == 0) fail(name, "no faces (empty mesh)");
  if (numVertices > INT_MAX / 8 || numFaces > INT_MAX / 8) fail(name, "too many elements");
  for (long long v = 0; v < numVertices; ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(s.points[v][k])) fail(name, "vertex " + std::to_string(v) + " has a non-finite coordinate");

  // Each face on its own: indices in range, four corners, no repeated vertex.
  for (int f = 0; f < numFaces; ++f) {
    const int b = s.faceStart[f], e = s.faceStart[f + 1];
    for (int i = b; i < e; ++i)
      if (s.corners[i] < 0 || s.corners[i] >= numVertices)
        fail(name, faceLabel(s, f) + " refers to vertex " + std::to_string(s.corners[i]) +
                       ", which does not exist (the mesh has " + std::to_string(numVertices) +
                       " vertices, counted from 0)");
    if (e - b != 4) fail(name, faceLabel(s, f) + " is " + polygonName(e - b) + "; only quads are supported");
    for (int i = b; i < e; ++i)
      for (int j = i + 1; j < e; ++j)
        if (s.corners[i] == s.corners[j])
          fail(name, faceLabel(s, f) + " is degenerate: vertex " + std::to_string(s.corners[i]) + " appears twice");
  }
  // From here on every face is a quad: corner (halfedge) h = 4 f + k runs from c[h] to c[nextCorner(h)].
  const int numCorners = 4 * numFaces;
  std::vector<int> c(static_cast<size_t>(numCorners));
  for (int h = 0; h < numCorners; ++h)
    c[h] = static_cast<int>(s.corners[h]);
  auto nextCorner = [](int h) { return (h & ~3) | ((h + 1) & 3); };
  auto prevCorner = [](int h) { return (h & ~3) | ((h + 3) & 3); };

  std::vector<int> degree(static_cast<size_t>(numVertices) + 1, 0);
  for (int h = 0; h < numCorners; ++h)
    ++degree[c[h]];
  for (long long v = 0; v < numVertices; ++v)
    if (degree[v] == 0) fail(name, "vertex " + std::to_string(v) + " is not used by any face (unreferenced vertex)");

  // Edges: bucket the halfedges by their smaller endpoint, then order each bucket by the larger endpoint
  // (file order within an edge), so the halfedges of one undirected edge are adjacent.
  auto lowEnd = [&](int h) { return std::min(c[h], c[nextCorner(h)]); };
  auto highEnd = [&](int h) { return std::max(c[h], c[nextCorner(h)]); };
  std::vector<int> bucketStart(static_cast<size_t>(numVertices) + 1, 0);
  for (int h = 0; h < numCorners; ++h)
    ++bucketStart[lowEnd(h) + 1];
  for (long long v = 0; v < numVertices; ++v)
    bucketStart[v + 1] += bucketStart[v];
  std::vector<int> byEdge(static_cast<size_t>(numCorners));
  {
    std::vector<int> cursor(bucketStart.begin(), bucketStart.end() - 1);
    for (int h = 0; h < numCorners; ++h)
      byEdge[cursor[lowEnd(h)]++] = h;
  }
  std::vector<int> mate(static_cast<size_t>(numCorners), -1); // the other halfedge of the edge, -1 on a boundary
  int thirdFace = INT_MAX, thirdLow = -1, thirdHigh = -1;
  for (long long v = 0; v < numVertices; ++v) {
    const auto first = byEdge.begin() + bucketStart[v], last = byEdge.begin() + bucketStart[v + 1];
    std::sort(first, last, [&](int x, int y) { return std::make_pair(highEnd(x), x) < std::make_pair(highEnd(y), y); });
    for (auto i = first; i != last;) {
      auto j = i;
      while (j != last && highEnd(*j) == highEnd(*i))
        ++j;
      if (j - i >= 3 && i[2] / 4 < thirdFace) {
        thirdFace = i[2] / 4;
        thirdLow = static_cast<int>(v);
        thirdHigh = highEnd(*i);
      }
      if (j - i == 2) {
        mate[i[0]] = i[1];
        mate[i[1]] = i[0];
      }
      i = j;
    }
  }
  if (thirdFace != INT_MAX)
    fail(name, faceLabel(s, thirdFace) + " is the third face on the edge between vertex " + std::to_string(thirdLow) +
                   " and vertex " + std::to_string(thirdHigh) + " (non-manifold edge)");
  byEdge = std::vector<int>();
  bucketStart = std::vector<int>();

  // Vertices: the corners at a vertex, linked across shared edges, must form one fan (a disk or a half-disk).
  std::vector<int> vertexStart(static_cast<size_t>(numVertices) + 1, 0);
  for (long long v = 0; v < numVertices; ++v)
    vertexStart[v + 1] = vertexStart[v] + degree[v];
  std::vector<int> fill(vertexStart.begin(), vertexStart.end() - 1);
  std::vector<int> cornersAt(static_cast<size_t>(numCorners));
  for (int h = 0; h < numCorners; ++h)
    cornersAt[fill[c[h]]++] = h;
  std::vector<char> seen(static_cast<size_t>(numCorners), 0);
  std::vector<int> stack;
  // The corner at vertex v of the face on the other side of halfedge h (h has v as one end), or -1.
  auto acrossAt = [&](int h, int v) {
    const int g = mate[h];
    if (g < 0) return -1;
    return c[g] == v ? g : nextCorner(g);
  };
  for (long long v = 0; v < numVertices; ++v) {
    int fans = 0;
    for (int i = vertexStart[v]; i < vertexStart[v + 1]; ++i) {
      if (seen[cornersAt[i]]) continue;
      ++fans;
      stack.assign(1, cornersAt[i]);
      seen[cornersAt[i]] = 1;
      while (!stack.empty()) {
        const int h = stack.back();
        stack.pop_back();
        for (int g : {acrossAt(h, static_cast<int>(v)), acrossAt(prevCorner(h), static_cast<int>(v))})
          if (g >= 0 && !seen[g]) {
            seen[g] = 1;
            stack.push_back(g);
          }
      }
    }
    if (fans > 1)
      fail(name, "vertex " + std::to_string(v) + " is non-manifold: its faces form " + std::to_string(fans) +
                     " separate fans instead of one disk");
  }

  // Components and orientation: a face flips relative to a neighbour whose shared edge runs the same way.
  std::vector<int> component(static_cast<size_t>(numFaces), -1);
  std::vector<char> parity(static_cast<size_t>(numFaces), 0);
  int numComponents = 0, secondComponentFace = -1, conflictFace = -1;
  std::vector<int> queue;
  for (int f0 = 0; f0 < numFaces; ++f0) {
    if (component[f0] >= 0) continue;
    if (numComponents == 1) secondComponentFace = f0;
    component[f0] = numComponents;
    queue.assign(1, f0);
    for (size_t qi = 0; qi < queue.size(); ++qi) {
      const int f = queue[qi];
      for (int k = 0; k < 4; ++k) {
        const int h = 4 * f + k, g = mate[h];
        if (g < 0) continue;
        const int fg = g / 4;
        const char want = static_cast<char>(parity[f] ^ (c[g] == c[h] ? 1 : 0));
        if (component[fg] < 0) {
          component[fg] = numComponents;
          parity[fg] = want;
          queue.push_back(fg);
        } else if (parity[fg] != want && conflictFace < 0) {
          conflictFace = std::max(f, fg);
        }
      }
    }
    ++numComponents;
  }
  if (numComponents > 1 && !options.allowComponents)
    fail(name, "the mesh has " + std::to_string(numComponents) + " connected components (" +
                   faceLabel(s, secondComponentFace) + " is not connected to face 0)");
  if (conflictFace >= 0)
    fail(name,
         "the mesh is not orientable (the face orientations cannot agree around " + faceLabel(s, conflictFace) + ")");
  const long long flippedCount = std::count(parity.begin(), parity.end(), 1);
  if (flippedCount > 0) {
    // Name the smaller orientation class as the flipped one (ties: the class without face 0).
    const char flipped = flippedCount <= numFaces - flippedCount ? 1 : 0;
    for (int f = 0; f < numFaces; ++f) {
      if (parity[f] != flipped) continue;
      for (int k = 0; k < 4; ++k) {
        const int h = 4 * f + k, g = mate[h];
        if (g >= 0 && c[g] == c[h])
          fail(name, faceLabel(s, f) + " is flipped: its edge from vertex " + std::to_string(c[h]) + " to vertex " +
                         std::to_string(c[nextCorner(h)]) + " runs the same way as in neighbouring face " +
                         std::to_string(g / 4) + " (inconsistent orientation)");
      }
    }
  }

  if (!options.allowBoundary) {
    int boundaryVertex = INT_MAX;
    for (int h = 0; h < numCorners; ++h)
      if (mate[h] < 0) boundaryVertex = std::min({boundaryVertex, c[h], c[nextCorner(h)]});
    if (boundaryVertex != INT_MAX)
      fail(name, "the mesh is open (boundary at vertex " + std::to_string(boundaryVertex) +
                     ") and only closed meshes are accepted here");
  }
}

// Builds the mesh of a validated soup; face i and vertex i keep their file positions.
Mesh buildMesh(const Soup& s) {
  Mesh mesh;
  const int numFaces = s.numFaces();
  mesh.reserve(s.points.size(), 2 * static_cast<size_t>(numFaces) + s.points.size(), static_cast<size_t>(numFaces));
  for (const OpenMesh::Vec3d& p : s.points)
    mesh.add_vertex(p);
  OpenMeshSilencer silence;
  std::array<Mesh::VertexHandle, 4> quad;
  for (int f = 0; f < numFaces; ++f) {
    for (int k = 0; k < 4; ++k)
      quad[k] = Mesh::VertexHandle(static_cast<int>(s.corners[4 * f + k]));
    const Mesh::FaceHandle fh = mesh.add_face(quad.data(), 4);
    QL_ASSERT(fh.is_valid() && fh.idx() == f, "OpenMesh refused validated face " + std::to_string(f));
  }
  return mesh;
}

// The file's bytes; a file that cannot be read is bad input.
std::string readMeshFile(const std::string& path) {
  try {
    return readWholeFile(path);
  } catch (const FileError& e) {
    throw InputError(e.what());
  }
}

} // namespace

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
