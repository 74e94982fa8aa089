// Open meshes (ALGORITHM.md 9): the boundary as fixed layout arcs, candidates that end on it, the matching gadget
// that lets a port be covered by the boundary, and the exported base complex of an open mesh, read back by a
// checker of its own (it parses the OBJ text and does not use the arrangement code).
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <iterator>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/output/layout_writers.h"
#include "algo/pipeline/pipeline.h"
#include "algo/solve/boundary_gadget.h"
#include "mesh_with_hole.h"
#include "polyominoes.h"
#include "test_helpers.h"

using namespace ql;
using qltest::Cell;
using qltest::gridMesh;
using qltest::rectangle;
using qltest::randomPolyomino;
using qltest::withoutFace;

namespace {

// A tube of n x m cells round the z axis: two boundary loops, no corner.
Mesh tubeMesh(int n, int m) {
  Mesh mesh;
  std::vector<Mesh::VertexHandle> v;
  for (int j = 0; j <= m; ++j)
    for (int k = 0; k < n; ++k) {
      const double a = 2 * M_PI * k / n;
      v.push_back(mesh.add_vertex(Mesh::Point(std::cos(a), std::sin(a), j)));
    }
  auto id = [&](int k, int j) { return v[size_t(j * n + (k % n))]; };
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < n; ++k)
      mesh.add_face(std::vector<Mesh::VertexHandle>{id(k, j), id(k + 1, j), id(k + 1, j + 1), id(k, j + 1)});
  return mesh;
}

struct ObjMesh {
  std::vector<std::array<double, 3>> v;
  std::vector<std::vector<int>> f;
  int nodes = -1; // the node count of the first line (vertices 0 .. nodes - 1; the others split arcs)
};

ObjMesh parseObjText(const std::string& text) {
  ObjMesh d;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    const std::string header = "# quadlayout base complex: ";
    if (d.nodes < 0 && line.rfind(header, 0) == 0) d.nodes = std::stoi(line.substr(header.size()));
    std::istringstream ls(line);
    std::string tag;
    ls >> tag;
    if (tag == "v") {
      std::array<double, 3> p{};
      ls >> p[0] >> p[1] >> p[2];
      d.v.push_back(p);
    } else if (tag == "f") {
      std::vector<int> idx;
      int i;
      while (ls >> i)
        idx.push_back(i - 1);
      d.f.push_back(idx);
    }
  }
  return d;
}

int valenceOf(const Mesh& m, Mesh::VertexHandle vh) {
  return int(m.valence(vh));
}

