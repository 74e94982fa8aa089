// The exact arrangement and the quad-layout test (ALGORITHM.md 6, 7.1) on generated and real meshes: base
// complexes, cuts of matching selections, explicit pieces, and concurrent checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "algo/arrangement/arrangement.h"
#include "algo/arrangement/arrangement_overlaps.h"
#include "algo/candidates/candidates.h"
#include "algo/candidates/separatrices.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "algo/solve/matching.h"
#include "family_helpers.h"
#include "test_helpers.h"

using namespace ql;

namespace {

// Labels by a flood fill over mesh faces across edges no selected (edge-only) polyline runs along.
std::vector<int> floodLabels(const QuadTopology& t, const CandidateSet& set, const std::vector<int>& sel) {
  std::vector<char> cut(t.numEdges, 0);
  for (int id : sel)
    for (const PolylinePiece& p : candidatePieces(t, set.candidates[id]))
      cut[p.halfedge / 2] = 1;
  std::vector<int> label(t.numFaces, -1);
  int n = 0;
  for (int f0 = 0; f0 < t.numFaces; ++f0) {
    if (label[f0] >= 0) continue;
    std::vector<int> stack{f0};
    label[f0] = n;
    while (!stack.empty()) {
      int f = stack.back();
      stack.pop_back();
      for (int k = 0; k < 4; ++k) {
        int h = t.faceCorner(f, k), g = t.face[h ^ 1];
        if (!cut[h / 2] && g >= 0 && label[g] < 0) {
          label[g] = n;
          stack.push_back(g);
        }
      }
    }
    ++n;
  }
  return label;
}

// Two labellings agree up to renaming.
bool sameUpToRenaming(const std::vector<int>& a, const std::vector<int>& b) {
  if (a.size() != b.size()) return false;
  std::map<int, int> ab, ba;
  for (size_t i = 0; i < a.size(); ++i) {
    if (ab.emplace(a[i], b[i]).first->second != b[i]) return false;
    if (ba.emplace(b[i], a[i]).first->second != a[i]) return false;
  }
  return true;
}

void checkBaseComplex(const Mesh& mesh, const std::string& name) {
  QuadTopology topo = buildQuadTopology(mesh);
  InitialLayout init = traceInitialSeparatrices(topo);
  CandidateOptions co;
  co.maxWid = 0; // the Y = 0 candidates suffice here
  CandidateSet set = findCandidates(topo, co);
  std::vector<int> sel;
  for (const Candidate& c : set.candidates)
    if (c.Y == 0) sel.push_back(c.id);
  ASSERT_EQ(sel.size(), init.separatrices.size()) << name;
  LayoutCheck lc = checkLayout(mesh, topo, set, sel);
  EXPECT_TRUE(lc.valid) << name;
  EXPECT_EQ(lc.euler, topo.euler) << name;
  EXPECT_EQ(int(lc.patches.size()), init.numPatches) << name;
  EXPECT_TRUE(lc.defects.empty()) << name;
  for (const LayoutNode& n : lc.nodes) {
    if (n.irregular)
      EXPECT_EQ(n.valence, topo.valence[n.vertex]) << name;
    else
      EXPECT_EQ(n.valence, 4) << name;
  }
  EXPECT_TRUE(sameUpToRenaming(lc.patchOfFace, floodLabels(topo, set, sel))) << name;
  // The fast mode agrees.
  LayoutCheck fast = checkLayout(mesh, topo, set, sel, ArrangementOptions{false, false, true});
  EXPECT_TRUE(fast.valid) << name;
  EXPECT_EQ(fast.patches.size(), lc.patches.size()) << name;
}

TEST(ArrangementMeshes, GeneratedBaseComplexesAreValidLayouts) {
  checkBaseComplex(makeSubdividedCube(4), "cube 4");
  checkBaseComplex(makeTorusWithDefects(), "torus with defects");
  checkBaseComplex(makeSpiralBlob(), "spiral blob");
}

TEST(ArrangementMeshes, RealBaseComplexesAreValidLayouts) {
  QL_SKIP_WITHOUT_MESHES();
  // Meshes up to ~4 MB (about 50k faces); the 200k-face mesh is left to the benchmarks.
  auto meshes = qltest::realMeshes(4u << 20);
  ASSERT_FALSE(meshes.empty());
  for (const std::string& path : meshes)
    checkBaseComplex(loadQuadMesh(path), path);
}

// Every cut the oracle returns must be violated by the selection it came from (S inside, C outside).
TEST(ArrangementMeshes, CutsOfMatchingSelectionsAreViolatedByThem) {
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("spiral blob", makeSpiralBlob());
  meshes.emplace_back("torus", makeTorusWithDefects());
  if (!qltest::meshDir().empty())
    for (const char* f : {"bunny_qf_1k.obj", "cup_qf_1k.obj", "fandisk_qf_1k.obj"}) {
      std::string p = qltest::meshDir() + "/" + f;
      if (std::filesystem::exists(p)) meshes.emplace_back(f, loadQuadMesh(p));
    }
  for (const auto& [name, mesh] : meshes) {
    QuadTopology topo = buildQuadTopology(mesh);
    CandidateSet set = findCandidates(topo);
    std::vector<MatchingEdge> edges;
    for (const Candidate& c : set.candidates)
      edges.push_back(MatchingEdge{c.port0, c.port1, candidateEnergy(c, 1000)});
    MatchingResult m = minWeightPerfectMatching(int(topo.ports.size()), edges);
    ASSERT_TRUE(m.feasible) << name;
    LayoutCheck lc = checkLayout(mesh, topo, set, m.edges);
    LayoutCheck fast = checkLayout(mesh, topo, set, m.edges, ArrangementOptions{false, false, true});
    EXPECT_EQ(lc.valid, fast.valid) << name;
    ASSERT_EQ(lc.defects.size(), fast.defects.size()) << name;
    for (size_t i = 0; i < lc.defects.size(); ++i)
      EXPECT_EQ(lc.defects[i].cut, fast.defects[i].cut) << name;
    if (!lc.valid) {
      EXPECT_FALSE(lc.defects.empty()) << name;
    }
    for (const LayoutDefect& d : lc.defects) {
      for (int s : d.cut.S)
        EXPECT_TRUE(std::binary_search(m.edges.begin(), m.edges.end(), s)) << name;
      for (int c : d.cut.C)
        EXPECT_FALSE(std::binary_search(m.edges.begin(), m.edges.end(), c)) << name;
    }
    if (lc.allDisks) {
      int darts = 0;
      for (const LayoutPatch& p : lc.patches)
        darts += int(p.arcs.size());
      EXPECT_EQ(darts, 2 * int(lc.arcs.size())) << name;
    }
  }
}


// A copy of the set whose candidates carry their generated pieces as explicit pieces (and no index): checkLayout then
// checks every joint and computes the cut sets from an index of its own.
CandidateSet withExplicitPieces(const QuadTopology& topo, const CandidateSet& set) {
  CandidateSet out = set;
  out.index = CandidateIndex{};
  for (Candidate& c : out.candidates) c.explicitPieces = candidatePieces(topo, c);
  return out;
}

std::vector<std::pair<std::string, Mesh>> pieceTestMeshes() {
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("cube 5", makeSubdividedCube(5));
  meshes.emplace_back("spiral blob", makeSpiralBlob());
  meshes.emplace_back("torus", makeTorusWithDefects());
  if (!qltest::meshDir().empty())
    for (const char* f : {"bunny_qf_1k.obj", "cup_qf_1k.obj"}) {
      std::string p = qltest::meshDir() + "/" + f;
      if (std::filesystem::exists(p)) meshes.emplace_back(f, loadQuadMesh(p));
    }
  return meshes;
}

// Generated pieces pass every check that explicit pieces get (joints located on both sides, ends along port edges at
// irregular vertices), one candidate at a time, and the arrangements agree with the generated set's.
TEST(ArrangementMeshes, GeneratedPiecesPassTheChecksOfExplicitPieces) {
  const ArrangementOptions bare{false, false, false};
  for (const auto& [name, mesh] : pieceTestMeshes()) {
    QuadTopology topo = buildQuadTopology(mesh);
    CandidateSet set = findCandidates(topo);
    CandidateSet explicitSet = withExplicitPieces(topo, set);
    for (const Candidate& c : set.candidates) {
      LayoutCheck a, b;
      ASSERT_NO_THROW(a = checkLayout(mesh, topo, explicitSet, {c.id}, bare)) << name << " candidate " << c.id;
      ASSERT_NO_THROW(b = checkLayout(mesh, topo, set, {c.id}, bare)) << name << " candidate " << c.id;
      EXPECT_EQ(a.nodes.size(), b.nodes.size()) << name << " candidate " << c.id;
      EXPECT_EQ(a.arcs.size(), b.arcs.size()) << name << " candidate " << c.id;
      EXPECT_EQ(a.euler, b.euler) << name << " candidate " << c.id;
    }
  }
}

// Two candidates whose polylines meet disjoint sets of faces (so they neither cross nor touch), or {} if none.
std::vector<int> twoApartCandidates(const QuadTopology& topo, const CandidateSet& set) {
  std::vector<std::vector<int>> faces;
  for (const Candidate& c : set.candidates) {
    std::vector<int> f;
    for (const PolylinePiece& p : candidatePieces(topo, c)) {
      if (!p.isEdge()) f.push_back(p.face);
      else
        for (int h : {p.halfedge, p.halfedge ^ 1}) f.push_back(topo.face[h]);
    }
    faces.push_back(f);
  }
  std::vector<char> mark(topo.numFaces, 0);
  for (size_t a = 0; a < faces.size(); ++a) {
    for (int f : faces[a]) mark[f] = 1;
    for (size_t b = a + 1; b < faces.size(); ++b)
      if (std::none_of(faces[b].begin(), faces[b].end(), [&](int f) { return mark[f] != 0; }))
        return {int(a), int(b)};
    for (int f : faces[a]) mark[f] = 0;
  }
  return {};
}

// The cuts are the same from the set's own index and from an index built for the check: for a matching selection,
// and for two polylines apart (a patch that is no disk: its cut has a C set).
TEST(ArrangementMeshes, CutsFromTheSetIndexEqualCutsFromAFreshIndex) {
  int withC = 0;
  for (const auto& [name, mesh] : pieceTestMeshes()) {
    QuadTopology topo = buildQuadTopology(mesh);
    CandidateSet set = findCandidates(topo);
    CandidateSet explicitSet = withExplicitPieces(topo, set);
    std::vector<MatchingEdge> edges;
    for (const Candidate& c : set.candidates) edges.push_back(MatchingEdge{c.port0, c.port1, candidateEnergy(c, 1000)});
    MatchingResult m = minWeightPerfectMatching(int(topo.ports.size()), edges);
    ASSERT_TRUE(m.feasible) << name;
    std::vector<std::vector<int>> selections{m.edges};
    const std::vector<int> apart = twoApartCandidates(topo, set);
    if (!apart.empty()) selections.push_back(apart);
    for (const std::vector<int>& sel : selections) {
      const ArrangementOptions fast{false, false, true};
      LayoutCheck a = checkLayout(mesh, topo, set, sel, fast);
      LayoutCheck b = checkLayout(mesh, topo, explicitSet, sel, fast);
      EXPECT_EQ(a.valid, b.valid) << name;
      ASSERT_EQ(a.defects.size(), b.defects.size()) << name;
      for (size_t i = 0; i < a.defects.size(); ++i) {
        EXPECT_EQ(a.defects[i].cut, b.defects[i].cut) << name << " defect " << i;
        withC += a.defects[i].cut.C.empty() ? 0 : 1;
      }
    }
    EXPECT_EQ(findOverlapPairs(topo, set), findOverlapPairs(topo, explicitSet)) << name;
  }
  EXPECT_GT(withC, 0);
}

// Several checks at once on different threads (as parallel solves do) give the serial answers.
TEST(ArrangementMeshes, ConcurrentChecksAgreeWithSerialOnes) {
  Mesh mesh = makeSpiralBlob();
  QuadTopology topo = buildQuadTopology(mesh);
  CandidateSet set = findCandidates(topo);
  std::vector<std::vector<int>> selections;
  std::vector<int> initial;
  for (const Candidate& c : set.candidates)
    if (c.Y == 0) initial.push_back(c.id);
  selections.push_back(initial);
  std::vector<MatchingEdge> edges;
  for (const Candidate& c : set.candidates) edges.push_back(MatchingEdge{c.port0, c.port1, candidateEnergy(c, 1000)});
  MatchingResult m = minWeightPerfectMatching(int(topo.ports.size()), edges);
  ASSERT_TRUE(m.feasible);
  selections.push_back(m.edges);
  auto summary = [&](const std::vector<int>& sel) {
    LayoutCheck lc = checkLayout(mesh, topo, set, sel, ArrangementOptions{false, false, true});
    std::vector<SelectionCut> cuts;
    for (const LayoutDefect& d : lc.defects) cuts.push_back(d.cut);
    return std::make_tuple(lc.valid, lc.nodes.size(), lc.arcs.size(), lc.patches.size(), cuts);
  };
  std::vector<decltype(summary(initial))> serial;
  for (const auto& sel : selections) serial.push_back(summary(sel));
  std::vector<int> mismatches(4, 0);
  std::vector<std::thread> threads;
  for (int k = 0; k < 4; ++k)
    threads.emplace_back([&, k] {
      for (int r = 0; r < 20; ++r)
        for (size_t i = 0; i < selections.size(); ++i)
          if (summary(selections[(i + k) % selections.size()]) != serial[(i + k) % selections.size()]) ++mismatches[k];
    });
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(mismatches, std::vector<int>(4, 0));
}

} // namespace

