// Seeded fuzz cases for the mesh loaders: a polygon soup of a small generated mesh, structural mutations of the
// soup (bad indices, non-finite and huge coordinates, duplicated, reversed and extra faces), writers for OBJ, OFF,
// PLY (ascii, binary little and big endian) and OM, and byte mutations of the written file (flipped bits,
// truncation, inserted, deleted and repeated bytes, overwritten words). Every choice comes from one 32-bit seed.
#pragma once
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <iterator>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "algo/mesh/mesh.h"

namespace qlfuzz {

// Positions and polygons, 0-based; indices may be out of range on purpose.
struct Soup {
  std::vector<std::array<double, 3>> points;
  std::vector<std::vector<long long>> faces;
};

inline Soup soupOf(const ql::Mesh& mesh) {
  Soup s;
  for (auto v : mesh.vertices())
    s.points.push_back({mesh.point(v)[0], mesh.point(v)[1], mesh.point(v)[2]});
  for (auto f : mesh.faces()) {
    s.faces.emplace_back();
    for (auto v : mesh.fv_range(f))
      s.faces.back().push_back(v.idx());
  }
  return s;
}

enum class Format { Obj, Off, PlyAscii, PlyLittle, PlyBig, Om };

inline const char* formatName(Format f) {
  switch (f) {
  case Format::Obj:
    return "obj";
  case Format::Off:
    return "off";
  case Format::PlyAscii:
    return "ply ascii";
  case Format::PlyLittle:
    return "ply binary_little_endian";
  case Format::PlyBig:
    return "ply binary_big_endian";
  default:
    return "om";
  }
}

inline const char* extensionOf(Format f) {
  return f == Format::Obj ? ".obj" : f == Format::Off ? ".off" : f == Format::Om ? ".om" : ".ply";
}

// Random choices from raw mt19937 words (the same on every platform, unlike the standard distributions).
class Dice {
public:
  explicit Dice(uint32_t seed) : engine_(seed) {}
  uint32_t word() { return static_cast<uint32_t>(engine_()); }
  // A number in [0, n) for n > 0.
  size_t below(size_t n) { return n == 0 ? 0 : static_cast<size_t>(word() % n); }
  bool chance(int percent) { return below(100) < static_cast<size_t>(percent); }

private:
  std::mt19937 engine_;
};

// A value that breaks a vertex index: out of range either way, at the 32-bit limits, or far beyond them.
inline long long badIndex(Dice& dice, long long numVertices) {
  const long long values[] = {numVertices,  numVertices + 1, -1,           -numVertices - 1, 2147483647LL,
                              2147483648LL, -2147483648LL,   4294967295LL, 1LL << 40,        9000000000000000000LL};
  return values[dice.below(std::size(values))];
}

// A coordinate that is not finite, at the limits of float or double, or denormal.
inline double badCoordinate(Dice& dice) {
  const double values[] = {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           1e308,
                           -1.7e308,
                           1e300,
                           3.4e38,
                           -3.4e38,
                           1e-320,
                           1e20};
  return values[dice.below(std::size(values))];
}

// Applies one structural mutation (or none) to the soup; returns its name for messages.
inline std::string mutateSoup(Soup& s, Dice& dice) {
  if (s.faces.empty() || s.points.empty()) return "unchanged (nothing left to mutate)";
  const long long n = static_cast<long long>(s.points.size());
  const size_t numFaces = s.faces.size();
  auto anyFace = [&]() -> std::vector<long long>& { return s.faces[dice.below(s.faces.size())]; };
  auto newPoint = [&](double dx) {
    const auto& p = s.points[dice.below(s.points.size())];
    s.points.push_back({p[0] + dx, p[1] + 0.5, p[2] - dx});
    return static_cast<long long>(s.points.size()) - 1;
  };
  switch (dice.below(21)) {
  case 0:
    return "unchanged";
  case 1: {
    auto& f = anyFace();
    f[dice.below(f.size())] = badIndex(dice, n);
    return "bad index";
  }
  case 2: {
    s.points[dice.below(s.points.size())][dice.below(3)] = badCoordinate(dice);
    return "bad coordinate";
  }
  case 3: {
    const double scale = dice.chance(50) ? 1e300 : 1e-300;
    for (auto& p : s.points)
      for (double& c : p)
        c *= scale;
    return "every coordinate scaled by " + std::string(scale > 1 ? "1e300" : "1e-300");
  }
  case 4:
    s.faces.push_back(anyFace());
    return "duplicated face";
  case 5: {
    auto& f = anyFace();
    std::reverse(f.begin(), f.end());
    return "reversed face";
  }
  case 6: {
    std::vector<long long> f = anyFace();
    std::reverse(f.begin(), f.end());
    s.faces.push_back(f);
    return "duplicated reversed face";
  }
  case 7: { // a third face on an existing edge
    const auto f = anyFace();
    const size_t k = dice.below(f.size());
    const long long a = f[k], b = f[(k + 1) % f.size()];
    s.faces.push_back({b, a, newPoint(0.3), newPoint(0.6)});
    return "third face on an edge";
  }
  case 8: { // a face touching the mesh at one vertex only
    const long long v = anyFace()[0];
    s.faces.push_back({v, newPoint(0.2), newPoint(0.4), newPoint(0.7)});
    return "face pinned at one vertex";
  }
  case 9: { // an isolated quad: a second component with a boundary and no irregular vertex
    const long long a = newPoint(5), b = newPoint(6), c = newPoint(7), d = newPoint(8);
    s.faces.push_back({a, b, c, d});
    return "isolated quad";
  }
  case 10:
    if (numFaces > 1) s.faces.erase(s.faces.begin() + static_cast<long>(dice.below(numFaces)));
    return "removed face";
  case 11:
    newPoint(1);
    return "unreferenced vertex";
  case 12: {
    auto& f = anyFace();
    if (dice.chance(50))
      f.pop_back();
    else
      f.push_back(f[0] == 0 ? 1 : 0);
    return "face with 3 or 5 corners";
  }
  case 13: {
    auto& f = anyFace();
    f[1] = f.back();
    return "repeated corner";
  }
  case 14: {
    auto& f = anyFace();
    std::swap(f[0], f[1]);
    return "bow-tie face";
  }
  case 15: { // two vertices merged: every use of b becomes a
    const long long a = static_cast<long long>(dice.below(s.points.size())),
                    b = static_cast<long long>(dice.below(s.points.size()));
    for (auto& f : s.faces)
      for (long long& c : f)
        if (c == b) c = a;
    return "merged vertices";
  }
  case 16: {
    for (size_t i = s.faces.size(); i > 1; --i)
      std::swap(s.faces[i - 1], s.faces[dice.below(i)]);
    return "shuffled faces";
  }
  case 17: { // several holes, which may pinch a vertex or cut the mesh apart
    const size_t holes = 2 + dice.below(5);
    for (size_t i = 0; i < holes && s.faces.size() > 1; ++i)
      s.faces.erase(s.faces.begin() + static_cast<long>(dice.below(s.faces.size())));
    return std::to_string(holes) + " removed faces";
  }
  case 18:
    for (auto& p : s.points)
      p = {0, 0, 0};
    return "every vertex at the origin";
  case 19: {
    s.points[dice.below(s.points.size())] = s.points[dice.below(s.points.size())];
    return "two vertices at one position";
  }
  default:
    s.faces.clear();
    return "no faces";
  }
}

inline std::string number(double d) {
  std::ostringstream out;
  out.precision(17);
  out << d;
  return out.str();
}

inline std::string writeObj(const Soup& s, Dice& dice) {
  std::string out = "# fuzz case\n";
  for (const auto& p : s.points)
    out += "v " + number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
  const int form = static_cast<int>(dice.below(4)); // a, a/b, a//c, negative (relative) indices
  if (form == 1) out += "vt 0 0\n";
  if (form == 2) out += "vn 0 0 1\n";
  const long long n = static_cast<long long>(s.points.size());
  for (const auto& f : s.faces) {
    out += "f";
    for (long long v : f) {
      const long long index = form == 3 && v >= 0 && v < n ? v - n : v + 1;
      out += " " + std::to_string(index) + (form == 1 ? "/1" : form == 2 ? "//1" : "");
    }
    out += "\n";
  }
  return out;
}

// The points ("x y z") and faces ("n v0 v1 ...") lines that OFF and ascii PLY share.
inline void appendAsciiPointsAndFaces(const Soup& s, std::string& out) {
  for (const auto& p : s.points)
    out += number(p[0]) + " " + number(p[1]) + " " + number(p[2]) + "\n";
  for (const auto& f : s.faces) {
    out += std::to_string(f.size());
    for (long long v : f)
      out += " " + std::to_string(v);
    out += "\n";
  }
}

inline std::string writeOff(const Soup& s) {
  std::string out = "OFF\n" + std::to_string(s.points.size()) + " " + std::to_string(s.faces.size()) + " 0\n";
  appendAsciiPointsAndFaces(s, out);
  return out;
}

// PLY with float or double coordinates and uchar counts of int or uint indices (chosen by the dice).
inline std::string writePly(const Soup& s, Format format, Dice& dice) {
  const bool doubles = dice.chance(50), unsignedIndices = dice.chance(30);
  std::string out = "ply\nformat ";
  out += format == Format::PlyAscii    ? "ascii"
         : format == Format::PlyLittle ? "binary_little_endian"
                                       : "binary_big_endian";
  out += " 1.0\nelement vertex " + std::to_string(s.points.size()) + "\n";
  for (const char* axis : {"x", "y", "z"})
    out += std::string("property ") + (doubles ? "double " : "float ") + axis + "\n";
  out += "element face " + std::to_string(s.faces.size()) + "\n";
  out += std::string("property list uchar ") + (unsignedIndices ? "uint" : "int") + " vertex_indices\nend_header\n";
  if (format == Format::PlyAscii) {
    appendAsciiPointsAndFaces(s, out);
    return out;
  }
  const bool big = format == Format::PlyBig;
  auto put = [&](const void* data, size_t size) {
    unsigned char bytes[8];
    std::memcpy(bytes, data, size);
    for (size_t i = 0; i < size; ++i)
      out += static_cast<char>(bytes[big ? size - 1 - i : i]); // the test host is little endian
  };
  for (const auto& p : s.points)
    for (double c : p) {
      if (doubles) {
        put(&c, 8);
      } else {
        const float f = static_cast<float>(c);
        put(&f, 4);
      }
    }
  for (const auto& f : s.faces) {
    out += static_cast<char>(static_cast<unsigned char>(f.size()));
    for (long long v : f) {
      const uint32_t u = static_cast<uint32_t>(v); // wraps out-of-range values on purpose
      put(&u, 4);
    }
  }
  return out;
}

// Flips bits, truncates, inserts, deletes, repeats or overwrites bytes (or leaves the data alone); returns the
// mutation's name.
inline std::string mutateBytes(std::string& data, Dice& dice) {
  if (data.empty()) return "no byte change";
  const size_t size = data.size();
  switch (dice.below(10)) {
  case 0:
  case 1:
  case 2:
    return "no byte change";
  case 8: { // a number of the text (an index, a coordinate, a count of a header) replaced by an extreme one
    std::vector<size_t> starts;
    for (size_t i = 0; i < size; ++i)
      if (std::isdigit(static_cast<unsigned char>(data[i])) &&
          (i == 0 || !std::isdigit(static_cast<unsigned char>(data[i - 1]))))
        starts.push_back(i);
    if (starts.empty()) return "no byte change (no number)";
    const size_t at = starts[dice.below(starts.size())];
    size_t end = at;
    while (end < size && std::isdigit(static_cast<unsigned char>(data[end])))
      ++end;
    const char* values[] = {"0",     "-1",  "4294967296", "2147483648", "99999999999999999999",
                            "1e400", "nan", "-0",         "1e-400",     "00000000000000000000000000000001",
                            "3.",    ".5e", "--1"};
    const std::string value = values[dice.below(std::size(values))];
    data.replace(at, end - at, value);
    return "number at byte " + std::to_string(at) + " replaced by " + value;
  }
  case 9: {
    const size_t flips = 1 + dice.below(8);
    for (size_t i = 0; i < flips; ++i)
      data[dice.below(size)] ^= static_cast<char>(1u << dice.below(8));
    return std::to_string(flips) + " flipped bits";
  }
  case 3: {
    const size_t keep = dice.below(size);
    data.resize(keep);
    return "truncated to " + std::to_string(keep) + " bytes";
  }
  case 4: {
    const size_t at = dice.below(size + 1), count = 1 + dice.below(16);
    std::string bytes(count, '\0');
    for (char& c : bytes)
      c = static_cast<char>(dice.word());
    data.insert(at, bytes);
    return std::to_string(count) + " bytes inserted";
  }
  case 5: {
    const size_t at = dice.below(size), count = 1 + dice.below(std::min<size_t>(64, size - at));
    data.erase(at, count);
    return std::to_string(count) + " bytes deleted";
  }
  case 6: {
    const size_t at = dice.below(size), count = 1 + dice.below(std::min<size_t>(64, size - at));
    data.insert(at, data.substr(at, count));
    return std::to_string(count) + " bytes repeated";
  }
  default: { // a 4-byte word (aligned: the binary formats' integers) set to a value at a limit
    const uint32_t values[] = {0u, 1u, 0x7fffffffu, 0x80000000u, 0xffffffffu, 0x7f800000u, 0x7fc00000u, 1000000u};
    const uint32_t value = values[dice.below(std::size(values))];
    const size_t at = dice.below(size / 4 + 1) * 4;
    for (size_t i = 0; i < 4 && at + i < size; ++i)
      data[at + i] = static_cast<char>((value >> (8 * i)) & 0xff);
    return "word at byte " + std::to_string(at) + " set to " + std::to_string(value);
  }
  }
}

} // namespace qlfuzz