// Checks an exported base complex of an open mesh: faces of four node corners and no repeated vertex, every edge in
// one or two faces (two: used once each way), each vertex one fan, the input's Euler characteristic and number of
// boundary loops, every irregular vertex a node of its own valence at its own position (boundary corners and
// boundary vertices of valence >= 4 included), every other boundary node of valence 3 (a separatrix ends there),
// every other inner node of valence 4, and every vertex past the nodes (one that splits an arc) of valence 2.
// Returns "" when everything holds.
std::string checkOpenBaseComplex(const std::string& text, const Mesh& mesh) {
  const ObjMesh d = parseObjText(text);
  const int V = int(d.v.size());
  if (d.nodes < 0 || d.nodes > V) return "the first line does not give the node count";
  std::set<std::pair<int, int>> directed;
  for (size_t fi = 0; fi < d.f.size(); ++fi) {
    const auto& f = d.f[fi];
    const size_t n = f.size();
    if (std::count_if(f.begin(), f.end(), [&](int x) { return x < d.nodes; }) != 4 ||
        std::set<int>(f.begin(), f.end()).size() != n)
      return "face " + std::to_string(fi) + " does not have four node corners and no repeated vertex";
    for (size_t k = 0; k < n; ++k) {
      if (f[k] < 0 || f[k] >= V) return "face " + std::to_string(fi) + " has a bad index";
      if (!directed.insert({f[k], f[(k + 1) % n]}).second)
        return "edge " + std::to_string(f[k]) + "-" + std::to_string(f[(k + 1) % n]) + " is used twice one way";
    }
  }
  int numEdges = 0;
  std::vector<int> degree(V, 0), faces(V, 0);
  std::map<int, int> nextOnBoundary; // boundary arc b -> a where a face holds a -> b and no face b -> a
  for (const auto& [a, b] : directed) {
    const bool back = directed.count({b, a}) > 0;
    if (a < b || !back) {
      ++numEdges;
      ++degree[a];
      ++degree[b];
    }
    if (back) continue;
    if (nextOnBoundary.count(b)) return "node " + std::to_string(b) + " is pinched";
    nextOnBoundary[b] = a;
  }
  int loops = 0;
  std::set<int> seen;
  for (const auto& kv : nextOnBoundary) {
    if (seen.count(kv.first)) continue;
    ++loops;
    for (int x = kv.first; !seen.count(x); x = nextOnBoundary.at(x)) {
      seen.insert(x);
      if (!nextOnBoundary.count(nextOnBoundary.at(x))) return "open boundary chain";
    }
  }
  for (const auto& f : d.f)
    for (int x : f)
      ++faces[x];
  for (int v = 0; v < V; ++v) {
    if (faces[v] == 0) return "node " + std::to_string(v) + " is in no face";
    const bool onBoundary = nextOnBoundary.count(v) > 0;
    if (degree[v] != faces[v] + (onBoundary ? 1 : 0)) return "node " + std::to_string(v) + " is not one fan";
  }
  const int chi = int(mesh.n_vertices()) - int(mesh.n_edges()) + int(mesh.n_faces());
  if (V - numEdges + int(d.f.size()) != chi)
    return "Euler characteristic " + std::to_string(V - numEdges + int(d.f.size())) + " != " + std::to_string(chi);
  int meshLoops = 0;
  {
    std::set<int> done;
    for (auto heh : mesh.halfedges())
      if (mesh.is_boundary(heh) && !done.count(heh.idx())) {
        ++meshLoops;
        for (auto h = heh; !done.count(h.idx()); h = mesh.next_halfedge_handle(h))
          done.insert(h.idx());
      }
  }
  if (loops != meshLoops) return std::to_string(loops) + " boundary loops, the mesh has " + std::to_string(meshLoops);
  std::map<std::array<double, 3>, int> nodeAt;
  for (int v = 0; v < d.nodes; ++v)
    nodeAt[d.v[v]] = v;
  std::set<int> special;
  for (auto vh : mesh.vertices()) {
    const bool b = mesh.is_boundary(vh);
    const int val = valenceOf(mesh, vh);
    if (val == (b ? 3 : 4)) continue;
    auto p = mesh.point(vh);
    auto it = nodeAt.find({p[0], p[1], p[2]});
    if (it == nodeAt.end()) return "irregular vertex " + std::to_string(vh.idx()) + " is no node";
    if (degree[it->second] != val)
      return "irregular vertex " + std::to_string(vh.idx()) + " has valence " + std::to_string(degree[it->second]);
    if (nextOnBoundary.count(it->second) != (b ? 1u : 0u))
      return "vertex " + std::to_string(vh.idx()) + " is on the boundary in one mesh only";
    special.insert(it->second);
  }
  for (int v = 0; v < V; ++v) {
    if (special.count(v)) continue;
    const int want = v >= d.nodes ? 2 : nextOnBoundary.count(v) ? 3 : 4;
    if (degree[v] != want)
      return "node " + std::to_string(v) + " has valence " + std::to_string(degree[v]) + ", not " +
             std::to_string(want);
  }
  return "";
}

std::string baseComplexText(const LayoutCheck& lc) {
  std::ostringstream s;
  writeBaseComplexObj(s, lc);
  return s.str();
}

LayoutSolution solveWith(const LayoutPipeline& pl, SolverMethod method, double seconds = 30) {
  SolverOptions so;
  so.method = method;
  so.timeLimitSeconds = seconds;
  return pl.solve(1000, so);
}

} // namespace

