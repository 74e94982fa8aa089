// Meshes of several connected components, laid out one component at a time (solve_by_components.h): the same optimum
// and the same ties as one search over the whole mesh, fixings per component, limits, and what has no layout.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <set>

#include "algo/arrangement/arrangement.h"
#include "algo/arrangement/defect_components.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/pipeline/pipeline.h"
#include "mesh_union.h"
#include "polyominoes.h"
#include "test_helpers.h"

using namespace ql;

namespace {

using qltest::disjointUnion;

// One search over the whole mesh, as the pipeline runs it on a single component: the reference.
SolverResult jointSolve(const LayoutPipeline& pl, SolverOptions o) {
  for (const auto& pr : pl.overlapPairs())
    o.initialCuts.push_back(SelectionCut{{pr.first, pr.second}, {}});
  if (o.incumbent.empty() && o.forceIn.empty() && o.forceOut.empty()) o.incumbent = pl.initialSelection();
  const ArrangementOptions fast{false, false, true};
  SelectionOracle oracle = [&](const std::vector<int>& sel) {
    LayoutCheck c = checkLayout(pl.mesh(), pl.topology(), pl.candidates(), sel, fast);
    SelectionCheck out;
    out.valid = c.valid;
    for (const LayoutDefect& d : c.defects)
      out.cuts.push_back(d.cut);
    return out;
  };
  return solveLayout(pl.problem(1000), oracle, o);
}

std::shared_ptr<Mesh> twoCubes() {
  return std::make_shared<Mesh>(disjointUnion({makeSubdividedCube(2), makeSubdividedCube(3)}));
}

Mesh torus(int defectPairs) {
  TorusOptions o;
  o.defectPairs = defectPairs;
  o.ringSegments = std::max(16, 4 * defectPairs);
  o.tubeSegments = std::max(10, 5 * defectPairs);
  return makeTorusWithDefects(o);
}

// Small parts with several equal-optimal layouts each (the torus of 2 defect pairs and the blob below), so that the
// union has many ties to compare.
Mesh blob() {
  SpiralBlobOptions o;
  o.n = 4;
  o.twist = 2;
  return makeSpiralBlob(o);
}

} // namespace

TEST(Components, TopologyCountsComponentsAndSumsTheGenus) {
  TorusOptions torus;
  const QuadTopology t = buildQuadTopology(disjointUnion({makeSubdividedCube(2), makeTorusWithDefects(torus)}));
  EXPECT_EQ(t.components, 2);
  EXPECT_EQ(t.genus, 1); // 0 + 1
  ASSERT_EQ(t.componentFirstFace.size(), 2u);
  EXPECT_EQ(t.componentFirstFace[0], 0);
  EXPECT_EQ(t.componentFirstFace[1], 24); // the cube of n = 2 has 24 faces
  for (int f = 0; f < t.numFaces; ++f)
    EXPECT_EQ(t.faceComponent[f], f < 24 ? 0 : 1) << "face " << f;
}

// The optimum and every tie are those of one search over the whole mesh, in the same order.
TEST(Components, SameOptimumAndTiesAsOneSearchOverTheWholeMesh) {
  LayoutPipeline pl(std::make_shared<Mesh>(disjointUnion({torus(2), blob()})));
  ASSERT_EQ(pl.topology().components, 2);
  SolverOptions all;
  all.maxTies = 1000;
  const SolverResult ref = jointSolve(pl, all);
  ASSERT_EQ(ref.status, SolverStatus::Optimal);
  ASSERT_GT(ref.ties.size(), 6u) << "the two parts should have several equal-optimal layouts each";
  ASSERT_LT(ref.ties.size(), 1000u);
  const LayoutSolution ours = pl.solve(1000, all);
  EXPECT_EQ(ours.solver.status, SolverStatus::Optimal);
  EXPECT_EQ(ours.solver.energy, ref.energy);
  EXPECT_EQ(ours.solver.ties, ref.ties);
  EXPECT_EQ(ours.solver.best, ref.best);
  ASSERT_NE(ours.best(), nullptr);
  EXPECT_TRUE(ours.best()->valid);
  // A few ties: the least of all of them, in order.
  SolverOptions few;
  few.maxTies = 5;
  const LayoutSolution five = pl.solve(1000, few);
  ASSERT_EQ(five.solver.ties.size(), 5u);
  for (size_t k = 0; k < 5; ++k)
    EXPECT_EQ(five.solver.ties[k], ref.ties[k]) << "tie " << k;
  for (const LayoutCheck& lc : five.ties)
    EXPECT_TRUE(lc.valid);
  // GLPK's loop, component by component too, reaches the same energy.
  SolverOptions glpk;
  glpk.method = SolverMethod::GlpkNoGood;
  glpk.timeLimitSeconds = 60;
  EXPECT_EQ(pl.solve(1000, glpk).solver.energy, ref.energy);
}

