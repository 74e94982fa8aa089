// --candidates zigzag (docs/extended_candidates.md, "Zig-zag separatrices"): every zig-zag candidate walked
// against its definition, its length against an independent shortest-path search, the extended family kept, and
// solves that stay valid and never cost more than the extended family's.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <queue>
#include <set>
#include <string>
#include <tuple>

#include "algo/arrangement/arrangement.h"
#include "algo/candidates/candidates.h"
#include "algo/candidates/zigzag.h"
#include "algo/mesh/default_mesh.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "algo/pipeline/pipeline.h"
#include "algo/pipeline/warm_start.h"
#include "family_helpers.h"
#include "test_helpers.h"

using namespace ql;

namespace {

CandidateSet candidatesOf(const QuadTopology& t, CandidateFamily family) {
  CandidateOptions o;
  o.family = family;
  return findCandidates(t, o);
}

// The corner of face f at vertex v, in the face frame.
FacePoint cornerOf(const QuadTopology& t, int f, int v) {
  const FacePoint corners[4] = {{Rat(0), Rat(0)}, {Rat(1), Rat(0)}, {Rat(1), Rat(1)}, {Rat(0), Rat(1)}};
  for (int k = 0; k < 4; ++k)
    if (t.from(t.faceCorner(f, k)) == v) return corners[k];
  ADD_FAILURE() << "vertex " << v << " is not a corner of face " << f;
  return {};
}

bool samePoint(const FacePoint& a, const FacePoint& b) { return a.u == b.u && a.v == b.v; }

// Walks c's pieces with the frame it carries: the heading starts on e0; an edge piece is the heading, and the next
// heading continues straight; a face piece is the diagonal of the face left or right of the heading, and the next
// heading is the x-direction at the diagonal's far corner, continued straight. Returns the advances and shifts.
std::pair<int, int> walkZigzag(const QuadTopology& t, const Candidate& c) {
  int h = c.halfedge0, advances = 0, shifts = 0;
  const auto& ps = c.explicitPieces;
  EXPECT_GE(ps.size(), 3u) << "candidate " << c.id;
  for (size_t i = 0; i < ps.size(); ++i) {
    const PolylinePiece& p = ps[i];
    int reached;
    int nextX; // the x-direction at the vertex reached, not yet continued
    if (p.isEdge()) {
      EXPECT_EQ(p.halfedge, h) << "candidate " << c.id << " piece " << i << " is not the heading";
      reached = t.to[h];
      nextX = h;
      ++advances;
    } else {
      const bool left = p.face == t.face[h];
      EXPECT_TRUE(left || p.face == t.face[h ^ 1]) << "candidate " << c.id << " piece " << i;
      const int up = left ? t.upLeft(h) : t.upRight(h);
      reached = t.to[up];
      nextX = up;
      EXPECT_TRUE(samePoint(p.a, cornerOf(t, p.face, t.from(h)))) << "candidate " << c.id << " piece " << i;
      EXPECT_TRUE(samePoint(p.b, cornerOf(t, p.face, reached))) << "candidate " << c.id << " piece " << i;
      ++advances, ++shifts;
    }
    if (i + 1 == ps.size()) {
      EXPECT_TRUE(p.isEdge()) << "candidate " << c.id << " does not end with an edge";
      EXPECT_EQ(reached, c.vertex1) << "candidate " << c.id;
      EXPECT_EQ(h ^ 1, c.halfedge1) << "candidate " << c.id << " does not end on its far port";
    } else {
      EXPECT_FALSE(t.blockingVertex[reached]) << "candidate " << c.id << " passes a blocking vertex at piece " << i;
      if (i == 0) {
        EXPECT_TRUE(p.isEdge()) << "candidate " << c.id << " does not start with its port's edge";
      }
      h = t.straight(nextX);
    }
  }
  return {advances, shifts};
}

// The least X + Y of a zig-zag path from `port` to each far port, by a plain Dijkstra search over headings (no
// switches, no budget): an advance costs 1, a shift 2; paths with no shift are left out (the initial separatrix).
std::map<int, int> leastLengths(const QuadTopology& t, int port) {
  std::map<int, int> out;
  const int h0 = t.ports[size_t(port)];
  if (t.blockingVertex[t.to[h0]]) return out;
  // State: heading h and whether the path has shifted yet.
  std::vector<int> dist(size_t(2 * t.numHalfedges), INT32_MAX);
  using Item = std::pair<int, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  auto push = [&](int s, int d) {
    if (d < dist[size_t(s)]) dist[size_t(s)] = d, q.push({d, s});
  };
  push(2 * t.straight(h0), 1);
  while (!q.empty()) {
    auto [d, s] = q.top();
    q.pop();
    if (d != dist[size_t(s)]) continue;
    const int h = s / 2, shifted = s % 2;
    const int u = t.to[h];
    if (t.blockingVertex[u]) {
      const int p1 = t.portOfHalfedge[size_t(h ^ 1)];
      if (shifted && p1 >= 0 && p1 != port && !t.boundaryVertex[u]) {
        auto it = out.find(p1);
        if (it == out.end() || d + 1 < it->second) out[p1] = d + 1;
      }
    } else {
      push(2 * t.straight(h) + shifted, d + 1);
    }
    if (t.face[h] >= 0 && !t.blockingVertex[t.to[t.upLeft(h)]]) push(2 * t.straight(t.upLeft(h)) + 1, d + 2);
    if (t.face[h ^ 1] >= 0 && !t.blockingVertex[t.to[t.upRight(h)]]) push(2 * t.straight(t.upRight(h)) + 1, d + 2);
  }
  return out;
}

void checkFamily(const QuadTopology& t, int* zigzagSeen) {
  const CandidateSet ext = candidatesOf(t, CandidateFamily::Extended);
  const CandidateSet zig = candidatesOf(t, CandidateFamily::Zigzag);
  // The extended family comes first, unchanged, with the same ids.
  ASSERT_EQ(zig.candidates.size(), ext.candidates.size() + size_t(zig.stats.zigzag));
  EXPECT_EQ(zig.stats.count, int(zig.candidates.size()));
  for (size_t i = 0; i < ext.candidates.size(); ++i) {
    EXPECT_FALSE(zig.candidates[i].zigzag);
    EXPECT_EQ(zig.candidates[i].halfedge1, ext.candidates[i].halfedge1);
    EXPECT_EQ(zig.candidates[i].X, ext.candidates[i].X);
    EXPECT_EQ(zig.candidates[i].Y, ext.candidates[i].Y);
  }
  std::map<std::pair<int, int>, int> staLength; // unordered port pair -> least X + Y of the extended family
  for (const Candidate& c : ext.candidates) {
    if (c.port1 < 0) continue;
    auto key = std::make_pair(std::min(c.port0, c.port1), std::max(c.port0, c.port1));
    auto it = staLength.find(key);
    if (it == staLength.end() || c.X + c.Y < it->second) staLength[key] = c.X + c.Y;
  }
  std::set<std::pair<int, int>> pairs;
  for (size_t i = ext.candidates.size(); i < zig.candidates.size(); ++i) {
    const Candidate& c = zig.candidates[i];
    ASSERT_TRUE(c.zigzag);
    ++*zigzagSeen;
    const auto [advances, shifts] = walkZigzag(t, c);
    EXPECT_EQ(advances, c.X) << "candidate " << c.id;
    EXPECT_EQ(shifts, c.Y) << "candidate " << c.id;
    EXPECT_GE(c.Y, 1) << "candidate " << c.id;
    EXPECT_FALSE(overlapsItself(t, c)) << "candidate " << c.id;
    auto key = std::make_pair(std::min(c.port0, c.port1), std::max(c.port0, c.port1));
    EXPECT_TRUE(pairs.insert(key).second) << "two zig-zag candidates join ports " << key.first << ", " << key.second;
    auto sta = staLength.find(key);
    if (sta != staLength.end()) {
      EXPECT_LT(c.X + c.Y, sta->second) << "candidate " << c.id << " is dominated";
    }
    // Its length is the least of any zig-zag path between its ports, searched from either end.
    EXPECT_EQ(c.X + c.Y, leastLengths(t, c.port0).at(c.port1)) << "candidate " << c.id;
    EXPECT_EQ(c.X + c.Y, leastLengths(t, c.port1).at(c.port0)) << "candidate " << c.id;
  }
}

} // namespace