TEST(OpenMeshes, RectangleIsOnePatchWithItsFourCorners) {
  auto mesh = std::make_shared<Mesh>(gridMesh(rectangle(5, 3)));
  LayoutPipeline pl(mesh);
  EXPECT_EQ(pl.topology().boundaryLoops, 1);
  EXPECT_EQ(pl.topology().irregularVertices.size(), 4u); // the corners (valence 2)
  EXPECT_TRUE(pl.topology().ports.empty());
  EXPECT_TRUE(pl.candidates().candidates.empty());
  EXPECT_TRUE(pl.initialIsLayout());
  EXPECT_EQ(pl.initial().numPatches, 1);
  LayoutSolution sol = solveWith(pl, SolverMethod::BranchAndBound);
  ASSERT_EQ(sol.solver.status, SolverStatus::Optimal) << sol.solver.failure;
  ASSERT_NE(sol.best(), nullptr);
  const LayoutCheck& lc = *sol.best();
  EXPECT_TRUE(lc.valid);
  EXPECT_EQ(lc.patches.size(), 1u);
  EXPECT_EQ(lc.nodes.size(), 4u);
  EXPECT_EQ(lc.numCrossings(), 0);
  for (int p : lc.patchOfFace)
    EXPECT_EQ(p, 0);
  EXPECT_EQ(checkOpenBaseComplex(baseComplexText(lc), *mesh), "");
}

// An L of three 2x2 blocks: the reflex corner (a boundary vertex of valence 4) has two ports, each covered by the
// straight walk of length 2 to the far boundary (any turned candidate costs at least 3), which cuts the L into its
// three blocks.
TEST(OpenMeshes, LShapeIsCutIntoItsThreeBlocks) {
  std::set<Cell> cells = rectangle(4, 4);
  for (int i = 2; i < 4; ++i)
    for (int j = 2; j < 4; ++j)
      cells.erase({i, j});
  auto mesh = std::make_shared<Mesh>(gridMesh(cells));
  LayoutPipeline pl(mesh);
  ASSERT_EQ(pl.topology().ports.size(), 2u);
  int toBoundary = 0;
  for (const Candidate& c : pl.candidates().candidates) {
    toBoundary += c.endsOnBoundary();
    EXPECT_GE(candidateEnergy(c, 1000), 2000);
  }
  EXPECT_EQ(pl.candidates().stats.toBoundary, toBoundary);
  EXPECT_GE(toBoundary, 2);
  EXPECT_TRUE(pl.boundaryPorts().active());
  for (SolverMethod m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    LayoutSolution sol = solveWith(pl, m);
    ASSERT_EQ(sol.solver.status, SolverStatus::Optimal) << toString(m) << ": " << sol.solver.failure;
    EXPECT_EQ(sol.solver.energy, 4000) << toString(m);
    ASSERT_EQ(sol.solver.best.size(), 2u) << toString(m);
    for (int id : sol.solver.best) {
      const Candidate& c = pl.candidates().candidates[size_t(id)];
      EXPECT_TRUE(c.endsOnBoundary());
      EXPECT_EQ(c.X, 2);
      EXPECT_EQ(c.Y, 0);
    }
    const LayoutCheck& lc = *sol.best();
    ASSERT_TRUE(lc.valid);
    EXPECT_EQ(lc.patches.size(), 3u);
    EXPECT_EQ(checkOpenBaseComplex(baseComplexText(lc), *mesh), "") << toString(m);
    // Labels: one per block, three different ones.
    std::map<Cell, int> labelOfBlock;
    int f = 0;
    for (const Cell& c : cells) { // gridMesh adds the faces in this order
      const Cell block{c.first / 2, c.second / 2};
      auto it = labelOfBlock.find(block);
      if (it == labelOfBlock.end())
        labelOfBlock[block] = lc.patchOfFace[size_t(f)];
      else
        EXPECT_EQ(it->second, lc.patchOfFace[size_t(f)]) << "face " << f;
      ++f;
    }
    std::set<int> labels;
    for (const auto& kv : labelOfBlock)
      labels.insert(kv.second);
    EXPECT_EQ(labels.size(), 3u);
  }
}

// Without any corner or irregular vertex a tube is one annulus: no selection (there is only the empty one) is a
// quad layout, and the solver says so instead of returning the base complex.
// Fixings and incumbents name candidates; on an open mesh the pipeline maps them onto the extended matching graph,
// so an unknown id or an incumbent that is no exact cover of the ports is a clear InputError, not a solver fault.
TEST(OpenMeshes, BadFixingsAndIncumbentsAreInputErrors) {
  std::set<Cell> cells = rectangle(4, 4);
  for (int i = 2; i < 4; ++i)
    for (int j = 2; j < 4; ++j)
      cells.erase({i, j});
  LayoutPipeline pl(std::make_shared<Mesh>(gridMesh(cells)));
  ASSERT_TRUE(pl.boundaryPorts().active());
  const int n = int(pl.candidates().candidates.size());
  SolverOptions in, out, partial;
  in.forceIn = {n}; // the first gadget edge's id: not a candidate
  out.forceOut = {-1};
  partial.incumbent = {pl.initialSelection().front()}; // covers one of the two ports
  for (const SolverOptions* o : {&in, &out, &partial}) {
    try {
      pl.solve(1000, *o);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_TRUE(m.find("does not exist") != std::string::npos || m.find("exactly once") != std::string::npos) << m;
    }
  }
}