TEST(Components, FixingsApplyInTheirOwnComponent) {
  LayoutPipeline pl(twoCubes());
  const QuadTopology& t = pl.topology();
  // Out: a candidate of the first cube's optimum; in: a wide candidate of the second cube that it does not use.
  const SolverResult free = jointSolve(pl, SolverOptions());
  int out = -1, in = -1;
  for (int id : free.best)
    if (t.vertexComponent(pl.candidates().candidates[id].vertex0) == 0) {
      out = id;
      break;
    }
  for (const Candidate& c : pl.candidates().candidates)
    if (t.vertexComponent(c.vertex0) == 1 && c.Y > 0 && !std::binary_search(free.best.begin(), free.best.end(), c.id)) {
      in = c.id;
      break;
    }
  ASSERT_GE(out, 0);
  ASSERT_GE(in, 0);
  SolverOptions o;
  o.forceIn = {in};
  o.forceOut = {out};
  const SolverResult ref = jointSolve(pl, o);
  const LayoutSolution ours = pl.solve(1000, o);
  ASSERT_EQ(ours.solver.status, ref.status) << ref.failure << " / " << ours.solver.failure;
  if (ref.status != SolverStatus::Optimal) return;
  EXPECT_EQ(ours.solver.energy, ref.energy);
  EXPECT_TRUE(std::binary_search(ours.solver.best.begin(), ours.solver.best.end(), in));
  EXPECT_FALSE(std::binary_search(ours.solver.best.begin(), ours.solver.best.end(), out));
  EXPECT_GE(ours.solver.energy, free.energy);
}

TEST(Components, ImpossibleFixingsNameTheComponentAndOnlyTheUsersIds) {
  LayoutPipeline pl(twoCubes());
  // Two candidates of the second cube at one port cannot both be in.
  std::vector<int> atPort;
  const Candidate* first = nullptr;
  for (const Candidate& c : pl.candidates().candidates) {
    if (pl.topology().vertexComponent(c.vertex0) != 1) continue;
    if (!first) {
      first = &c;
      atPort.push_back(c.id);
    } else if (c.port0 == first->port0 || c.port1 == first->port0) {
      atPort.push_back(c.id);
      break;
    }
  }
  ASSERT_EQ(atPort.size(), 2u);
  SolverOptions o;
  o.forceIn = atPort;
  const LayoutSolution ours = pl.solve(1000, o);
  EXPECT_EQ(ours.solver.status, SolverStatus::Infeasible);
  const std::string expected = "component 2 of 2 (face 24): no quad layout with forceIn {" + std::to_string(atPort[0]) +
                               ", " + std::to_string(atPort[1]) + "} and forceOut {}";
  EXPECT_EQ(ours.solver.failure, expected);
}

TEST(Components, LimitsAreSharedAndDeterministic) {
  LayoutPipeline pl(std::make_shared<Mesh>(disjointUnion({torus(3), torus(4)})));
  SolverOptions o;
  o.nodeLimit = 40;
  o.improveEvery = 0;
  const LayoutSolution a = pl.solve(1000, o), b = pl.solve(1000, o);
  EXPECT_EQ(a.solver.status, SolverStatus::LimitReached);
  EXPECT_LE(a.solver.nodes, 40);
  EXPECT_NE(a.solver.failure.find("component "), std::string::npos) << a.solver.failure;
  EXPECT_EQ(a.solver.best, b.solver.best);
  EXPECT_EQ(a.solver.nodes, b.solver.nodes);
  EXPECT_EQ(a.solver.gap, b.solver.gap);
  EXPECT_EQ(a.solver.cutPool, b.solver.cutPool);
  ASSERT_NE(a.best(), nullptr);
  EXPECT_TRUE(a.best()->valid) << "a limit still returns a valid layout of every component";
  EXPECT_GT(a.solver.gap, 0);
  // A cancelled solve stops and says so.
  std::atomic<bool> cancel{true};
  SolverOptions c;
  c.cancel = &cancel;
  const LayoutSolution stopped = pl.solve(1000, c);
  EXPECT_EQ(stopped.solver.status, SolverStatus::Cancelled);
  EXPECT_EQ(stopped.solver.failure.rfind("component 1 of 2 (face 0): cancelled", 0), 0u) << stopped.solver.failure;
  ASSERT_NE(stopped.best(), nullptr) << "a cancelled solve keeps the layout so far";
  EXPECT_TRUE(stopped.best()->valid);
}

