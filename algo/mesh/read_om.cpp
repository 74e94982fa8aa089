// The parser of OpenMesh's binary .om format, written for this project (OpenMesh's own reader is not used).
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "algo/mesh/mesh_soup.h"

namespace ql {
namespace mesh_io_detail {

namespace {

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

} // namespace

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

} // namespace mesh_io_detail
} // namespace ql