// Hand-made polylines on the boundary of a small L (cells (0,0), (1,0), (0,1)): the edge from the reflex corner
// (1,1) to the corner (2,1) runs along the boundary, which overlaps a fixed arc (a cut of that candidate alone); a
// polyline that passes through the regular boundary vertex (1,0) is rejected with the vertex named.
TEST(OpenMeshes, PolylinesAlongOrThroughTheBoundaryAreRejected) {
  const Mesh mesh = gridMesh({{0, 0}, {1, 0}, {0, 1}});
  const QuadTopology topo = buildQuadTopology(mesh);
  auto vertexAt = [&](double x, double y) -> Mesh::VertexHandle {
    for (auto vh : mesh.vertices())
      if (mesh.point(vh)[0] == x && mesh.point(vh)[1] == y) return vh;
    return Mesh::VertexHandle();
  };
  auto halfedge = [&](double x0, double y0, double x1, double y1) {
    return mesh.find_halfedge(vertexAt(x0, y0), vertexAt(x1, y1)).idx();
  };
  ASSERT_TRUE(topo.irregular(vertexAt(1, 1).idx()));
  ASSERT_TRUE(topo.irregular(vertexAt(2, 1).idx()));
  ASSERT_FALSE(topo.irregular(vertexAt(1, 0).idx()));
  CandidateSet set;
  auto add = [&](std::vector<int> halfedges) {
    Candidate c;
    c.id = int(set.candidates.size());
    c.X = int(halfedges.size());
    for (int h : halfedges)
      c.explicitPieces.emplace_back().halfedge = h;
    set.candidates.push_back(c);
  };
  add({halfedge(1, 1, 2, 1)});                       // along the boundary, corner to corner
  add({halfedge(1, 1, 1, 0), halfedge(1, 0, 2, 0)}); // through the boundary vertex (1, 0)
  LayoutCheck along = checkLayout(mesh, topo, set, {0});
  EXPECT_FALSE(along.valid);
  ASSERT_EQ(along.defects.size(), 1u);
  EXPECT_EQ(along.defects[0].kind, LayoutDefect::Overlap);
  EXPECT_EQ(along.defects[0].cut.S, std::vector<int>{0});
  try {
    checkLayout(mesh, topo, set, {1});
    ADD_FAILURE() << "a polyline through a boundary vertex was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("passes through boundary vertex " + std::to_string(vertexAt(1, 0).idx())),
              std::string::npos)
        << e.what();
  }
}

TEST(OpenMeshes, TubeWithoutCornersHasNoLayout) {
  auto mesh = std::make_shared<Mesh>(tubeMesh(8, 3));
  LayoutPipeline pl(mesh);
  EXPECT_EQ(pl.topology().boundaryLoops, 2);
  EXPECT_TRUE(pl.topology().irregularVertices.empty());
  EXPECT_FALSE(pl.initialIsLayout());
  for (SolverMethod m : {SolverMethod::BranchAndBound, SolverMethod::GlpkNoGood}) {
    LayoutSolution sol = solveWith(pl, m);
    EXPECT_EQ(sol.solver.status, SolverStatus::Infeasible) << toString(m);
    EXPECT_TRUE(sol.solver.best.empty()) << toString(m);
    EXPECT_FALSE(sol.solver.failure.empty()) << toString(m);
  }
}