TEST(Components, ClosedComponentWithoutIrregularVertexHasNoLayout) {
  TorusOptions regular;
  regular.defectPairs = 0;
  LayoutPipeline pl(std::make_shared<Mesh>(disjointUnion({makeSubdividedCube(2), makeTorusWithDefects(regular)})));
  ASSERT_EQ(pl.topology().components, 2);
  const LayoutSolution sol = pl.solve(1000, SolverOptions());
  EXPECT_EQ(sol.solver.status, SolverStatus::Infeasible);
  EXPECT_EQ(sol.solver.failure.rfind("component 2 of 2 (face 24) has no irregular vertex", 0), 0u)
      << sol.solver.failure;
}

// An open component (an L of unit cells) next to a closed one.
TEST(Components, OpenAndClosedComponentsTogether) {
  // 3 x 3 cells without the top right 2 x 2.
  const Mesh ell = qltest::gridMesh({{0, 0}, {1, 0}, {2, 0}, {0, 1}, {0, 2}});
  const Mesh cube = makeSubdividedCube(2);
  LayoutPipeline alone(std::make_shared<Mesh>(ell)), cubeAlone(std::make_shared<Mesh>(cube));
  LayoutPipeline both(std::make_shared<Mesh>(disjointUnion({cube, ell})));
  ASSERT_EQ(both.topology().components, 2);
  ASSERT_TRUE(both.initialIsLayout());
  const LayoutSolution s = both.solve(1000, SolverOptions());
  ASSERT_EQ(s.solver.status, SolverStatus::Optimal) << s.solver.failure;
  EXPECT_EQ(s.solver.energy,
            alone.solve(1000, SolverOptions()).solver.energy + cubeAlone.solve(1000, SolverOptions()).solver.energy);
  ASSERT_NE(s.best(), nullptr);
  EXPECT_TRUE(s.best()->valid);
}

// Real meshes side by side: the optimum is the sum of their own, found in about as many nodes as they take alone
// (one search over the whole mesh multiplies their trees).
TEST(Components, RealMeshesSideBySideAreSolvedOneByOne) {
  QL_SKIP_WITHOUT_MESHES();
  std::vector<Mesh> parts;
  int64_t energy = 0, nodes = 0;
  for (const char* name : {"duck_miq_8_quad", "cup_qf_1k", "igea_qf_1k"}) {
    const std::string path = qltest::meshDir() + "/" + name + ".obj";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    parts.push_back(loadQuadMesh(path));
    LayoutPipeline pl(std::make_shared<Mesh>(parts.back()));
    const LayoutSolution s = pl.solve(1000, SolverOptions());
    ASSERT_EQ(s.solver.status, SolverStatus::Optimal) << name;
    energy += s.solver.energy;
    nodes += s.solver.nodes;
  }
  LayoutPipeline pl(std::make_shared<Mesh>(disjointUnion(parts)));
  ASSERT_EQ(pl.topology().components, 3);
  SolverOptions o;
  o.timeLimitSeconds = 60;
  const LayoutSolution s = pl.solve(1000, o);
  ASSERT_EQ(s.solver.status, SolverStatus::Optimal) << s.solver.failure;
  EXPECT_EQ(s.solver.energy, energy);
  EXPECT_LE(s.solver.nodes, 2 * nodes + 1000);
  ASSERT_NE(s.best(), nullptr);
  EXPECT_TRUE(s.best()->valid);
}

