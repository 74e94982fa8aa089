// The branch-and-bound's result does not depend on SolverOptions::threads: the whole SolverResult (status, layout,
// ties, gap, counters, the cut pool and every recorded step) is the same for 1, 2 and 4 threads, and for 1 and 3
// threads at batchNodes 1 and at 8, on generated meshes (ties, fixings, an open mesh, several components) and on
// small real meshes, each with a node limit; and a cancelled solve on two threads returns at once.
// Part of test_algo, and built alone as test_tsan (label tsan) in the ThreadSanitizer build.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/pipeline/pipeline.h"
#include "mesh_union.h"
#include "mesh_with_hole.h"
#include "test_helpers.h"

using namespace ql;

namespace {

// A node-limited solve that records its steps and runs the incumbent searches (on their helper thread) every 64
// nodes, so that the searches' merges are compared too.
SolverOptions limited(int64_t nodes) {
  SolverOptions o;
  o.nodeLimit = nodes;
  o.timeLimitSeconds = -1;
  o.recordSteps = true;
  o.improveEvery = 64;
  o.improveFirstAt = 64;
  return o;
}

std::string idText(const std::vector<int>& ids) {
  std::ostringstream s;
  for (int id : ids)
    s << id << ' ';
  return s.str();
}

// Expects `b` to be `a` field by field; the steps are compared up to the first one that differs.
void expectSameResult(const SolverResult& a, const SolverResult& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.failure, b.failure);
  EXPECT_EQ(a.best, b.best);
  EXPECT_EQ(a.energy, b.energy);
  EXPECT_EQ(a.ties, b.ties);
  EXPECT_EQ(a.gap, b.gap);
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.relaxations, b.relaxations);
  EXPECT_EQ(a.validityChecks, b.validityChecks);
  EXPECT_EQ(a.M, b.M);
  EXPECT_EQ(a.improvements, b.improvements);
  EXPECT_EQ(a.cutPool, b.cutPool);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (size_t k = 0; k < a.steps.size(); ++k) {
    const SolverStep &x = a.steps[k], &y = b.steps[k];
    const bool same = x.selection == y.selection && x.bound == y.bound && x.valid == y.valid &&
                      x.fromPool == y.fromPool && x.fractional == y.fractional && x.fromSearch == y.fromSearch &&
                      x.fromNeighbourhood == y.fromNeighbourhood && x.cuts == y.cuts;
    ASSERT_TRUE(same) << "step " << k << " of " << a.steps.size() << ": bound " << x.bound << " / " << y.bound
                      << ", selection " << idText(x.selection) << "/ " << idText(y.selection);
  }
}

// Solves with each thread count and expects the result of the first one every time; returns that result.
SolverResult expectSameForThreads(const LayoutPipeline& pl, SolverOptions o, const std::vector<int>& threads) {
  o.threads = threads[0];
  const SolverResult first = pl.solve(1000, o).solver;
  EXPECT_GT(first.nodes, 0);
  EXPECT_FALSE(first.steps.empty());
  for (size_t k = 1; k < threads.size(); ++k) {
    o.threads = threads[k];
    expectSameResult(first, pl.solve(1000, o).solver,
                     std::to_string(threads[0]) + " vs " + std::to_string(threads[k]) + " threads, batchNodes " +
                         std::to_string(o.batchNodes));
  }
  return first;
}

const std::vector<int> kThreadCounts = {1, 2, 4};

std::shared_ptr<const Mesh> shared(Mesh m) {
  return std::make_shared<const Mesh>(std::move(m));
}

// A torus with five defect pairs: a few thousand nodes to the proof, with incumbents found by the searches.
Mesh torus5() {
  TorusOptions t;
  t.defectPairs = 5;
  t.ringSegments = 20;
  t.tubeSegments = 25;
  return makeTorusWithDefects(t);
}

// gen:zigzag:N (N bars, 2^(N-1) equal-energy layouts).
Mesh zigzag(int steps) {
  ZigzagOptions z;
  z.steps = steps;
  return makeZigzag(z);
}

// A real mesh of the shared folder, or null (the caller skips) when it is absent.
std::shared_ptr<const Mesh> realMesh(const std::string& name) {
  if (qltest::meshDir().empty()) return nullptr;
  const std::filesystem::path p = std::filesystem::path(qltest::meshDir()) / name;
  if (!std::filesystem::exists(p)) return nullptr;
  return shared(loadQuadMesh(p.string()));
}

#define QL_REAL_MESH_OR_SKIP(var, name)                                                                                \
  const auto var = realMesh(name);                                                                                     \
  if (!var) GTEST_SKIP() << name << " is not in the real meshes folder " << QL_MESH_DIR << ": skipping"

} // namespace

// gen:zigzag:4 and gen:zigzag:6: 8 and 32 equal-energy layouts, all of them collected as ties.
TEST(ParallelBnb, ZigzagTiesAreTheSameForEveryThreadCount) {
  for (int steps : {4, 6}) {
    SCOPED_TRACE("gen:zigzag:" + std::to_string(steps));
    LayoutPipeline pl(shared(zigzag(steps)));
    SolverOptions o = limited(2000);
    o.maxTies = 64;
    const SolverResult r = expectSameForThreads(pl, o, kThreadCounts);
    EXPECT_EQ(r.ties.size(), size_t(1) << (steps - 1)) << "the zigzag's equal-energy layouts";
  }
}

