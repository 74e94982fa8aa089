// --candidates extended (docs/extended_candidates.md): the immersed STAs against a walk of their definition, the
// paper's candidates kept, the self-overlap filter, and solves that stay valid and never cost more.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>
#include <tuple>

#include "algo/arrangement/arrangement.h"
#include "algo/candidates/candidates.h"
#include "algo/core/error.h"
#include "algo/mesh/default_mesh.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "algo/pipeline/pipeline.h"
#include "family_helpers.h"
#include "test_helpers.h"

using namespace ql;

namespace {

using SetKey = std::tuple<int, int, int, int, int>; // unordered ports (lo, hi), side (0 for Y = 0), X, Y

SetKey keyOf(int portA, int portB, StaSide side, int X, int Y) {
  return {std::min(portA, portB), std::max(portA, portB), Y == 0 ? 0 : int(side), X, Y};
}

std::set<SetKey> keysOf(const CandidateSet& set) {
  std::set<SetKey> out;
  for (const Candidate& c : set.candidates) out.insert(keyOf(c.port0, c.port1, c.side, c.X, c.Y));
  return out;
}

CandidateSet candidatesOf(const QuadTopology& t, CandidateFamily family) {
  CandidateOptions o;
  o.family = family;
  return findCandidates(t, o);
}

// The corners (X, Y) of the definition of docs/extended_candidates.md on a closed mesh, walked row by row without
// the sweep: v1 at (X, Y) irregular, every vertex with 1 <= i <= X-1 and 0 <= j <= Y regular, X >= 2 for Y >= 1,
// Y below the period of column 1 (the first row whose x-direction at column 1 is that of row 0), and Y <= X
// (the corners with Y > X still narrow the rows after them). A corner is
// one when no earlier row has an irregular vertex left of X and row Y's first irregular vertex is at X. The
// budget: the rows, each walked from column 1 up to its first irregular vertex or the least such column of the
// rows before, meet at most V vertices; the row that would meet one more and all later rows add nothing.
std::set<SetKey> definitionKeys(const QuadTopology& t) {
  std::set<SetKey> out;
  for (int p = 0; p < int(t.ports.size()); ++p) {
    for (StaSide side : {StaSide::Left, StaSide::Right}) {
      const bool left = side == StaSide::Left;
      const int e0 = t.ports[p];
      // Row 0.
      int h = e0, c = 1;
      while (!t.irregular(t.to[h])) {
        h = t.straight(h);
        ++c;
      }
      const int p0 = t.portOfHalfedge[h ^ 1];
      if (p0 != p) out.insert(keyOf(p, p0, side, c, 0));
      if (c == 1) continue;
      int least = c; // least first-irregular column over the rows so far
      const int hx0 = t.straight(e0);
      int hx = hx0;
      long met = 0; // vertices met above row 0
      for (int j = 1; least >= 2; ++j) {
        if (t.irregular(t.to[left ? t.left(hx) : t.right(hx)])) break; // (1, j) irregular
        hx = left ? t.upLeft(hx) : t.upRight(hx);
        if (hx == hx0) break; // the period of column 1
        int g = hx, i = 2;
        long row = 2; // (1, j) and (2, j)
        while (i < least && !t.irregular(t.to[g])) {
          g = t.straight(g);
          ++i;
          ++row;
        }
        met += row;
        if (met > t.numVertices) break;
        if (!t.irregular(t.to[g])) continue; // no irregular vertex up to column `least` in this row
        const int p1 = t.portOfHalfedge[g ^ 1];
        if (p1 != p && j <= i) out.insert(keyOf(p, p1, side, i, j));
        least = i;
      }
    }
  }
  return out;
}

// Every chart vertex (i, j) of c's rectangle with 1 <= i <= X-1, 0 <= j <= Y; `repeats` is set when two of them
// are one mesh vertex.
std::vector<int> rectangleVertices(const QuadTopology& t, const Candidate& c, bool* repeats) {
  std::vector<int> out;
  const bool left = c.side == StaSide::Left;
  int hx = t.straight(c.halfedge0);
  for (int j = 0; j <= c.Y; ++j) {
    int g = hx;
    out.push_back(t.from(g));
    for (int i = 2; i <= c.X - 1; ++i) {
      out.push_back(t.to[g]);
      g = t.straight(g);
    }
    if (j < c.Y) hx = left ? t.upLeft(hx) : t.upRight(hx);
  }
  std::set<int> distinct(out.begin(), out.end());
  *repeats = distinct.size() != out.size();
  return out;
}

} // namespace

TEST(ExtendedCandidates, FamilyNamesParseAndBadOnesAreNamed) {
  EXPECT_EQ(parseCandidateFamily("paper"), CandidateFamily::Paper);
  EXPECT_EQ(parseCandidateFamily("extended"), CandidateFamily::Extended);
  EXPECT_STREQ(toString(CandidateFamily::Extended), "extended");
  try {
    parseCandidateFamily("immersed");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--candidates 'immersed'"), std::string::npos) << e.what();
  }
}

