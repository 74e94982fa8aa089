// base_complex.obj read back with OpenMesh's OBJ reader: a manifold mesh with the input's Euler characteristic whose
// face k + 1 is patch k, also where several arcs join the same two nodes, for loops, boundary arcs and several
// components; on hand-made layouts and on solved ones.
#include <gtest/gtest.h>
#include <unistd.h>

// OpenMesh's reader fills properties with default-constructed vectors, which GCC 12 reports as maybe uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#pragma GCC diagnostic pop
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/output/layout_writers.h"
#include "algo/output/run_files.h"
#include "algo/pipeline/pipeline.h"
#include "mesh_union.h"
#include "test_helpers.h"

using namespace ql;
namespace fs = std::filesystem;

namespace {

// A fresh temporary folder, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() /
           ("ql_readback_" + std::to_string(::getpid()) + "_" + std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string readText(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The `v` lines of an OBJ text as doubles (OpenMesh's reader keeps single precision).
std::vector<OpenMesh::Vec3d> objVertices(const std::string& text) {
  std::vector<OpenMesh::Vec3d> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) != 0) continue;
    std::istringstream ls(line.substr(2));
    std::string s[3];
    ls >> s[0] >> s[1] >> s[2];
    OpenMesh::Vec3d p;
    for (int k = 0; k < 3; ++k)
      p[k] = std::strtod(s[k].c_str(), nullptr);
    out.push_back(p);
  }
  return out;
}

int eulerCharacteristic(const Mesh& m) {
  return int(m.n_vertices()) - int(m.n_edges()) + int(m.n_faces());
}

// Where point q lies on a polyline of n points, in half steps: 2j at inner point j, or 1 at the middle of a
// polyline of one segment; -1 elsewhere (an end, or off the polyline's points).
int halfStepOnPolyline(const std::vector<OpenMesh::Vec3d>& points, const OpenMesh::Vec3d& q) {
  const int n = int(points.size());
  for (int j = 1; j + 1 < n; ++j)
    if (points[j] == q) return 2 * j;
  if (n == 2 && (points[0] + points[1]) * 0.5 == q) return 1;
  return -1;
}

// Reads the OBJ file with OpenMesh and checks it against the layout it was written from; "" when everything holds.
// OpenMesh keeps a face it cannot add to a manifold mesh by copying its vertices, so one vertex per `v` line, one
// face per patch and every vertex manifold mean the file is a manifold mesh. Vertex i + 1 is node i; face k + 1
// runs around patch k: its corners in order, between corner s and s + 1 only points of side s's arc in the side's
// direction. Every edge lies on one arc, and it is a boundary edge exactly when its arc is a piece of the mesh
// boundary. V - E + F must be chi.
std::string checkReadBack(const fs::path& file, const LayoutCheck& layout, int chi) {
  Mesh m;
  if (!OpenMesh::IO::read_mesh(m, file.string())) return "OpenMesh cannot read " + file.string();
  const std::vector<OpenMesh::Vec3d> v = objVertices(readText(file));
  const int numNodes = int(layout.nodes.size());
  if (m.n_vertices() != v.size())
    return "read " + std::to_string(m.n_vertices()) + " vertices from " + std::to_string(v.size()) + " v lines";
  if (m.n_faces() != layout.patches.size())
    return "read " + std::to_string(m.n_faces()) + " faces for " + std::to_string(layout.patches.size()) + " patches";
  for (auto vh : m.vertices()) {
    if (m.is_isolated(vh)) return "vertex " + std::to_string(vh.idx() + 1) + " is in no face";
    if (!m.is_manifold(vh)) return "vertex " + std::to_string(vh.idx() + 1) + " is not manifold";
  }
  if (eulerCharacteristic(m) != chi)
    return "V - E + F = " + std::to_string(eulerCharacteristic(m)) + ", the input has " + std::to_string(chi);
  for (int i = 0; i < numNodes; ++i)
    if (v[size_t(i)] != layout.nodes[size_t(i)].position)
      return "vertex " + std::to_string(i + 1) + " is not node " + std::to_string(i);
  std::vector<int> arcOfEdge(m.n_edges(), -1);
  for (int k = 0; k < int(layout.patches.size()); ++k) {
    const LayoutPatch& p = layout.patches[size_t(k)];
    const std::string at = "face " + std::to_string(k + 1) + ": ";
    std::vector<Mesh::HalfedgeHandle> hs;
    for (auto h : m.fh_range(Mesh::FaceHandle(k)))
      hs.push_back(h);
    size_t start = 0;
    while (start < hs.size() && m.from_vertex_handle(hs[start]).idx() != p.nodes[0])
      ++start;
    if (start == hs.size()) return at + "corner " + std::to_string(p.nodes[0] + 1) + " is missing";
    std::rotate(hs.begin(), hs.begin() + long(start), hs.end());
    size_t i = 0;
    for (size_t s = 0; s < p.nodes.size(); ++s) {
      const int a = p.arcs[s];
      const std::vector<OpenMesh::Vec3d>& points = layout.arcs[size_t(a)].points;
      if (i == hs.size() || m.from_vertex_handle(hs[i]).idx() != p.nodes[s])
        return at + "corner " + std::to_string(s) + " is not node " + std::to_string(p.nodes[s]);
      int last = p.forward[s] ? 0 : 2 * int(points.size()) - 2; // half step of the previous point along the side
      for (;; ++i) {
        if (i == hs.size()) return at + "ends inside side " + std::to_string(s);
        int& e = arcOfEdge[size_t(m.edge_handle(hs[i]).idx())];
        if (e >= 0 && e != a) return at + "an edge lies on arcs " + std::to_string(e) + " and " + std::to_string(a);
        e = a;
        const int to = m.to_vertex_handle(hs[i]).idx();
        if (to < numNodes) break;
        const int step = halfStepOnPolyline(points, v[size_t(to)]);
        if (step < 0) return at + "vertex " + std::to_string(to + 1) + " is not a point of arc " + std::to_string(a);
        if (p.forward[s] ? step <= last : step >= last)
          return at + "vertex " + std::to_string(to + 1) + " is out of order on arc " + std::to_string(a);
        last = step;
      }
      ++i;
    }
    if (i != hs.size()) return at + "has more corners than patch " + std::to_string(k);
  }
  for (auto eh : m.edges()) {
    const int a = arcOfEdge[size_t(eh.idx())];
    if (a < 0) return "edge " + std::to_string(eh.idx()) + " is on no arc";
    if (m.is_boundary(eh) != (layout.arcs[size_t(a)].candidate < 0))
      return "edge " + std::to_string(eh.idx()) + " of arc " + std::to_string(a) +
             (m.is_boundary(eh) ? " is a boundary edge" : " is no boundary edge");
  }
  return "";
}

std::string writeAndCheck(const LayoutCheck& layout, int chi) {
  TempDir tmp;
  const fs::path file = tmp.path / "base_complex.obj";
  std::ofstream out(file, std::ios::binary);
  writeBaseComplexObj(out, layout);
  out.close();
  return checkReadBack(file, layout, chi);
}

// How many arcs join two nodes that an earlier arc already joins.
int repeatedNodePairs(const LayoutCheck& layout) {
  std::set<std::pair<int, int>> seen;
  int repeated = 0;
  for (const LayoutArc& a : layout.arcs)
    repeated += !seen.insert(std::minmax(a.node0, a.node1)).second;
  return repeated;
}

// A layout of R x C patches: on a torus (closed), or on a cylinder with boundary rows 0 and C (open). Node (i, j) is
// at angle 2 pi i / R around the axis and at row j; arcs run along i (the rows) and then along j, with polylines of
// `segments` segments. With R = 2 every two arcs of a row join the same two nodes.
LayoutCheck gridLayout(int R, int C, bool closed, int segments) {
  const int rows = closed ? C : C + 1;
  const double tau = 2.0 * M_PI;
  auto at = [&](double u, double w) {
    if (!closed) return OpenMesh::Vec3d(std::cos(tau * u / R), std::sin(tau * u / R), w);
    const double r = 2.0 + std::cos(tau * w / C);
    return OpenMesh::Vec3d(r * std::cos(tau * u / R), r * std::sin(tau * u / R), std::sin(tau * w / C));
  };
  auto node = [&](int i, int j) { return (j % rows) * R + (i % R); };
  LayoutCheck lc;
  lc.valid = R >= 2 && (!closed || C >= 2);
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < R; ++i) {
      LayoutNode n;
      n.position = at(i, j);
      lc.nodes.push_back(n);
    }
  auto addArc = [&](int i, int j, int di, int dj) {
    LayoutArc a;
    a.node0 = node(i, j);
    a.node1 = node(i + di, j + dj);
    a.candidate = !closed && di == 1 && (j == 0 || j == C) ? -1 : int(lc.arcs.size());
    for (int t = 0; t <= segments; ++t)
      a.points.push_back(at(i + di * double(t) / segments, j + dj * double(t) / segments));
    a.points.front() = lc.nodes[size_t(a.node0)].position;
    a.points.back() = lc.nodes[size_t(a.node1)].position;
    lc.arcs.push_back(a);
  };
  for (int j = 0; j < rows; ++j)
    for (int i = 0; i < R; ++i)
      addArc(i, j, 1, 0); // arc j R + i
  for (int j = 0; j < C; ++j)
    for (int i = 0; i < R; ++i)
      addArc(i, j, 0, 1); // arc rows R + j R + i
  auto rowArc = [&](int i, int j) { return (j % rows) * R + (i % R); };
  auto columnArc = [&](int i, int j) { return rows * R + j * R + (i % R); };
  for (int j = 0; j < C; ++j)
    for (int i = 0; i < R; ++i) {
      LayoutPatch p;
      p.nodes = {node(i, j), node(i + 1, j), node(i + 1, j + 1), node(i, j + 1)};
      p.arcs = {rowArc(i, j), columnArc(i + 1, j), rowArc(i, j + 1), columnArc(i, j)};
      p.forward = {1, 1, 0, 0};
      p.quad = lc.valid;
      lc.patches.push_back(p);
    }
  return lc;
}

} // namespace