// The overlap pairs are exactly the pairs of candidates without a common port whose arrangement reports an overlap.
TEST(ArrangementMeshes, OverlapPairsAreThePairsThatOverlapWithoutACommonPort) {
  int listed = 0, checked = 0;
  for (const auto& [name, mesh] : qltest::closedTestMeshes()) {
    SCOPED_TRACE(name);
    const QuadTopology t = buildQuadTopology(mesh);
    CandidateOptions o;
    o.family = CandidateFamily::Zigzag;
    const CandidateSet set = findCandidates(t, o);
    const int n = int(set.candidates.size());
    if (n > 400) continue; // every pair is built: small meshes only
    const std::vector<std::pair<int, int>> pairs = findOverlapPairs(t, set, 2);
    const ArrangementOptions defectsOnly{false, false, true};
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) {
        const bool isListed = std::binary_search(pairs.begin(), pairs.end(), std::make_pair(a, b));
        const Candidate &ca = set.candidates[a], &cb = set.candidates[b];
        if (ca.port0 == cb.port0 || ca.port0 == cb.port1 ||
            (ca.port1 >= 0 && (ca.port1 == cb.port0 || ca.port1 == cb.port1))) {
          EXPECT_FALSE(isListed) << a << ", " << b;
          continue;
        }
        const LayoutCheck c = checkLayout(mesh, t, set, {a, b}, defectsOnly);
        const bool overlap = std::any_of(c.defects.begin(), c.defects.end(), [&](const LayoutDefect& d) {
          return d.kind == LayoutDefect::Overlap && d.cut.S == std::vector<int>{a, b};
        });
        EXPECT_EQ(isListed, overlap) << a << ", " << b;
        listed += isListed;
        ++checked;
      }
  }
  EXPECT_GT(listed, 0);
  EXPECT_GT(checked, 1000);
}