TEST(ZigzagCandidates, FamilyNameParses) {
  EXPECT_EQ(parseCandidateFamily("zigzag"), CandidateFamily::Zigzag);
  EXPECT_STREQ(toString(CandidateFamily::Zigzag), "zigzag");
  try {
    parseCandidateFamily("zig-zag");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("paper, extended, zigzag"), std::string::npos) << e.what();
  }
}

TEST(ZigzagCandidates, PathsFollowTheDefinitionAndAreShortest) {
  int seen = 0;
  for (const auto& [name, mesh] : qltest::closedTestMeshes()) {
    SCOPED_TRACE(name);
    checkFamily(buildQuadTopology(mesh), &seen);
  }
  EXPECT_GT(seen, 0) << "no zig-zag candidate on the test meshes";
}

TEST(ZigzagCandidates, RealMeshPathsFollowTheDefinitionAndAreShortest) {
  QL_SKIP_WITHOUT_MESHES();
  int seen = 0;
  for (const char* name : {"fandisk_bommes_quad.obj", "cup_qf_1k.obj", "duck_miq_8_quad.obj"}) {
    SCOPED_TRACE(name);
    checkFamily(buildQuadTopology(loadQuadMesh(qltest::meshDir() + "/" + name)), &seen);
  }
  EXPECT_GT(seen, 0);
}