// A subdivided cube with one face removed: eight interior irregular vertices (valence 3) and a square hole whose
// four corners are boundary vertices of valence 4 (two ports each). Both solvers reach one energy, and the
// exported layout is an open quad mesh with the hole as its boundary.
TEST(OpenMeshes, CubeWithAHoleIsSolvedAlikeByBothSolvers) {
  for (int drop : {4, 13}) {
    auto mesh = std::make_shared<Mesh>(withoutFace(makeSubdividedCube(3), drop));
    validateQuadMesh(*mesh, "cube with a hole");
    LayoutPipeline pl(mesh);
    EXPECT_EQ(pl.topology().boundaryLoops, 1);
    EXPECT_TRUE(pl.initialIsLayout());
    LayoutSolution ours = solveWith(pl, SolverMethod::BranchAndBound);
    LayoutSolution glpk = solveWith(pl, SolverMethod::GlpkNoGood);
    ASSERT_EQ(ours.solver.status, SolverStatus::Optimal) << ours.solver.failure;
    ASSERT_EQ(glpk.solver.status, SolverStatus::Optimal) << glpk.solver.failure;
    EXPECT_EQ(ours.solver.energy, glpk.solver.energy) << "face " << drop;
    ASSERT_NE(ours.best(), nullptr);
    EXPECT_TRUE(ours.best()->valid);
    EXPECT_LE(ours.solver.energy, pl.initial().energy * 1000);
    EXPECT_EQ(checkOpenBaseComplex(baseComplexText(*ours.best()), *mesh), "") << "face " << drop;
    for (int id : ours.solver.best)
      EXPECT_LT(id, int(pl.candidates().candidates.size()));
  }
}

// The gadget: for every set of terminals taken by boundary candidates, the completion is a perfect matching of the
// extended graph, and it is the only one holding exactly those candidates (counted by brute force).
TEST(OpenMeshes, BoundaryGadgetCompletesEachSelectionInExactlyOneWay) {
  for (int K = 1; K <= 5; ++K) {
    for (int extra = 0; extra < 2; ++extra) {
      // Ports 0..P-1, where ports 0..K-1 have a boundary candidate each and the others pair up among themselves.
      const int P = K + 2 * extra + (K % 2);
      CandidateSet set;
      for (int p = 0; p < K; ++p) {
        Candidate c;
        c.id = int(set.candidates.size());
        c.port0 = p;
        c.X = 1;
        set.candidates.push_back(c);
      }
      for (int p = 0; p < P; ++p)
        for (int q = p + 1; q < P; ++q) {
          Candidate c;
          c.id = int(set.candidates.size());
          c.port0 = p;
          c.port1 = q;
          c.X = 1;
          set.candidates.push_back(c);
        }
      const BoundaryPorts bp = boundaryPorts(set, P);
      ASSERT_TRUE(bp.active());
      const LayoutProblem prob = layoutProblem(set, P, bp, 1000);
      const int N = prob.numPorts, numEdges = int(prob.candidates.size());
      ASSERT_EQ(N % 2, 0);
      // Every perfect matching, by brute force: match the lowest free node with each neighbour in turn.
      std::map<std::vector<int>, int> matchingsOfSelection;
      std::vector<int> chosen;
      std::vector<char> used(size_t(N), 0);
      std::function<void()> rec = [&]() {
        int u = 0;
        while (u < N && used[size_t(u)])
          ++u;
        if (u == N) {
          std::vector<int> sorted = chosen;
          std::sort(sorted.begin(), sorted.end());
          ++matchingsOfSelection[candidatesOf(bp, sorted)];
          EXPECT_EQ(completeSelection(bp, set, candidatesOf(bp, sorted)), sorted);
          return;
        }
        for (int e = 0; e < numEdges; ++e) {
          const MatchingEdge& me = prob.candidates[size_t(e)];
          if ((me.a != u && me.b != u) || used[size_t(me.a)] || used[size_t(me.b)]) continue;
          used[size_t(me.a)] = used[size_t(me.b)] = 1;
          chosen.push_back(e);
          rec();
          chosen.pop_back();
          used[size_t(me.a)] = used[size_t(me.b)] = 0;
        }
      };
      rec();
      ASSERT_FALSE(matchingsOfSelection.empty());
      for (const auto& kv : matchingsOfSelection)
        EXPECT_EQ(kv.second, 1) << "K " << K << ": a selection with several matchings";
      // Every exact cover of the ports by candidates has one: count the covers by brute force over subsets.
      const int C = int(set.candidates.size());
      int covers = 0;
      if (C <= 20)
        for (int mask = 0; mask < (1 << C); ++mask) {
          std::vector<int> cover(size_t(P), 0), sel;
          for (int i = 0; i < C; ++i)
            if (mask >> i & 1) {
              sel.push_back(i);
              ++cover[size_t(set.candidates[size_t(i)].port0)];
              if (set.candidates[size_t(i)].port1 >= 0) ++cover[size_t(set.candidates[size_t(i)].port1)];
            }
          if (std::all_of(cover.begin(), cover.end(), [](int n) { return n == 1; })) {
            ++covers;
            EXPECT_EQ(matchingsOfSelection.count(sel), 1u) << "an exact cover without a matching";
          }
        }
      if (C <= 20) {
        EXPECT_EQ(covers, int(matchingsOfSelection.size())) << "K " << K;
      }
    }
  }
}

