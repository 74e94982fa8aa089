// Procedural quad meshes: connectivity built from integer lattices, positions computed afterwards.
#include "algo/mesh/generators.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "algo/core/error.h"

namespace ql {
namespace {

using Quad = std::array<int, 4>;

// Builds the mesh of quads listed counter-clockwise as seen from outside.
Mesh meshOfQuads(const std::vector<OpenMesh::Vec3d>& points, const std::vector<Quad>& quads) {
  Mesh mesh;
  mesh.reserve(points.size(), 2 * quads.size(), quads.size());
  for (const OpenMesh::Vec3d& p : points)
    mesh.add_vertex(p);
  for (size_t f = 0; f < quads.size(); ++f) {
    const Quad& q = quads[f];
    const Mesh::FaceHandle fh = mesh.add_face(Mesh::VertexHandle(q[0]), Mesh::VertexHandle(q[1]),
                                              Mesh::VertexHandle(q[2]), Mesh::VertexHandle(q[3]));
    QL_ASSERT(fh.is_valid(), "generator produced a face OpenMesh rejects: " + std::to_string(f));
  }
  return mesh;
}

// Distinct neighbours of every vertex, from the quads' edges.
std::vector<std::vector<int>> neighbours(int numVertices, const std::vector<Quad>& quads) {
  std::vector<std::vector<int>> adjacent(static_cast<size_t>(numVertices));
  for (const Quad& q : quads)
    for (int k = 0; k < 4; ++k) {
      const int a = q[k], b = q[(k + 1) % 4];
      if (std::find(adjacent[a].begin(), adjacent[a].end(), b) == adjacent[a].end()) adjacent[a].push_back(b);
      if (std::find(adjacent[b].begin(), adjacent[b].end(), a) == adjacent[b].end()) adjacent[b].push_back(a);
    }
  return adjacent;
}

// The cube [0,n]^3 surface as lattice points and outward quads.
struct LatticeCube {
  std::vector<std::array<int, 3>> lattice; // integer position of every vertex
  std::vector<Quad> quads;
};

// Lattice point of local coordinates (a, b) on a side of the cube [0,n]^3; u x v is the outward normal.
std::array<int, 3> sidePoint(int side, int a, int b, int n) {
  switch (side) {
  case 0:
    return {a, b, n}; // +z: u = +x, v = +y
  case 1:
    return {b, a, 0}; // -z: u = +y, v = +x
  case 2:
    return {n, a, b}; // +x: u = +y, v = +z
  case 3:
    return {0, b, a}; // -x: u = +z, v = +y
  case 4:
    return {b, n, a}; // +y: u = +z, v = +x
  default:
    return {a, 0, b}; // -y: u = +x, v = +z
  }
}

LatticeCube latticeCube(int n) {
  LatticeCube cube;
  std::unordered_map<uint64_t, int> index;
  index.reserve(static_cast<size_t>(6) * (n + 1) * (n + 1));
  auto vertexAt = [&](int i, int j, int k) {
    const uint64_t key = (static_cast<uint64_t>(i) * (n + 1) + j) * (n + 1) + k;
    const auto inserted = index.emplace(key, static_cast<int>(cube.lattice.size()));
    if (inserted.second) cube.lattice.push_back({i, j, k});
    return inserted.first->second;
  };
  cube.quads.reserve(static_cast<size_t>(6) * n * n);
  for (int side = 0; side < 6; ++side)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        Quad q;
        const int corner[4][2] = {{a, b}, {a + 1, b}, {a + 1, b + 1}, {a, b + 1}};
        for (int k = 0; k < 4; ++k) {
          const std::array<int, 3> p = sidePoint(side, corner[k][0], corner[k][1], n);
          q[k] = vertexAt(p[0], p[1], p[2]);
        }
        cube.quads.push_back(q);
      }
  return cube;
}

constexpr double kPi = 3.14159265358979323846;

} // namespace

Mesh makeSubdividedCube(int n) {
  if (n < 1) throw InputError("makeSubdividedCube: n = " + std::to_string(n) + " must be at least 1");
  if (n > 4000) throw InputError("makeSubdividedCube: n = " + std::to_string(n) + " is too large (at most 4000)");
  const LatticeCube cube = latticeCube(n);
  std::vector<OpenMesh::Vec3d> points;
  points.reserve(cube.lattice.size());
  for (const auto& l : cube.lattice)
    points.emplace_back(-1.0 + 2.0 * l[0] / n, -1.0 + 2.0 * l[1] / n, -1.0 + 2.0 * l[2] / n);
  return meshOfQuads(points, cube.quads);
}