// The search from one port returns its far ports cheapest first, at most perPort of them, each with a shift.
TEST(ZigzagCandidates, SearchReturnsTheCheapestFarPortsInOrder) {
  const QuadTopology t = buildQuadTopology(defaultMesh());
  int found = 0;
  for (int p = 0; p < int(t.ports.size()); ++p) {
    const std::map<int, int> least = leastLengths(t, p);
    const std::vector<ZigzagPath> paths = zigzagPathsFrom(t, p, 3, 1L << 40);
    EXPECT_EQ(paths.size(), std::min<size_t>(3, least.size())) << "port " << p;
    std::vector<int> sorted;
    for (const auto& [q, len] : least) sorted.push_back(len);
    std::sort(sorted.begin(), sorted.end());
    for (size_t i = 0; i < paths.size(); ++i) {
      EXPECT_EQ(paths[i].X + paths[i].Y, least.at(paths[i].port1)) << "port " << p;
      EXPECT_EQ(paths[i].X + paths[i].Y, sorted[i]) << "port " << p << " path " << i;
      EXPECT_GE(paths[i].Y, 1);
      ++found;
    }
  }
  EXPECT_GT(found, 0);
}

// The state budget: a search that it ends says so, and returns the far ports it had reached (cheapest first); with
// room to spare it says nothing.
TEST(ZigzagCandidates, TheStateBudgetEndsASearchAndIsReported) {
  const QuadTopology t = buildQuadTopology(makeSubdividedCube(6));
  int spentSeen = 0;
  for (int p = 0; p < int(t.ports.size()); ++p) {
    bool spent = true;
    const std::vector<ZigzagPath> all = zigzagPathsFrom(t, p, 4, 1L << 40, &spent);
    EXPECT_FALSE(spent) << "port " << p;
    const std::vector<ZigzagPath> cut = zigzagPathsFrom(t, p, 4, 10, &spent);
    spentSeen += spent ? 1 : 0;
    EXPECT_LE(cut.size(), all.size());
    for (size_t i = 1; i < cut.size(); ++i)
      EXPECT_LE(cut[i - 1].X + cut[i - 1].Y, cut[i].X + cut[i].Y) << "port " << p;
  }
  EXPECT_GT(spentSeen, 0) << "a budget of 10 states never ended a search";
  CandidateOptions o;
  o.family = CandidateFamily::Zigzag;
  o.zigzagStatesPerVertex = 0; // no state at all: every search that gets past the port's edge ends at once
  const CandidateSet none = findCandidates(t, o);
  EXPECT_EQ(none.stats.zigzag, 0);
  EXPECT_GT(none.stats.zigzagBudgetStops, 0);
  o.zigzagStatesPerVertex = 4;
  EXPECT_EQ(findCandidates(t, o).stats.zigzagBudgetStops, 0);
}

