// The motorcycle-graph T-layout (algo/motorcycle.h): trails of hand-built polyominoes whose expected runs follow
// from the rules by construction, the cube's twelve edges, an independent checker of the rules and of the patch
// partition (applied to generated and real meshes), and the graph of nodes and arcs written to layout.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "algo/candidates/motorcycle.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/output/motorcycle_export.h"
#include "polyominoes.h"
#include "test_helpers.h"

using namespace ql;
using qltest::Cell;
using qltest::gridMesh;

namespace {

using Point2 = std::pair<int, int>;

// A w x h rectangle of cells minus the cells of the given notches (each [x0, x1) x [y0, y1)).
std::set<Cell> notched(int w, int h, const std::vector<std::array<int, 4>>& notches) {
  std::set<Cell> cells;
  for (int i = 0; i < w; ++i)
    for (int j = 0; j < h; ++j) {
      bool cut = false;
      for (const auto& n : notches)
        cut |= i >= n[0] && i < n[1] && j >= n[2] && j < n[3];
      if (!cut) cells.insert({i, j});
    }
  return cells;
}

Point2 gridPoint(const Mesh& mesh, int v) {
  const auto p = mesh.point(Mesh::VertexHandle(v));
  return {int(std::lround(p[0])), int(std::lround(p[1]))};
}

// Each trail as its grid points from the port's vertex, with its stop, keyed by its first two points.
std::map<std::vector<Point2>, MotorcycleStop> trailsByPoints(const Mesh& mesh, const QuadTopology& t,
                                                             const MotorcycleLayout& l) {
  std::map<std::vector<Point2>, MotorcycleStop> out;
  for (const MotorcycleTrail& tr : l.trails) {
    std::vector<Point2> pts{gridPoint(mesh, t.from(tr.halfedges.front()))};
    for (int h : tr.halfedges)
      pts.push_back(gridPoint(mesh, t.to[h]));
    out[pts] = tr.stop;
  }
  return out;
}

std::vector<Point2> line(Point2 a, Point2 b) {
  std::vector<Point2> out{a};
  const int dx = (b.first > a.first) - (b.first < a.first), dy = (b.second > a.second) - (b.second < a.second);
  while (out.back() != b)
    out.push_back({out.back().first + dx, out.back().second + dy});
  return out;
}

std::multiset<int> patchSizes(const MotorcycleLayout& l) {
  std::multiset<int> s;
  for (const MotorcyclePatch& p : l.patches)
    s.insert(p.faces);
  return s;
}

// Checks every rule of motorcycle.h against the trails alone: each trail starts at its port, runs straight, stops
// exactly where a rule says so and nowhere earlier; and the patches are the face components across non-trail edges.
void checkRules(const QuadTopology& t, const MotorcycleLayout& l, const std::string& what) {
  ASSERT_EQ(l.trails.size(), t.ports.size()) << what;
  // step at which each trail reaches each of its vertices (its start at step 0)
  std::map<int, std::vector<std::pair<int, int>>> reach; // vertex -> (step, trail), head-on ends excluded
  for (size_t m = 0; m < l.trails.size(); ++m) {
    const MotorcycleTrail& tr = l.trails[m];
    ASSERT_FALSE(tr.halfedges.empty()) << what;
    ASSERT_EQ(tr.halfedges[0], t.ports[m]) << what << ": trail " << m;
    reach[t.from(tr.halfedges[0])].push_back({0, int(m)});
    for (size_t k = 0; k < tr.halfedges.size(); ++k) {
      if (k > 0) ASSERT_EQ(tr.halfedges[k], t.straight(tr.halfedges[k - 1])) << what << ": trail " << m;
      const bool last = k + 1 == tr.halfedges.size();
      if (!(last && tr.stop == MotorcycleStop::HeadOn)) reach[t.to[tr.halfedges[k]]].push_back({int(k) + 1, int(m)});
    }
  }
  auto firstStep = [&](int v) {
    int s = 1 << 30;
    for (auto& r : reach[v])
      s = std::min(s, r.first);
    return s;
  };
  auto arrivalsAt = [&](int v, int step) {
    int n = 0;
    for (auto& r : reach[v])
      n += r.first == step ? 1 : 0;
    return n;
  };
  for (size_t m = 0; m < l.trails.size(); ++m) {
    const MotorcycleTrail& tr = l.trails[m];
    const int n = int(tr.halfedges.size());
    // Every vertex passed through (not the end) is fresh: regular, interior, first reached at that step by it alone.
    for (int k = 0; k + 1 < n; ++k) {
      const int v = t.to[tr.halfedges[k]];
      EXPECT_FALSE(t.irregular(v) || t.boundaryVertex[v]) << what << ": trail " << m << " runs through " << v;
      EXPECT_EQ(firstStep(v), k + 1) << what << ": trail " << m << " runs through a vertex reached earlier";
      EXPECT_EQ(arrivalsAt(v, k + 1), 1) << what << ": trail " << m << " runs on after a same-step arrival";
    }
    const int h = tr.halfedges.back(), v = t.to[h];
    // No other motorcycle comes the other way along an edge this one is passing through.
    bool otherWayEarly = false;
    int partner = -1;
    for (size_t o = 0; o < l.trails.size(); ++o) {
      if (o == m) continue;
      const MotorcycleTrail& other = l.trails[o];
      for (int k = 0; k < int(other.halfedges.size()) && k < n; ++k)
        if (other.halfedges[k] == (tr.halfedges[k] ^ 1)) {
          if (k == n - 1)
            partner = int(o);
          else
            otherWayEarly = true;
        }
    }
    switch (tr.stop) {
    case MotorcycleStop::HeadOn:
      ASSERT_GE(partner, 0) << what << ": trail " << m << " stops head-on alone";
      EXPECT_EQ(l.trails[partner].stop, MotorcycleStop::HeadOn) << what;
      EXPECT_EQ(int(l.trails[partner].halfedges.size()), n) << what;
      EXPECT_EQ(l.trailsOnEdge[h / 2], 2) << what;
      break;
    case MotorcycleStop::Irregular:
      EXPECT_TRUE(t.irregular(v)) << what;
      break;
    case MotorcycleStop::Boundary:
      EXPECT_TRUE(t.boundaryVertex[v] && !t.irregular(v)) << what;
      break;
    case MotorcycleStop::Reached:
      EXPECT_TRUE(!t.irregular(v) && !t.boundaryVertex[v]) << what;
      EXPECT_LT(firstStep(v), n) << what << ": trail " << m << " stops at a vertex not reached earlier";
      break;
    case MotorcycleStop::SameStep:
      EXPECT_TRUE(!t.irregular(v) && !t.boundaryVertex[v]) << what;
      EXPECT_EQ(firstStep(v), n) << what;
      EXPECT_GE(arrivalsAt(v, n), 2) << what << ": trail " << m << " stops alone at a fresh vertex";
      break;
    }
    EXPECT_FALSE(otherWayEarly) << what << ": trail " << m << " runs on after a head-on meeting";
    if (tr.stop != MotorcycleStop::HeadOn) EXPECT_LT(partner, 0) << what << ": trail " << m << " met one head-on";
  }
  // Patches: components of faces across edges that no trail's halfedge list holds (union-find).
  std::vector<char> onTrail(t.numEdges, 0);
  for (const MotorcycleTrail& tr : l.trails)
    for (int h : tr.halfedges)
      onTrail[h / 2] = 1;
  std::vector<int> parent(t.numFaces);
  std::iota(parent.begin(), parent.end(), 0);
  std::function<int(int)> find = [&](int x) { return parent[x] == x ? x : parent[x] = find(parent[x]); };
  for (int e = 0; e < t.numEdges; ++e) {
    const int f0 = t.face[2 * e], f1 = t.face[2 * e + 1];
    if (f0 >= 0 && f1 >= 0 && !onTrail[e]) parent[find(f0)] = find(f1);
  }
  std::map<int, int> labelOfRoot;
  for (int f = 0; f < t.numFaces; ++f) {
    auto it = labelOfRoot.emplace(find(f), l.patchOfFace[f]).first;
    EXPECT_EQ(it->second, l.patchOfFace[f]) << what << ": face " << f << " is in a different patch than its component";
  }
  std::set<int> labels(l.patchOfFace.begin(), l.patchOfFace.end());
  EXPECT_EQ(labels.size(), labelOfRoot.size()) << what << ": one component split into several patches";
  EXPECT_EQ(int(labels.size()), l.numPatches()) << what;
}

// The graph written to layout.json against the layout: every arc is a chain of separating edges between its nodes,
// each patch's sides run around it from node to node with the patch on the side the flags say, and the patches'
// faces add up to the mesh.
void checkGraph(const QuadTopology& t, const MotorcycleLayout& l, const MotorcycleGraph& g, const std::string& what) {
  std::vector<int> edgeUse(t.numEdges, 0);
  for (const MotorcycleArc& a : g.arcs) {
    ASSERT_FALSE(a.halfedges.empty()) << what;
    EXPECT_EQ(g.nodes.vertices[a.node0], t.from(a.halfedges.front())) << what;
    EXPECT_EQ(g.nodes.vertices[a.node1], t.to[a.halfedges.back()]) << what;
    for (size_t k = 0; k < a.halfedges.size(); ++k) {
      const int h = a.halfedges[k];
      EXPECT_TRUE(l.separating(t, h)) << what;
      ++edgeUse[h / 2];
      if (k > 0) EXPECT_EQ(t.from(h), t.to[a.halfedges[k - 1]]) << what;
      if (k + 1 < a.halfedges.size()) EXPECT_LT(g.nodes.nodeOfVertex[t.to[h]], 0) << what << ": node inside an arc";
      EXPECT_EQ(a.left, t.face[h] >= 0 ? l.patchOfFace[t.face[h]] : -1) << what;
      EXPECT_EQ(a.right, t.face[h ^ 1] >= 0 ? l.patchOfFace[t.face[h ^ 1]] : -1) << what;
    }
  }
  for (int e = 0; e < t.numEdges; ++e)
    EXPECT_EQ(edgeUse[e], l.separating(t, 2 * e) ? 1 : 0) << what << ": edge " << e;
  int faces = 0;
  for (size_t p = 0; p < l.patches.size(); ++p) {
    faces += l.patches[p].faces;
    const MotorcyclePatchSides& s = g.patches[p];
    const int n = int(s.arcs.size());
    for (int k = 0; k < n; ++k) {
      const MotorcycleArc& a = g.arcs[s.arcs[k]];
      const int from = s.forward[k] ? a.node0 : a.node1, to = s.forward[k] ? a.node1 : a.node0;
      EXPECT_EQ(from, s.nodes[k]) << what << ": patch " << p;
      EXPECT_EQ(to, s.nodes[(k + 1) % n]) << what << ": patch " << p;
      EXPECT_EQ(s.forward[k] ? a.left : a.right, int(p)) << what << ": patch " << p;
    }
    EXPECT_EQ(s.corners.size(), l.patches[p].quad ? 4u : 0u) << what;
  }
  EXPECT_EQ(faces, t.numFaces) << what;
}

} // namespace

