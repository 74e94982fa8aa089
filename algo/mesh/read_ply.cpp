// The PLY parser: the header's elements and properties, then the body in ASCII or binary of either byte order.
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "algo/mesh/mesh_soup.h"

namespace ql {
namespace mesh_io_detail {

namespace {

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

} // namespace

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

} // namespace mesh_io_detail
} // namespace ql