// Solves: valid layouts, and the certified optimum never costs more than the extended family's (a superset).
TEST(ZigzagCandidates, OptimumIsValidAndNoDearerThanTheExtendedOne) {
  for (const auto& [name, mesh] : qltest::closedTestMeshes()) {
    SCOPED_TRACE(name);
    SolverOptions so;
    so.timeLimitSeconds = 20;
    so.threads = 1;
    const qltest::TwoFamilySolves s(std::make_shared<const Mesh>(mesh), CandidateFamily::Extended,
                                    CandidateFamily::Zigzag, so);
    const LayoutSolution &a = s.a, &b = s.b;
    ASSERT_NE(b.best(), nullptr);
    EXPECT_TRUE(b.best()->valid);
    if (a.solver.status != SolverStatus::Optimal || b.solver.status != SolverStatus::Optimal) continue;
    EXPECT_LE(b.solver.energy, a.solver.energy);
  }
}

// A real mesh where the zig-zag optimum is proved quickly and is cheaper than the extended one: valid when checked
// again from scratch.
TEST(ZigzagCandidates, RealOptimumIsValidAndCheaper) {
  QL_SKIP_WITHOUT_MESHES();
  SolverOptions so;
  so.nodeLimit = 200000;
  so.threads = 2;
  const qltest::TwoFamilySolves s(
      std::make_shared<const Mesh>(loadQuadMesh(qltest::meshDir() + "/fandisk_bommes_quad.obj")),
      CandidateFamily::Extended, CandidateFamily::Zigzag, so);
  const LayoutSolution &a = s.a, &b = s.b;
  const LayoutPipeline& zig = s.second;
  ASSERT_EQ(a.solver.status, SolverStatus::Optimal);
  ASSERT_EQ(b.solver.status, SolverStatus::Optimal);
  ASSERT_NE(b.best(), nullptr);
  EXPECT_LT(b.solver.energy, a.solver.energy);
  EXPECT_GT(countZigzag(zig.candidates(), b.solver.best), 0);
  const LayoutCheck again = checkLayout(zig.mesh(), zig.topology(), zig.candidates(), b.solver.best);
  EXPECT_TRUE(again.valid);
  EXPECT_EQ(again.patches.size(), b.best()->patches.size());
}

// Open meshes: the zig-zag family solves them as the paper's does (its paths never end on the boundary).
TEST(ZigzagCandidates, OpenMeshesSolveToValidLayouts) {
  QL_SKIP_WITHOUT_MESHES();
  const std::string file = qltest::meshDir() + "/open/inspired_mesh_quads_smooth_open.obj";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << file << " is absent";
  SolverOptions so;
  so.nodeLimit = 20000;
  so.threads = 2;
  const qltest::TwoFamilySolves s(std::make_shared<const Mesh>(loadQuadMesh(file)), CandidateFamily::Paper,
                                  CandidateFamily::Zigzag, so);
  ASSERT_NE(s.b.best(), nullptr);
  EXPECT_TRUE(s.b.best()->valid);
  EXPECT_GT(s.second.topology().boundaryLoops, 0);
  for (const Candidate& c : s.second.candidates().candidates) {
    if (c.zigzag) {
      EXPECT_GE(c.port1, 0) << "zig-zag candidate " << c.id << " ends on the boundary";
    }
  }
  if (s.a.solver.status == SolverStatus::Optimal && s.b.solver.status == SolverStatus::Optimal) {
    EXPECT_LE(s.b.solver.energy, s.a.solver.energy);
  }
}