TEST(BaseComplexReadBack, TorusOfFourPatchesWithTheSameFourCorners) {
  const LayoutCheck lc = gridLayout(2, 2, true, 4);
  ASSERT_TRUE(lc.valid);
  for (const LayoutPatch& p : lc.patches) // all four patches have corners 0 to 3; each side's node pair twice
    EXPECT_EQ(std::set<int>(p.nodes.begin(), p.nodes.end()), (std::set<int>{0, 1, 2, 3}));
  EXPECT_EQ(repeatedNodePairs(lc), 4);
  EXPECT_EQ(writeAndCheck(lc, 0), "");
  EXPECT_EQ(writeAndCheck(gridLayout(3, 2, true, 3), 0), ""); // columns of two arcs between the same nodes
  EXPECT_EQ(writeAndCheck(gridLayout(3, 3, true, 2), 0), ""); // no repeated pair: unchanged
}

TEST(BaseComplexReadBack, CylinderWithTwoBoundaryArcsBetweenTheSameNodes) {
  const LayoutCheck lc = gridLayout(2, 1, false, 3);
  ASSERT_EQ(lc.arcs[0].candidate, -1);
  ASSERT_EQ(repeatedNodePairs(lc), 2); // both boundary rows
  EXPECT_EQ(writeAndCheck(lc, 0), "");
  EXPECT_EQ(writeAndCheck(gridLayout(2, 3, false, 2), 0), "");
}