namespace {

// Whether an arrangement reports an overlap (then nothing was traced).
bool hasOverlap(const LayoutCheck& lc) {
  for (const LayoutDefect& d : lc.defects)
    if (d.kind == LayoutDefect::Overlap) return true;
  return false;
}

// Two tori side by side and each alone; the union keeps each part's candidates in order (checked), so candidate
// i of the second torus is candidate i + (the first's count) of the union.
struct TwoTori {
  Mesh a = torus(3), b = torus(4);
  LayoutPipeline whole{std::make_shared<Mesh>(disjointUnion({a, b}))};
  LayoutPipeline first{std::make_shared<Mesh>(a)}, second{std::make_shared<Mesh>(b)};
  int offset = int(first.candidates().candidates.size());
  // 400 nodes of one search over both, every step recorded: selections that are no layout of either torus.
  SolverResult recordedSteps() const {
    SolverOptions o;
    o.recordSteps = true;
    o.nodeLimit = 400;
    o.improveEvery = 0;
    return jointSolve(whole, o);
  }
};

} // namespace

// validComponents says which components a selection lays out: the same as each part's own arrangement says.
TEST(Components, ValidComponentsAgreeWithEachPartAlone) {
  TwoTori t;
  const auto& all = t.whole.candidates().candidates;
  ASSERT_EQ(int(all.size()), t.offset + int(t.second.candidates().candidates.size()));
  for (const Candidate& c : all) {
    const bool inFirst = c.id < t.offset;
    const Candidate& d =
        inFirst ? t.first.candidates().candidates[c.id] : t.second.candidates().candidates[c.id - t.offset];
    ASSERT_EQ(c.X, d.X);
    ASSERT_EQ(c.Y, d.Y);
    ASSERT_EQ(c.vertex0, d.vertex0 + (inFirst ? 0 : int(t.a.n_vertices())));
  }
  const SolverResult r = t.recordedSteps();
  const ArrangementOptions defects{false, false, true};
  // The steps' selections, and each with one part swapped for the base complex's (mostly one valid part).
  std::vector<std::vector<int>> selections;
  const std::vector<int>& base = t.whole.initialSelection();
  for (const SolverStep& step : r.steps) {
    if (step.fractional) continue;
    selections.push_back(step.selection);
    for (int keepFirst : {0, 1}) {
      std::vector<int> mix;
      for (int id : step.selection)
        if ((id < t.offset) == bool(keepFirst)) mix.push_back(id);
      for (int id : base)
        if ((id < t.offset) != bool(keepFirst)) mix.push_back(id);
      std::sort(mix.begin(), mix.end());
      selections.push_back(mix);
    }
  }
  int mixed = 0, checked = 0;
  for (const std::vector<int>& selection : selections) {
    std::vector<int> inFirst, inSecond;
    for (int id : selection)
      (id < t.offset ? inFirst : inSecond).push_back(id < t.offset ? id : id - t.offset);
    const LayoutCheck lc = checkLayout(t.whole.mesh(), t.whole.topology(), t.whole.candidates(), selection, defects);
    const std::vector<char> v = validComponents(lc, t.whole.topology(), t.whole.candidates());
    const bool firstOk = checkLayout(t.first.mesh(), t.first.topology(), t.first.candidates(), inFirst, defects).valid;
    const bool secondOk =
        checkLayout(t.second.mesh(), t.second.topology(), t.second.candidates(), inSecond, defects).valid;
    ASSERT_EQ(v.size(), 2u);
    if (hasOverlap(lc)) {
      EXPECT_FALSE(v[0] || v[1]) << "with an overlap no component is known to be valid";
    } else {
      EXPECT_EQ(bool(v[0]), firstOk);
      EXPECT_EQ(bool(v[1]), secondOk);
      mixed += firstOk != secondOk;
    }
    ++checked;
  }
  EXPECT_GT(checked, 20);
  EXPECT_GT(mixed, 10) << "few selections lay out one torus but not the other: the test saw little";
}