// The zig-zag solve's first phase, as the pipeline plans it (its paper's problem: the immersed and zig-zag
// candidates held, with that alternative's search escalations), is the paper's solve as the pipeline plans that:
// the same tree, node for node, and the same layout, on generated meshes and on real ones.
TEST(ZigzagCandidates, TheFirstPhaseIsThePapersSolve) {
  std::vector<std::pair<std::string, Mesh>> meshes = qltest::closedTestMeshes();
  if (!qltest::meshDir().empty())
    for (const char* name : {"maxplanck_qf_1k.obj", "spot_qf_1k.obj", "joint_qf_2k.obj"})
      meshes.emplace_back(name, loadQuadMesh(qltest::meshDir() + "/" + name));
  for (auto& [name, mesh] : meshes) {
    SCOPED_TRACE(name);
    const auto shared = std::make_shared<const Mesh>(std::move(mesh));
    const LayoutPipeline paper(shared, qltest::familyOptions(CandidateFamily::Paper));
    const LayoutPipeline zig(shared, qltest::familyOptions(CandidateFamily::Zigzag));
    auto solveOptions = [](const LayoutPipeline& p) {
      SolverOptions so;
      so.nodeLimit = 3000;
      so.maxTies = 1;
      // Slices often enough that the neighbourhood search ends its rounds, and escalates where it may.
      so.improveFirstAt = 64;
      so.improveEvery = 64;
      so.incumbent = p.initialSelection();
      for (const auto& [a, b] : p.overlapPairs()) so.initialCuts.push_back(SelectionCut{{a, b}, {}});
      return so;
    };
    auto oracleOf = [](const LayoutPipeline& p) {
      return [&p](const std::vector<int>& selection) {
        const LayoutCheck check =
            checkLayout(p.mesh(), p.topology(), p.candidates(), selection, ArrangementOptions{false, false, true});
        SelectionCheck out;
        out.valid = check.valid;
        for (const LayoutDefect& d : check.defects) out.cuts.push_back(d.cut);
        return out;
      };
    };
    const SolvePlan paperPlan = paper.solvePlan(solveOptions(paper));
    const SolvePlan zigPlan = zig.solvePlan(solveOptions(zig));
    ASSERT_TRUE(paperPlan.early.empty());
    ASSERT_EQ(zigPlan.early.size(), 1u);
    ASSERT_EQ(zigPlan.early[0].held.size(), 2u);
    ASSERT_EQ(zigPlan.early[0].searchEscalations.size(), 2u);
    SolverOptions firstAlternative = zigPlan.options;
    firstAlternative.searchEscalations = zigPlan.early[0].searchEscalations[0];
    const SolverResult a = solveLayout(paper.problem(1000), oracleOf(paper), paperPlan.options);
    const SolverResult b =
        solveWithoutHeld(zig.problem(1000), oracleOf(zig), firstAlternative, zigPlan.early[0].held[0]);
    EXPECT_EQ(b.status, a.status);
    EXPECT_EQ(b.energy, a.energy);
    EXPECT_EQ(b.nodes, a.nodes);
    EXPECT_EQ(b.relaxations, a.relaxations);
    EXPECT_EQ(b.validityChecks, a.validityChecks);
    // The same candidates, named by their ports and charts.
    auto keys = [](const LayoutPipeline& p, const std::vector<int>& ids) {
      std::vector<std::tuple<int, int, int, int, int>> out;
      for (int id : ids) {
        const Candidate& c = p.candidates().candidates[size_t(id)];
        EXPECT_FALSE(c.immersed || c.zigzag) << "candidate " << id;
        out.emplace_back(c.port0, c.port1, c.X, c.Y, int(c.side));
      }
      std::sort(out.begin(), out.end());
      return out;
    };
    EXPECT_EQ(keys(zig, b.best), keys(paper, a.best));
  }
}