// Three arcs between two nodes bound three two-sided patches of a sphere (not a quad layout, still a manifold
// file). Arc 1 is one segment, split at its middle; arc 2 at its inner point 1 of 3.
TEST(BaseComplexReadBack, ThreeArcsBetweenTwoNodes) {
  LayoutCheck lc;
  for (double z : {1.0, -1.0}) {
    LayoutNode n;
    n.position = OpenMesh::Vec3d(0, 0, z);
    lc.nodes.push_back(n);
  }
  const OpenMesh::Vec3d top(0, 0, 1), bottom(0, 0, -1);
  const std::vector<std::vector<OpenMesh::Vec3d>> polylines = {
      {top, OpenMesh::Vec3d(1, 0, 0), bottom}, {top, bottom}, {top, {-1, 1, 0.5}, {-1, -1, -0.5}, bottom}};
  for (int a = 0; a < 3; ++a) {
    LayoutArc arc;
    arc.node0 = 0;
    arc.node1 = 1;
    arc.candidate = a;
    arc.points = polylines[size_t(a)];
    lc.arcs.push_back(arc);
  }
  for (int a = 0; a < 3; ++a) {
    LayoutPatch p;
    p.nodes = std::vector<int>{0, 1};
    p.arcs = std::vector<int>{a, (a + 1) % 3};
    p.forward = std::vector<char>{1, 0};
    lc.patches.push_back(p);
  }
  EXPECT_EQ(writeAndCheck(lc, 2), "");
  std::ostringstream s;
  writeBaseComplexObj(s, lc);
  EXPECT_NE(s.str().find("\n# arc 1\nv 0 0 0\n# arc 2\nv -1 1 0.5\nf 1 2 3\nf 1 3 2 4\nf 1 4 2\n"), std::string::npos)
      << s.str(); // arc 1 split at its middle, arc 2 at its point 1
}