TEST(Motorcycle, SameStepArrivalsAllStop) {
  // Reflex corners at (2,4) (ports +x, -y) and (4,2) (ports +y, -x), both pairs two steps from (4,4) and (2,2).
  const Mesh mesh = gridMesh(notched(6, 6, {{0, 2, 4, 6}, {4, 6, 0, 2}}));
  const QuadTopology t = buildQuadTopology(mesh);
  const MotorcycleLayout l = traceMotorcycles(t);
  const std::map<std::vector<Point2>, MotorcycleStop> expected = {{line({2, 4}, {4, 4}), MotorcycleStop::SameStep},
                                                                  {line({4, 2}, {4, 4}), MotorcycleStop::SameStep},
                                                                  {line({2, 4}, {2, 2}), MotorcycleStop::SameStep},
                                                                  {line({4, 2}, {2, 2}), MotorcycleStop::SameStep}};
  EXPECT_EQ(trailsByPoints(mesh, t, l), expected);
  // The square of trails touches the boundary at both reflex corners: inside it 4 faces, outside two L-shaped
  // regions of 12 faces (each with a reflex corner at (2,2) or (4,4): no quads).
  EXPECT_EQ(patchSizes(l), (std::multiset<int>{4, 12, 12}));
  EXPECT_EQ(l.numQuadPatches(), 1);
  checkRules(t, l, "same step");
}