Mesh makeLargeCube(int targetQuads) {
  const int n = std::max(1, static_cast<int>(std::lround(std::sqrt(std::max(0, targetQuads) / 6.0))));
  return makeSubdividedCube(n);
}

Mesh makeTorusWithDefects(const TorusOptions& options) {
  const int U = options.ringSegments, V = options.tubeSegments, K = options.defectPairs;
  if (K < 0) throw InputError("makeTorusWithDefects: defectPairs = " + std::to_string(K) + " must not be negative");
  if (U < std::max(6, 4 * K) || V < std::max(6, 5 * K))
    throw InputError("makeTorusWithDefects: a " + std::to_string(U) + " x " + std::to_string(V) +
                     " grid is too small for " + std::to_string(K) +
                     " defect pairs (need ringSegments >= max(6, 4 k), tubeSegments >= max(6, 5 k))");
  if (!(options.majorRadius > options.minorRadius) || !(options.minorRadius > 0))
    throw InputError("makeTorusWithDefects: need majorRadius > minorRadius > 0");
  auto vertex = [&](int i, int j) { return ((j % V + V) % V) * U + (i % U + U) % U; };
  std::vector<Quad> quads;
  quads.reserve(static_cast<size_t>(U) * V);
  for (int j = 0; j < V; ++j)
    for (int i = 0; i < U; ++i)
      quads.push_back({vertex(i, j), vertex(i + 1, j), vertex(i + 1, j + 1), vertex(i, j + 1)});

  // Rotation k at column i, row j: quad (i, j) = a b c d above the edge a b, quad (i, j - 1) = e f b a below it.
  // The hexagon a e f b c d is split again by the diagonal e c (even k) or f d (odd k).
  for (int k = 0; k < K; ++k) {
    const int i = k * U / K, j = k * V / K + 2;
    const int a = vertex(i, j), b = vertex(i + 1, j), c = vertex(i + 1, j + 1), d = vertex(i, j + 1);
    const int e = vertex(i, j - 1), f = vertex(i + 1, j - 1);
    Quad& upper = quads[static_cast<size_t>(vertex(i, j))];
    Quad& lower = quads[static_cast<size_t>(vertex(i, j - 1))];
    if (k % 2 == 0) {
      upper = {e, f, b, c};
      lower = {c, d, a, e};
    } else {
      upper = {f, b, c, d};
      lower = {d, a, e, f};
    }
  }

  // Relax the grid parameters (u, v) on the flat torus, then map them onto the torus in space.
  const int numVertices = U * V;
  std::vector<std::array<double, 2>> uv(static_cast<size_t>(numVertices));
  for (int j = 0; j < V; ++j)
    for (int i = 0; i < U; ++i)
      uv[vertex(i, j)] = {static_cast<double>(i), static_cast<double>(j)};
  const std::vector<std::vector<int>> adjacent = neighbours(numVertices, quads);
  auto wrap = [](double d, double period) { return d - period * std::round(d / period); };
  for (int iteration = 0; iteration < 60; ++iteration) {
    std::vector<std::array<double, 2>> next = uv;
    for (int v = 0; v < numVertices; ++v) {
      double du = 0, dv = 0;
      for (int w : adjacent[v]) {
        du += wrap(uv[w][0] - uv[v][0], U);
        dv += wrap(uv[w][1] - uv[v][1], V);
      }
      const double m = static_cast<double>(adjacent[v].size());
      next[v] = {uv[v][0] + 0.5 * du / m, uv[v][1] + 0.5 * dv / m};
    }
    uv.swap(next);
  }
  std::vector<OpenMesh::Vec3d> points(static_cast<size_t>(numVertices));
  for (int v = 0; v < numVertices; ++v) {
    const double theta = 2 * kPi * uv[v][0] / U, phi = 2 * kPi * uv[v][1] / V;
    const double ring = options.majorRadius + options.minorRadius * std::cos(phi);
    points[v] = OpenMesh::Vec3d(ring * std::cos(theta), ring * std::sin(theta), options.minorRadius * std::sin(phi));
  }
  return meshOfQuads(points, quads);
}