// A loop bounds two disks of a sphere: it gets two vertices, so the file has two triangles on three edges.
TEST(BaseComplexReadBack, LoopGetsTwoVertices) {
  LayoutCheck lc;
  lc.nodes.resize(1);
  lc.nodes[0].position = OpenMesh::Vec3d(1, 0, 0);
  LayoutArc loop;
  loop.node0 = loop.node1 = 0;
  loop.candidate = 0;
  loop.points = {{1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}, {1, 0, 0}};
  lc.arcs.push_back(loop);
  for (char forward : {1, 0}) {
    LayoutPatch p;
    p.nodes.push_back(0);
    p.arcs.push_back(0);
    p.forward.push_back(forward);
    lc.patches.push_back(p);
  }
  EXPECT_EQ(writeAndCheck(lc, 2), "");
  std::ostringstream s;
  writeBaseComplexObj(s, lc);
  EXPECT_NE(s.str().find("\nv 0 1 0\nv -1 0 0\nf 1 2 3\nf 1 3 2\n"), std::string::npos) << s.str();
}

// The checker sees the faults a reader meets: a merged edge (two faces with the same four corners), a face that is
// not its patch, an extra vertex off its arc.
TEST(BaseComplexReadBack, CheckerRejectsBrokenFiles) {
  const LayoutCheck lc = gridLayout(2, 2, true, 4);
  TempDir tmp;
  auto check = [&](const std::string& text, const LayoutCheck& layout) {
    const fs::path f = tmp.path / "b.obj";
    std::ofstream(f, std::ios::binary) << text;
    return checkReadBack(f, layout, 0);
  };
  std::ostringstream good;
  writeBaseComplexObj(good, lc);
  ASSERT_EQ(check(good.str(), lc), "");
  // The nodes and the corners alone: every side's node pair is an edge of two arcs, which the reader merges.
  std::string merged;
  std::istringstream in(good.str());
  const int numNodes = int(lc.nodes.size());
  int vertexLines = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("v ", 0) == 0 && vertexLines++ < numNodes) merged += line + "\n";
    if (line.rfind("f ", 0) != 0) continue;
    std::istringstream ls(line.substr(2));
    merged += "f";
    for (int i; ls >> i;)
      if (i <= numNodes) merged += " " + std::to_string(i);
    merged += "\n";
  }
  EXPECT_NE(check(merged, lc), "");
  LayoutCheck swapped = lc;
  std::swap(swapped.patches[0], swapped.patches[1]);
  EXPECT_NE(check(good.str(), swapped), "");
  LayoutCheck moved = lc;
  moved.arcs[1].points[2][0] += 1.0 / 1024; // arc 1 repeats arc 0's nodes and is split at its point 2
  EXPECT_NE(check(good.str(), moved), "");
  LayoutCheck open = lc;
  open.arcs[5].candidate = -1;
  EXPECT_NE(check(good.str(), open), "");
}