TEST(ExtendedCandidates, AreTheCornersOfTheDefinitionAndKeepThePapersCandidates) {
  int immersedSeen = 0, foldedSeen = 0, budgetStops = 0;
  for (const auto& [name, mesh] : qltest::closedTestMeshes()) {
    SCOPED_TRACE(name);
    const QuadTopology t = buildQuadTopology(mesh);
    const CandidateSet paper = candidatesOf(t, CandidateFamily::Paper);
    const CandidateSet ext = candidatesOf(t, CandidateFamily::Extended);
    budgetStops += ext.stats.budgetStops;
    const std::set<SetKey> paperKeys = keysOf(paper), extKeys = keysOf(ext);
    EXPECT_EQ(int(extKeys.size()), ext.stats.count) << "a key kept twice";
    // The paper's candidates are all kept, with the same far halfedge.
    std::map<SetKey, int> farOf;
    for (const Candidate& c : ext.candidates) farOf[keyOf(c.port0, c.port1, c.side, c.X, c.Y)] = c.port0;
    for (const Candidate& c : paper.candidates)
      EXPECT_TRUE(extKeys.count(keyOf(c.port0, c.port1, c.side, c.X, c.Y)))
          << "paper candidate " << c.id << " (" << c.X << ", " << c.Y << ") missing";
    EXPECT_EQ(ext.stats.count, paper.stats.count + ext.stats.immersed);
    // Exactly the paper's candidates and the corners of the definition, less those dropped for overlapping
    // themselves (the budget holds the immersed sweep only).
    const std::set<SetKey> def = definitionKeys(t);
    for (const SetKey& k : extKeys)
      EXPECT_TRUE(def.count(k) || paperKeys.count(k)) << "candidate outside the definition";
    int missing = 0;
    for (const SetKey& k : def) missing += extKeys.count(k) ? 0 : 1;
    EXPECT_EQ(missing, ext.stats.droppedSelfOverlap);
    // Rectangles: no irregular vertex inside; the immersed ones may fold.
    for (const Candidate& c : ext.candidates) {
      if (c.Y == 0) continue;
      bool repeats = false;
      for (int v : rectangleVertices(t, c, &repeats)) ASSERT_FALSE(t.irregular(v)) << "candidate " << c.id;
      EXPECT_TRUE(t.irregular(c.vertex1));
      EXPECT_FALSE(overlapsItself(t, c)) << "candidate " << c.id;
      EXPECT_EQ(c.immersed, !paperKeys.count(keyOf(c.port0, c.port1, c.side, c.X, c.Y))) << "candidate " << c.id;
      if (!paperKeys.count(keyOf(c.port0, c.port1, c.side, c.X, c.Y))) {
        ++immersedSeen;
        foldedSeen += repeats ? 1 : 0;
      } else {
        EXPECT_FALSE(repeats) << "a paper candidate whose rectangle is not injective: " << c.id;
      }
    }
  }
  EXPECT_GT(immersedSeen, 0) << "the extension added nothing on these meshes";
  EXPECT_GT(foldedSeen, 0) << "no added rectangle overlaps itself";
  EXPECT_GT(budgetStops, 0) << "the budget was never reached";
}

TEST(ExtendedCandidates, ThePaperFamilyIsTheDefault) {
  const QuadTopology t = buildQuadTopology(defaultMesh());
  const CandidateSet byDefault = findCandidates(t);
  const CandidateSet paper = candidatesOf(t, CandidateFamily::Paper);
  ASSERT_EQ(byDefault.candidates.size(), paper.candidates.size());
  EXPECT_EQ(byDefault.stats.immersed, 0);
  for (size_t i = 0; i < paper.candidates.size(); ++i) {
    EXPECT_EQ(byDefault.candidates[i].halfedge1, paper.candidates[i].halfedge1);
    EXPECT_EQ(byDefault.candidates[i].X, paper.candidates[i].X);
    EXPECT_EQ(byDefault.candidates[i].Y, paper.candidates[i].Y);
  }
}

TEST(ExtendedCandidates, MaxWidCapsBothSweeps) {
  const QuadTopology t = buildQuadTopology(defaultMesh());
  CandidateOptions o;
  o.family = CandidateFamily::Extended;
  o.maxWid = 2;
  const CandidateSet set = findCandidates(t, o);
  ASSERT_GT(set.stats.count, 0);
  for (const Candidate& c : set.candidates) EXPECT_LE(c.Y, 2);
}