TEST(Motorcycle, VertexReachedEarlierStops) {
  // Reflex corners at (2,4) (ports +x, -y) and (5,2) (ports +y, -x): (5,4) is reached at step 2 from below and at
  // step 3 from the left; (2,2) at step 2 from above and at step 3 from the right.
  const Mesh mesh = gridMesh(notched(7, 6, {{0, 2, 4, 6}, {5, 7, 0, 2}}));
  const QuadTopology t = buildQuadTopology(mesh);
  const MotorcycleLayout l = traceMotorcycles(t);
  const std::map<std::vector<Point2>, MotorcycleStop> expected = {{line({2, 4}, {5, 4}), MotorcycleStop::Reached},
                                                                  {line({2, 4}, {2, 0}), MotorcycleStop::Boundary},
                                                                  {line({5, 2}, {5, 6}), MotorcycleStop::Boundary},
                                                                  {line({5, 2}, {2, 2}), MotorcycleStop::Reached}};
  EXPECT_EQ(trailsByPoints(mesh, t, l), expected);
  EXPECT_EQ(patchSizes(l), (std::multiset<int>{6, 6, 6, 8, 8}));
  EXPECT_EQ(l.numQuadPatches(), 5);
  checkRules(t, l, "reached earlier");
  // Two T-junctions, (5,4) and (2,2); the patch in the middle has them as corners.
  const MotorcycleGraph g = buildMotorcycleGraph(t, l);
  EXPECT_EQ(g.tJunctions, 2);
  checkGraph(t, l, g, "reached earlier");
}