// Fixings at the root: the first candidate of the unfixed incumbent forced out, the last one forced in.
TEST(ParallelBnb, FixingsGiveTheSameResultForEveryThreadCount) {
  LayoutPipeline pl(shared(torus5()));
  const SolverResult unfixed = pl.solve(1000, limited(1500)).solver;
  ASSERT_GE(unfixed.best.size(), 2u);
  SolverOptions o = limited(1500);
  o.forceOut = {unfixed.best.front()};
  o.forceIn = {unfixed.best.back()};
  const SolverResult r = expectSameForThreads(pl, o, kThreadCounts);
  ASSERT_FALSE(r.best.empty()) << r.failure;
  EXPECT_NE(r.best, unfixed.best);
}

// Open meshes: a subdivided cube and the torus of five defect pairs, each with one face taken out (interior
// irregular vertices and boundary corners).
TEST(ParallelBnb, OpenMeshesGiveTheSameResultForEveryThreadCount) {
  for (const Mesh& closed : {makeSubdividedCube(3), torus5()}) {
    LayoutPipeline pl(shared(qltest::withoutFace(closed, 4)));
    ASSERT_EQ(pl.topology().boundaryLoops, 1);
    expectSameForThreads(pl, limited(1500), kThreadCounts);
  }
}

// Several components, solved one at a time with the node limit shared out: the zigzag's ties and the torus' tree.
TEST(ParallelBnb, SeveralComponentsGiveTheSameResultForEveryThreadCount) {
  LayoutPipeline pl(shared(qltest::disjointUnion({zigzag(4), torus5()})));
  ASSERT_EQ(pl.topology().components, 2);
  SolverOptions o = limited(2000);
  o.maxTies = 100;
  const SolverResult r = expectSameForThreads(pl, o, kThreadCounts);
  if (r.status == SolverStatus::Optimal) {
    EXPECT_GT(r.ties.size(), 1u) << "the zigzag's ties times the torus' one";
  }
}

// A real closed mesh, stopped by the node limit long before the proof (the searches improve the incumbent).
TEST(ParallelBnb, RealMeshGivesTheSameResultForEveryThreadCount) {
  QL_REAL_MESH_OR_SKIP(mesh, "bunny_qf_1k.obj");
  LayoutPipeline pl(mesh);
  const SolverResult r = expectSameForThreads(pl, limited(300), kThreadCounts);
  EXPECT_EQ(r.status, SolverStatus::LimitReached);
}

// The zig-zag family's first phase runs its two alternatives (the paper's and the extended family's problems) side
// by side once there are two threads: its node-limited solve is the same on one thread and on several.
TEST(ParallelBnb, ZigzagFamilyPhasesGiveTheSameResultForEveryThreadCount) {
  CandidateOptions co;
  co.family = CandidateFamily::Zigzag;
  LayoutPipeline pl(shared(torus5()), co);
  expectSameForThreads(pl, limited(2000), kThreadCounts);
  QL_REAL_MESH_OR_SKIP(mesh, "maxplanck_qf_1k.obj");
  LayoutPipeline real(mesh, co);
  EXPECT_GT(real.candidates().stats.zigzag, 0);
  EXPECT_GT(real.candidates().stats.immersed, 0);
  expectSameForThreads(real, limited(600), kThreadCounts);
}

// A real open mesh.
TEST(ParallelBnb, RealOpenMeshGivesTheSameResultForEveryThreadCount) {
  QL_REAL_MESH_OR_SKIP(mesh, "open/inspired_mesh_quads_conjugate_open.obj");
  LayoutPipeline pl(mesh);
  expectSameForThreads(pl, limited(300), kThreadCounts);
}

// batchNodes may change the result, threads may not: 1 and 3 threads agree at batchNodes 1 and at batchNodes 8.
TEST(ParallelBnb, EachBatchSizeGivesOneResultForEveryThreadCount) {
  LayoutPipeline ties(shared(zigzag(4)));
  LayoutPipeline tree(shared(torus5()));
  for (int batch : {1, 8})
    for (const LayoutPipeline* pl : {&ties, &tree}) {
      SolverOptions o = limited(1500);
      o.batchNodes = batch;
      expectSameForThreads(*pl, o, {1, 3});
    }
}

TEST(ParallelBnb, RealMeshEachBatchSizeGivesOneResultForEveryThreadCount) {
  QL_REAL_MESH_OR_SKIP(mesh, "bunny_qf_1k.obj");
  LayoutPipeline pl(mesh);
  for (int batch : {1, 8}) {
    SolverOptions o = limited(200);
    o.batchNodes = batch;
    expectSameForThreads(pl, o, {1, 3});
  }
}

// A solve without limits on two threads, cancelled after 300 ms, returns within 50 ms of the cancel (200 ms in
// sanitizer builds); the arrangement of the layout it returns, built after the solver, is not counted.
TEST(ParallelBnb, CancelOnTwoThreadsReturnsAtOnce) {
  QL_REAL_MESH_OR_SKIP(mesh, "bunny_qf_1k.obj");
  LayoutPipeline pl(mesh);
#ifdef QUADLAYOUT_SANITIZED
  const double boundMs = 200;
#else
  const double boundMs = 50;
#endif
  std::atomic<bool> cancel{false}, done{false};
  SolverOptions o;
  o.threads = 2;
  o.timeLimitSeconds = -1;
  o.memoryLimitMB = -1;
  o.cancel = &cancel;
  LayoutSolution sol;
  std::thread solver([&] {
    sol = pl.solve(1000, o);
    done = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  const bool endedEarly = done.load();
  const auto t0 = std::chrono::steady_clock::now();
  cancel = true;
  solver.join();
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_FALSE(endedEarly) << "the solve ended before the cancel";
  EXPECT_EQ(sol.solver.status, SolverStatus::Cancelled) << sol.solver.failure;
  EXPECT_LT(ms - sol.validateMs, boundMs) << "the arrangement after the solve took " << sol.validateMs << " ms";
  EXPECT_FALSE(sol.solver.best.empty()) << "a cancelled solve keeps the best layout so far";
}