TEST(ExtendedCandidates, SelfOverlapIsAnEdgeOrAChordTwice) {
  const QuadTopology t = buildQuadTopology(makeSubdividedCube(3));
  Candidate c;
  c.id = 0;
  const int h = t.faceHalfedge[0], g = t.next[h];
  PolylinePiece edge, edgeBack, other, chord, chordBack;
  edge.halfedge = h;
  edgeBack.halfedge = h ^ 1;
  other.halfedge = g;
  chord.face = 0;
  chord.a = {Rat(0), Rat(1, 3)};
  chord.b = {Rat(1), Rat(2, 3)};
  chordBack = chord;
  std::swap(chordBack.a, chordBack.b);
  c.explicitPieces = {edge, other, chord};
  EXPECT_FALSE(overlapsItself(t, c));
  c.explicitPieces = {edge, other, edgeBack};
  EXPECT_TRUE(overlapsItself(t, c)) << "one edge in both directions";
  c.explicitPieces = {chord, other, chordBack};
  EXPECT_TRUE(overlapsItself(t, c)) << "one chord in both directions";
  PolylinePiece crossing = chord;
  crossing.a = {Rat(0), Rat(2, 3)};
  crossing.b = {Rat(1), Rat(1, 3)};
  c.explicitPieces = {chord, other, crossing};
  EXPECT_FALSE(overlapsItself(t, c)) << "crossing chords are a node, not an overlap";
}

// Extended solves: valid layouts, and the certified optimum never costs more than the paper's (its candidates are
// a superset).
TEST(ExtendedCandidates, OptimumIsValidAndNoDearerThanThePapers) {
  for (const auto& [name, mesh] : qltest::closedTestMeshes()) {
    SCOPED_TRACE(name);
    SolverOptions so;
    so.timeLimitSeconds = 20;
    so.threads = 1;
    const qltest::TwoFamilySolves s(std::make_shared<const Mesh>(mesh), CandidateFamily::Paper,
                                    CandidateFamily::Extended, so);
    const LayoutSolution &a = s.a, &b = s.b;
    const LayoutPipeline& ext = s.second;
    ASSERT_NE(b.best(), nullptr);
    EXPECT_TRUE(b.best()->valid);
    if (a.solver.status != SolverStatus::Optimal || b.solver.status != SolverStatus::Optimal) continue;
    EXPECT_LE(b.solver.energy, a.solver.energy);
    for (int id : b.solver.best) ASSERT_LT(id, int(ext.candidates().candidates.size()));
  }
}

TEST(ExtendedCandidates, RealMeshesKeepThePapersCandidatesAndFindTheDefinitionsCorners) {
  QL_SKIP_WITHOUT_MESHES();
  const auto files = qltest::realMeshes(400000);
  ASSERT_FALSE(files.empty());
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    const QuadTopology t = buildQuadTopology(loadQuadMesh(file));
    const CandidateSet paper = candidatesOf(t, CandidateFamily::Paper);
    const CandidateSet ext = candidatesOf(t, CandidateFamily::Extended);
    const std::set<SetKey> extKeys = keysOf(ext), paperKeys = keysOf(paper);
    for (const Candidate& c : paper.candidates)
      ASSERT_TRUE(extKeys.count(keyOf(c.port0, c.port1, c.side, c.X, c.Y))) << "paper candidate " << c.id;
    std::set<SetKey> expected = definitionKeys(t);
    const size_t definitionSize = expected.size();
    expected.insert(paperKeys.begin(), paperKeys.end());
    int missing = 0;
    for (const SetKey& k : expected) missing += extKeys.count(k) ? 0 : 1;
    EXPECT_EQ(missing, ext.stats.droppedSelfOverlap);
    EXPECT_EQ(expected.size(), extKeys.size() + size_t(ext.stats.droppedSelfOverlap));
    EXPECT_GE(definitionSize, extKeys.size() - paperKeys.size());
  }
}

// Two real meshes where both families are proved quickly: the extended optimum is valid and no dearer.
TEST(ExtendedCandidates, RealOptimaAreValidAndNoDearerThanThePapers) {
  QL_SKIP_WITHOUT_MESHES();
  for (const char* name : {"igea_qf_1k.obj", "fandisk_bommes_quad.obj"}) {
    SCOPED_TRACE(name);
    SolverOptions so;
    so.nodeLimit = 200000;
    so.threads = 2;
    const qltest::TwoFamilySolves s(std::make_shared<const Mesh>(loadQuadMesh(qltest::meshDir() + "/" + name)),
                                    CandidateFamily::Paper, CandidateFamily::Extended, so);
    const LayoutSolution &a = s.a, &b = s.b;
    const LayoutPipeline& ext = s.second;
    ASSERT_EQ(a.solver.status, SolverStatus::Optimal);
    ASSERT_EQ(b.solver.status, SolverStatus::Optimal);
    ASSERT_NE(b.best(), nullptr);
    EXPECT_TRUE(b.best()->valid);
    EXPECT_LE(b.solver.energy, a.solver.energy);
    // The same selection checked again from scratch, with every candidate's pieces.
    const LayoutCheck again = checkLayout(ext.mesh(), ext.topology(), ext.candidates(), b.solver.best);
    EXPECT_TRUE(again.valid);
    EXPECT_EQ(again.patches.size(), b.best()->patches.size());
  }
}