// The plan of a solve: the neighbourhood search escalates beyond the paper's family unless the caller says
// otherwise, and the zig-zag family's first phase holds the right candidates in each alternative.
TEST(ZigzagCandidates, ThePlanOfASolveFollowsTheFamilyAndTheCaller) {
  const auto mesh = std::make_shared<const Mesh>(qltest::closedTestMeshes().front().second);
  for (CandidateFamily family : {CandidateFamily::Paper, CandidateFamily::Extended, CandidateFamily::Zigzag}) {
    SCOPED_TRACE(int(family));
    const LayoutPipeline p(mesh, qltest::familyOptions(family));
    const bool paper = family == CandidateFamily::Paper, zigzag = family == CandidateFamily::Zigzag;
    std::vector<int> immersedOrZigzag, zigzags;
    for (const Candidate& c : p.candidates().candidates) {
      if (c.immersed || c.zigzag) immersedOrZigzag.push_back(c.id);
      if (c.zigzag) zigzags.push_back(c.id);
    }
    if (zigzag) {
      EXPECT_FALSE(zigzags.empty()) << "the test mesh has zig-zag candidates";
    }
    for (int given : {-1, 0, 2}) {
      SCOPED_TRACE(given);
      SolverOptions o;
      o.searchEscalations = given;
      const SolvePlan plan = p.solvePlan(o);
      const int expected = given >= 0 ? given : paper ? 0 : 1;
      EXPECT_EQ(plan.options.searchEscalations, expected);
      if (!zigzag) {
        EXPECT_TRUE(plan.early.empty());
        continue;
      }
      ASSERT_EQ(plan.early.size(), 1u);
      const WarmPhase& first = plan.early[0];
      EXPECT_EQ(first.held, (std::vector<std::vector<int>>{immersedOrZigzag, zigzags}));
      EXPECT_EQ(first.searchEscalations, (std::vector<int>{given >= 0 ? given : 0, expected}))
          << "the paper's problem keeps the paper mode's search unless the caller gives a value";
    }
    // The paper's loop with GLPK solves the whole problem at once.
    SolverOptions glpk;
    glpk.method = SolverMethod::GlpkNoGood;
    EXPECT_TRUE(p.solvePlan(glpk).early.empty());
  }
}

// A solve follows its plan: beyond the paper's family the search escalates by default, and a caller's value
// replaces the family's choice.
TEST(ZigzagCandidates, ASolveEscalatesAsItsPlanSays) {
  QL_SKIP_WITHOUT_MESHES();
  const auto mesh = std::make_shared<const Mesh>(loadQuadMesh(qltest::meshDir() + "/spot_qf_1k.obj"));
  const LayoutPipeline p(mesh, qltest::familyOptions(CandidateFamily::Extended));
  auto checks = [&](int escalations) {
    SolverOptions so;
    so.nodeLimit = 3000;
    so.maxTies = 1;
    so.improveFirstAt = 64;
    so.improveEvery = 64;
    so.searchEscalations = escalations;
    const LayoutSolution s = p.solve(1000, so);
    return std::make_pair(s.solver.validityChecks, s.solver.relaxations);
  };
  const auto byFamily = checks(-1);
  EXPECT_EQ(byFamily, checks(1));
  EXPECT_NE(byFamily, checks(0)) << "the escalated search does other work on this mesh";
}