TEST(Motorcycle, HeadOnSharesTheEdge) {
  // Reflex corners at (2,4) and (5,4) face each other along y = 4, three edges apart: step 2 is head-on on the
  // middle edge; both trails hold it.
  const Mesh mesh = gridMesh(notched(7, 6, {{0, 2, 4, 6}, {5, 7, 4, 6}}));
  const QuadTopology t = buildQuadTopology(mesh);
  const MotorcycleLayout l = traceMotorcycles(t);
  const std::map<std::vector<Point2>, MotorcycleStop> expected = {{line({2, 4}, {4, 4}), MotorcycleStop::HeadOn},
                                                                  {line({5, 4}, {3, 4}), MotorcycleStop::HeadOn},
                                                                  {line({2, 4}, {2, 0}), MotorcycleStop::Boundary},
                                                                  {line({5, 4}, {5, 0}), MotorcycleStop::Boundary}};
  EXPECT_EQ(trailsByPoints(mesh, t, l), expected);
  int shared = 0;
  for (int n : l.trailsOnEdge)
    shared += n == 2 ? 1 : 0;
  EXPECT_EQ(shared, 1);
  EXPECT_EQ(patchSizes(l), (std::multiset<int>{6, 8, 8, 12}));
  EXPECT_EQ(l.numQuadPatches(), 4);
  checkRules(t, l, "head-on");
  // Four edges apart the two meet at (4,4) at the same step, from opposite sides: no node there.
  const Mesh even = gridMesh(notched(8, 6, {{0, 2, 4, 6}, {6, 8, 4, 6}}));
  const QuadTopology te = buildQuadTopology(even);
  const MotorcycleLayout le = traceMotorcycles(te);
  const std::map<std::vector<Point2>, MotorcycleStop> expectedEven = {{line({2, 4}, {4, 4}), MotorcycleStop::SameStep},
                                                                      {line({6, 4}, {4, 4}), MotorcycleStop::SameStep},
                                                                      {line({2, 4}, {2, 0}), MotorcycleStop::Boundary},
                                                                      {line({6, 4}, {6, 0}), MotorcycleStop::Boundary}};
  EXPECT_EQ(trailsByPoints(even, te, le), expectedEven);
  EXPECT_EQ(patchSizes(le), (std::multiset<int>{8, 8, 8, 16}));
  EXPECT_EQ(le.numQuadPatches(), 4);
  const MotorcycleGraph g = buildMotorcycleGraph(te, le);
  for (int v : g.nodes.vertices)
    EXPECT_NE(gridPoint(even, v), Point2(4, 4));
  checkRules(te, le, "same step, opposite");
}