// A held part that is no layout: the other component is still judged on its own, and the held one is searched
// without an incumbent. The optimum is the same.
TEST(Components, HeldPartsThatAreNoLayoutDoNotHideTheOthers) {
  TwoTori t;
  const SolverResult r = t.recordedSteps();
  const ArrangementOptions defects{false, false, true};
  std::vector<int> badSecond;
  for (const SolverStep& step : r.steps) {
    if (step.fractional) continue;
    std::vector<int> inSecond;
    for (int id : step.selection)
      if (id >= t.offset) inSecond.push_back(id - t.offset);
    const LayoutCheck lc = checkLayout(t.second.mesh(), t.second.topology(), t.second.candidates(), inSecond, defects);
    if (lc.valid || hasOverlap(lc)) continue;
    for (int id : inSecond)
      badSecond.push_back(id + t.offset);
    break;
  }
  ASSERT_FALSE(badSecond.empty());
  std::vector<int> incumbent = badSecond;
  for (int id : t.whole.initialSelection())
    if (id < t.offset) incumbent.push_back(id);
  std::sort(incumbent.begin(), incumbent.end());
  SolverOptions from;
  from.incumbent = incumbent;
  const LayoutSolution held = t.whole.solve(1000, from);
  const LayoutSolution plain = t.whole.solve(1000, SolverOptions());
  ASSERT_EQ(plain.solver.status, SolverStatus::Optimal);
  ASSERT_EQ(held.solver.status, SolverStatus::Optimal) << held.solver.failure;
  EXPECT_EQ(held.solver.energy, plain.solver.energy);
  ASSERT_NE(held.best(), nullptr);
  EXPECT_TRUE(held.best()->valid);
  // An incumbent that does not cover every port, or names a candidate that does not exist, and a fixing of an
  // unknown candidate are input errors.
  SolverOptions partial;
  partial.incumbent = badSecond;
  EXPECT_THROW(t.whole.solve(1000, partial), InputError);
  SolverOptions unknown;
  unknown.incumbent = incumbent;
  unknown.incumbent.back() = int(t.whole.candidates().candidates.size()) + 5;
  EXPECT_THROW(t.whole.solve(1000, unknown), InputError);
  SolverOptions badFixing;
  badFixing.forceOut = {-1};
  EXPECT_THROW(t.whole.solve(1000, badFixing), InputError);
}

// Pairs of random polyominoes (open, often with several equal-optimal layouts) side by side: the energy is the sum
// of their own, and the ties are exactly the pairs of their own ties, in ascending order.
TEST(Components, RandomPolyominoPairsHaveThePairsOfTheirTies) {
  std::mt19937 rng(20261213);
  int pairs = 0, withTies = 0;
  const int K = 64;
  while (pairs < 100) {
    const std::set<qltest::Cell> a = qltest::randomPolyomino(rng), b = qltest::randomPolyomino(rng);
    if (a.empty() || b.empty()) continue;
    ++pairs;
    const Mesh ma = qltest::gridMesh(a), mb = qltest::gridMesh(b);
    LayoutPipeline pa(std::make_shared<Mesh>(ma)), pb(std::make_shared<Mesh>(mb));
    LayoutPipeline both(std::make_shared<Mesh>(disjointUnion({ma, mb})));
    ASSERT_EQ(both.topology().components, 2);
    SolverOptions o;
    o.maxTies = K;
    const SolverResult ra = pa.solve(1000, o).solver, rb = pb.solve(1000, o).solver;
    const SolverResult r = both.solve(1000, o).solver;
    ASSERT_EQ(ra.status, SolverStatus::Optimal);
    ASSERT_EQ(rb.status, SolverStatus::Optimal);
    ASSERT_EQ(r.status, SolverStatus::Optimal) << "pair " << pairs << ": " << r.failure;
    EXPECT_EQ(r.energy, ra.energy + rb.energy) << "pair " << pairs;
    if (int(ra.ties.size()) == K || int(rb.ties.size()) == K) continue; // their own lists may be cut short
    // The union keeps each part's candidates in order: b's ids follow a's.
    const int offset = int(pa.candidates().candidates.size());
    ASSERT_EQ(int(both.candidates().candidates.size()), offset + int(pb.candidates().candidates.size()));
    std::vector<std::vector<int>> expected;
    for (const auto& ta : ra.ties)
      for (const auto& tb : rb.ties) {
        std::vector<int> t = ta;
        for (int id : tb)
          t.push_back(id + offset);
        expected.push_back(t);
      }
    std::sort(expected.begin(), expected.end());
    if (int(expected.size()) > K) expected.resize(K);
    EXPECT_EQ(r.ties, expected) << "pair " << pairs;
    EXPECT_EQ(r.best, expected.front()) << "pair " << pairs;
    withTies += expected.size() > 1;
  }
  EXPECT_GT(withTies, 3) << "few pairs had equal-optimal layouts: the tie check saw little";
}
