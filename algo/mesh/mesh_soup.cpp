// Exact combinatorial validation of a polygon soup (ALGORITHM.md section 1), the soup of an in-memory mesh, and the
// ql::Mesh built from a validated soup in file order with OpenMesh's add_face.
#include <OpenMesh/Core/System/omstream.hh>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "algo/core/error.h"
#include "algo/mesh/mesh_soup.h"

namespace ql {
namespace mesh_io_detail {

namespace {

std::string faceLabel(const Soup& s, int f) {
  std::string label = "face " + std::to_string(f);
  if (f < static_cast<int>(s.faceLine.size())) label += " (line " + std::to_string(s.faceLine[f]) + ")";
  return label;
}

std::string polygonName(long long count) {
  if (count == 3) return "a triangle (3 vertices)";
  if (count == 5) return "a pentagon (5 vertices)";
  if (count == 6) return "a hexagon (6 vertices)";
  if (count < 3) return "a degenerate polygon with " + std::to_string(count) + " vertices (truncated file?)";
  return "a polygon with " + std::to_string(count) + " vertices";
}

// Turns OpenMesh's messages off while alive (add_face prints to std::cerr when it refuses a face). OpenMesh's three
// streams are process-wide and created on first use without a lock, and meshes may be built on several threads at
// once (table --jobs): the first silencer alive saves and disables them under one mutex, the last restores them.
class OpenMeshSilencer {
public:
  OpenMeshSilencer() {
    std::lock_guard<std::mutex> lock(state().mutex);
    State& s = state();
    if (s.alive++ > 0) return;
    s.err = ::omerr().is_enabled();
    s.log = ::omlog().is_enabled();
    s.out = ::omout().is_enabled();
    ::omerr().disable();
    ::omlog().disable();
    ::omout().disable();
  }
  ~OpenMeshSilencer() {
    std::lock_guard<std::mutex> lock(state().mutex);
    State& s = state();
    if (--s.alive > 0) return;
    if (s.err) ::omerr().enable();
    if (s.log) ::omlog().enable();
    if (s.out) ::omout().enable();
  }
  OpenMeshSilencer(const OpenMeshSilencer&) = delete;
  OpenMeshSilencer& operator=(const OpenMeshSilencer&) = delete;

private:
  struct State {
    std::mutex mutex;
    int alive = 0;              // silencers alive
    bool err = false, log = false, out = false; // the streams' states before the first of them
  };
  static State& state() {
    static State s;
    return s;
  }
};

} // namespace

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

} // namespace mesh_io_detail
} // namespace ql