namespace {

// Solves the mesh with a node limit and writes its files; checks the best layout's and every tie's base_complex.obj.
// Returns how many of those layouts have two arcs between the same two nodes.
int solveAndCheck(const std::string& name, const Mesh& mesh, int nodeLimit, int expectPatches = -1) {
  LayoutPipeline pl(std::make_shared<Mesh>(mesh));
  SolverOptions so;
  so.nodeLimit = nodeLimit;
  so.maxTies = 4;
  const LayoutSolution sol = pl.solve(1000, so);
  EXPECT_NE(sol.best(), nullptr) << name;
  if (!sol.best()) return 0;
  if (expectPatches >= 0) {
    EXPECT_EQ(int(sol.best()->patches.size()), expectPatches) << name;
  }
  TempDir tmp;
  writeRunFiles(tmp.path.string(), pl, &sol, so, "{}\n");
  const int chi = eulerCharacteristic(mesh);
  int repeated = 0;
  for (size_t k = 0; k < sol.ties.size(); ++k) {
    const LayoutCheck& lc = sol.ties[k];
    EXPECT_TRUE(lc.valid) << name;
    const fs::path file =
        k == 0 ? tmp.path / "base_complex.obj" : tmp.path / ("tie_" + std::to_string(k + 1)) / "base_complex.obj";
    EXPECT_EQ(checkReadBack(file, lc, chi), "") << name << ", " << file.filename() << " of layout " << k;
    repeated += repeatedNodePairs(lc) > 0;
  }
  return repeated;
}

// A torus of 16 irregular vertices whose optimal layout has 16 patches, four arcs of it repeating another arc's
// nodes (measured, so the test asks for it).
Mesh torus16() {
  TorusOptions o;
  o.ringSegments = 16;
  o.tubeSegments = 20;
  return makeTorusWithDefects(o);
}

} // namespace

TEST(BaseComplexReadBack, SolvedTorusWithTwoArcsBetweenTheSameNodes) {
  EXPECT_GT(solveAndCheck("torus 16 x 20", torus16(), 20000, 16), 0);
  TorusOptions small;
  small.defectPairs = 1;
  small.ringSegments = small.tubeSegments = 6;
  EXPECT_GT(solveAndCheck("torus 6 x 6", makeTorusWithDefects(small), 20000), 0);
}

TEST(BaseComplexReadBack, SeveralComponents) {
  EXPECT_GT(solveAndCheck("torus and cube", qltest::disjointUnion({torus16(), makeSubdividedCube(2)}), 20000), 0);
}

TEST(BaseComplexReadBack, RealMeshes) {
  QL_SKIP_WITHOUT_MESHES();
  for (const char* name : {"joint_qf_2k.obj", "cup_qf_1k.obj", "open/inspired_mesh_quads_conjugate_open.obj"}) {
    const std::string path = qltest::meshDir() + "/" + name;
    if (!fs::exists(path)) continue;
    const int repeated = solveAndCheck(name, loadQuadMesh(path), 2000);
    if (std::string(name) == "joint_qf_2k.obj") {
      EXPECT_GT(repeated, 0) << name;
    }
  }
}