TEST(Motorcycle, CubeTrailsAreTheCubeEdges) {
  for (int n = 1; n <= 6; ++n) {
    const Mesh mesh = makeSubdividedCube(n);
    const QuadTopology t = buildQuadTopology(mesh);
    const MotorcycleLayout l = traceMotorcycles(t);
    const std::string what = "cube " + std::to_string(n);
    ASSERT_EQ(l.trails.size(), 24u) << what;
    EXPECT_EQ(l.numPatches(), 6) << what;
    EXPECT_EQ(l.numQuadPatches(), 6) << what;
    int shared = 0;
    for (const MotorcycleTrail& tr : l.trails) {
      EXPECT_EQ(int(tr.halfedges.size()), (n + 1) / 2) << what;
      EXPECT_EQ(tr.stop, n == 1 || n % 2 ? MotorcycleStop::HeadOn : MotorcycleStop::SameStep) << what;
      for (int h : tr.halfedges) {
        // both ends on a cube edge: at least two coordinates at +-1
        for (int v : {t.from(h), t.to[h]}) {
          const auto p = mesh.point(Mesh::VertexHandle(v));
          int onFace = 0;
          for (int k = 0; k < 3; ++k)
            onFace += std::fabs(std::fabs(p[k]) - 1.0) < 1e-12 ? 1 : 0;
          EXPECT_GE(onFace, 2) << what << ": vertex " << v;
        }
      }
    }
    for (int c : l.trailsOnEdge)
      shared += c == 2 ? 1 : 0;
    EXPECT_EQ(shared, n % 2 ? 12 : 0) << what;
    for (const MotorcyclePatch& p : l.patches)
      EXPECT_EQ(p.faces, n * n) << what;
    checkRules(t, l, what);
  }
}

TEST(Motorcycle, RulesHoldOnGeneratedAndRandomMeshes) {
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("torus", makeTorusWithDefects());
  meshes.emplace_back("blob", makeSpiralBlob());
  std::mt19937 rng(7);
  for (int i = 0; meshes.size() < 40 && i < 1000; ++i) {
    const std::set<Cell> cells = qltest::randomPolyomino(rng);
    if (!cells.empty()) meshes.emplace_back("polyomino " + std::to_string(i), gridMesh(cells));
  }
  for (const auto& [name, mesh] : meshes) {
    const QuadTopology t = buildQuadTopology(mesh);
    const MotorcycleLayout l = traceMotorcycles(t);
    checkRules(t, l, name);
    const MotorcycleGraph g = buildMotorcycleGraph(t, l);
    checkGraph(t, l, g, name);
    std::ostringstream json;
    writeMotorcycleLayoutJson(json, mesh, t, l, g);
    EXPECT_NE(json.str().find("\"kind\": \"motorcycle\""), std::string::npos);
  }
}

TEST(Motorcycle, RulesHoldOnRealMeshes) {
  QL_SKIP_WITHOUT_MESHES();
  for (const char* name : {"fandisk_quad.obj", "igea_qf_1k.obj", "bunny_qf_1k.obj", "duck_miq_8_quad.obj"}) {
    const std::string path = qltest::meshDir() + "/" + name;
    if (!std::filesystem::exists(path)) continue;
    const Mesh mesh = loadQuadMesh(path);
    const QuadTopology t = buildQuadTopology(mesh);
    const MotorcycleLayout l = traceMotorcycles(t);
    checkRules(t, l, name);
    checkGraph(t, l, buildMotorcycleGraph(t, l), name);
    EXPECT_GT(l.numPatches(), 1) << name;
  }
}