Mesh makeSpiralBlob(const SpiralBlobOptions& options) {
  const int n = options.n, t = options.twist;
  if (n < 3 || n > 400) throw InputError("makeSpiralBlob: n = " + std::to_string(n) + " must be in 3..400");
  if (t <= 0 || t >= 4 * n)
    throw InputError("makeSpiralBlob: twist = " + std::to_string(t) + " must be in 1.." + std::to_string(4 * n - 1));
  if (!(options.squash > 0)) throw InputError("makeSpiralBlob: squash must be positive");
  LatticeCube cube = latticeCube(n);
  const int r = n / 2; // height of the cut ring
  const int numVertices = static_cast<int>(cube.lattice.size());

  // Column (0 .. 4n-1, counter-clockwise seen from +z) of a lattice point on the side belt.
  auto column = [n](const std::array<int, 3>& l) {
    if (l[1] == 0 && l[0] < n) return l[0];
    if (l[0] == n && l[1] < n) return n + l[1];
    if (l[1] == n && l[0] > 0) return 2 * n + (n - l[0]);
    return 3 * n + (n - l[1]); // l[0] == 0, l[1] > 0
  };
  std::vector<int> ringVertex(static_cast<size_t>(4 * n), -1);
  for (int v = 0; v < numVertices; ++v)
    if (cube.lattice[v][2] == r) ringVertex[column(cube.lattice[v])] = v;

  // Faces of the upper part (all corners at height >= r, not all on the ring) see the ring shifted by t columns.
  for (Quad& q : cube.quads) {
    bool upper = true;
    for (int k = 0; k < 4; ++k)
      upper = upper && cube.lattice[q[k]][2] >= r;
    if (!upper) continue;
    for (int k = 0; k < 4; ++k)
      if (cube.lattice[q[k]][2] == r) q[k] = ringVertex[(column(cube.lattice[q[k]]) + t) % (4 * n)];
  }

  // Positions: the cube on the unit sphere, the upper part turned by t columns, relaxed on the sphere.
  std::vector<OpenMesh::Vec3d> points(static_cast<size_t>(numVertices));
  const double angle = 2 * kPi * t / (4.0 * n);
  for (int v = 0; v < numVertices; ++v) {
    const auto& l = cube.lattice[v];
    OpenMesh::Vec3d p(2.0 * l[0] / n - 1, 2.0 * l[1] / n - 1, 2.0 * l[2] / n - 1);
    p.normalize();
    if (l[2] > r)
      p = OpenMesh::Vec3d(std::cos(angle) * p[0] - std::sin(angle) * p[1],
                          std::sin(angle) * p[0] + std::cos(angle) * p[1], p[2]);
    points[v] = p;
  }
  const std::vector<std::vector<int>> adjacent = neighbours(numVertices, cube.quads);
  for (int iteration = 0; iteration < 20; ++iteration) {
    std::vector<OpenMesh::Vec3d> next = points;
    for (int v = 0; v < numVertices; ++v) {
      OpenMesh::Vec3d mean(0, 0, 0);
      for (int w : adjacent[v])
        mean += points[w];
      mean /= static_cast<double>(adjacent[v].size());
      next[v] = (0.5 * points[v] + 0.5 * mean).normalized();
    }
    points.swap(next);
  }
  for (OpenMesh::Vec3d& p : points)
    p[2] *= options.squash;
  return meshOfQuads(points, cube.quads);
}

Mesh makeZigzag(const ZigzagOptions& options) {
  const int m = options.steps, k = options.width;
  if (m < 2 || m > 8) throw InputError("makeZigzag: steps = " + std::to_string(m) + " must be in 2..8");
  if (k < 1 || k > 40) throw InputError("makeZigzag: width = " + std::to_string(k) + " must be in 1..40");
  std::set<std::pair<int, int>> cells;
  auto rect = [&](int x0, int y0, int x1, int y1) {
    for (int i = x0; i < x1; ++i)
      for (int j = y0; j < y1; ++j)
        cells.insert({i, j});
  };
  for (int s = 0; s < m; ++s) {
    rect(s * k, 2 * s * k, s * k + 2 * k, 2 * s * k + k);
    if (s + 1 < m) rect(s * k + k, 2 * s * k + k, s * k + 2 * k, 2 * s * k + 2 * k);
  }
  std::map<std::pair<int, int>, int> index;
  std::vector<OpenMesh::Vec3d> points;
  const double sizeX = (m + 1) * k, sizeY = (2 * m - 1) * k, scale = 2.0 / std::max(sizeX, sizeY);
  auto at = [&](int x, int y) {
    auto it = index.find({x, y});
    if (it != index.end()) return it->second;
    points.emplace_back((x - 0.5 * sizeX) * scale, (y - 0.5 * sizeY) * scale, 0.0);
    return index[{x, y}] = int(points.size()) - 1;
  };
  std::vector<Quad> quads;
  for (const auto& c : cells)
    quads.push_back({at(c.first, c.second), at(c.first + 1, c.second), at(c.first + 1, c.second + 1),
                     at(c.first, c.second + 1)});
  return meshOfQuads(points, quads);
}

} // namespace ql