// The open meshes of the real-mesh folder: solved to optimality, GLPK's loop agrees, and the exported layout
// passes the checker.
TEST(OpenMeshes, RealOpenMeshesAreSolvedAndExported) {
  QL_SKIP_WITHOUT_MESHES();
  const std::string dir = qltest::meshDir() + "/open";
  if (!std::filesystem::is_directory(dir)) GTEST_SKIP() << dir << " is absent";
  std::vector<std::string> paths;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".obj") paths.push_back(e.path().string());
  std::sort(paths.begin(), paths.end());
  ASSERT_FALSE(paths.empty());
  for (const std::string& path : paths) {
    LayoutPipeline pl(std::make_shared<Mesh>(loadQuadMesh(path)));
    EXPECT_GT(pl.topology().boundaryLoops, 0) << path;
    LayoutSolution ours = solveWith(pl, SolverMethod::BranchAndBound, 60);
    ASSERT_NE(ours.best(), nullptr) << path;
    EXPECT_TRUE(ours.best()->valid) << path;
    EXPECT_LE(ours.solver.energy, pl.initial().energy * 1000) << path;
    EXPECT_EQ(checkOpenBaseComplex(baseComplexText(*ours.best()), pl.mesh()), "") << path;
    if (ours.solver.status != SolverStatus::Optimal) continue;
    LayoutSolution glpk = solveWith(pl, SolverMethod::GlpkNoGood, 60);
    if (glpk.solver.status == SolverStatus::Optimal) {
      EXPECT_EQ(glpk.solver.energy, ours.solver.energy) << path;
    }
  }
}

namespace {} // namespace

// Random planar open meshes with notches and holes (a fixed seed): every layout is valid and passes the checker,
// ties are different selections, and GLPK's loop reaches the branch-and-bound's optimal energy.
TEST(OpenMeshes, RandomPolyominoesAreLaidOutAlikeByBothSolvers) {
  std::mt19937 rng(20261213);
  int shapes = 0, compared = 0, withTies = 0;
  while (shapes < 100) {
    const std::set<Cell> cells = randomPolyomino(rng);
    if (cells.empty()) continue;
    ++shapes;
    auto mesh = std::make_shared<Mesh>(gridMesh(cells));
    LayoutPipeline pl(mesh);
    SolverOptions so;
    so.nodeLimit = 5000;
    so.maxTies = 16;
    LayoutSolution ours = pl.solve(1000, so);
    ASSERT_NE(ours.best(), nullptr) << "shape " << shapes;
    EXPECT_TRUE(ours.best()->valid) << "shape " << shapes;
    // Equal-energy layouts are different selections (one matching per selection: no tie repeats).
    std::set<std::vector<int>> distinct(ours.solver.ties.begin(), ours.solver.ties.end());
    EXPECT_EQ(distinct.size(), ours.solver.ties.size()) << "shape " << shapes;
    withTies += ours.solver.ties.size() > 1;
    for (size_t k = 0; k < ours.ties.size(); ++k) {
      EXPECT_TRUE(ours.ties[k].valid) << "shape " << shapes << " tie " << k;
    }
    EXPECT_EQ(checkOpenBaseComplex(baseComplexText(*ours.best()), *mesh), "") << "shape " << shapes;
    if (ours.solver.status != SolverStatus::Optimal) continue;
    LayoutSolution glpk = solveWith(pl, SolverMethod::GlpkNoGood, 20);
    if (glpk.solver.status != SolverStatus::Optimal) continue;
    EXPECT_EQ(glpk.solver.energy, ours.solver.energy) << "shape " << shapes;
    ++compared;
  }
  EXPECT_GE(compared, 80);
  EXPECT_GT(withTies, 0) << "no shape had equal-energy layouts: the tie check saw nothing";
}
