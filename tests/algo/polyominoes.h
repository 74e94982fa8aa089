// Planar quad meshes made of unit cells, for the open-mesh and component tests: a grid of given cells and random
// polyominoes with notches and holes.
#pragma once
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

#include "algo/mesh/mesh.h"

namespace qltest {

using Cell = std::pair<int, int>;

// The cells of a w x h rectangle.
inline std::set<Cell> rectangle(int w, int h) {
  std::set<Cell> cells;
  for (int i = 0; i < w; ++i)
    for (int j = 0; j < h; ++j)
      cells.insert({i, j});
  return cells;
}

// A planar quad mesh of the unit cells (i, j), faces counter-clockwise seen from +z.
inline ql::Mesh gridMesh(const std::set<Cell>& cells) {
  std::map<Cell, ql::Mesh::VertexHandle> vertex;
  ql::Mesh mesh;
  auto at = [&](int x, int y) {
    auto it = vertex.find({x, y});
    if (it != vertex.end()) return it->second;
    return vertex[{x, y}] = mesh.add_vertex(ql::Mesh::Point(x, y, 0));
  };
  for (const Cell& c : cells) {
    std::vector<ql::Mesh::VertexHandle> f{at(c.first, c.second), at(c.first + 1, c.second),
                                          at(c.first + 1, c.second + 1), at(c.first, c.second + 1)};
    mesh.add_face(f);
  }
  return mesh;
}

// A random polyomino: grown cell by cell from the centre of an n x n square, then up to two cells taken out (holes
// or notches). Empty when the shape is pinched at a vertex or falls apart (no manifold mesh).
inline std::set<Cell> randomPolyomino(std::mt19937& rng) {
  const int n = 4 + int(rng() % 8);
  std::set<Cell> cells{{n / 2, n / 2}};
  const size_t target = size_t(n * n * 3 / 5);
  const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
  while (cells.size() < target) {
    auto it = cells.begin();
    std::advance(it, rng() % cells.size());
    const int k = int(rng() % 4);
    const Cell c{it->first + dx[k], it->second + dy[k]};
    if (c.first >= 0 && c.first < n && c.second >= 0 && c.second < n) cells.insert(c);
  }
  for (int holes = int(rng() % 3); holes > 0; --holes) {
    auto it = cells.begin();
    std::advance(it, rng() % cells.size());
    cells.erase(it);
  }
  for (const Cell& c : cells)
    for (int sy : {-1, 1}) {
      const Cell diagonal{c.first + 1, c.second + sy};
      if (cells.count(diagonal) && !cells.count({c.first + 1, c.second}) && !cells.count({c.first, c.second + sy}))
        return {};
    }
  std::set<Cell> reached{*cells.begin()};
  std::vector<Cell> stack{*cells.begin()};
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (int k = 0; k < 4; ++k) {
      const Cell d{c.first + dx[k], c.second + dy[k]};
      if (cells.count(d) && reached.insert(d).second) stack.push_back(d);
    }
  }
  return reached.size() == cells.size() ? cells : std::set<Cell>();
}

} // namespace qltest
