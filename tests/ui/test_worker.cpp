// The viewer's worker thread without GL: loads, solves, scenes, cancellation and restarts, newest-wins
// mailboxes. Built as its own executable (test_worker) so it can also run under ThreadSanitizer.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "algo/core/error.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "app/viewer/viewer_worker.h"

namespace {

using namespace std::chrono_literals;

ql::Mesh cube(int n) {
  return ql::makeSubdividedCube(n);
}

std::shared_ptr<const ql::LoadedMesh> load(ql::ViewerWorker& w, std::function<ql::Mesh()> make) {
  int gen = w.requestLoad("test", std::move(make));
  w.waitIdle();
  auto out = w.takeLoad();
  EXPECT_TRUE(out.has_value());
  if (!out) return nullptr;
  EXPECT_EQ(out->generation, gen);
  EXPECT_TRUE(out->error.empty()) << out->error;
  return out->mesh;
}

TEST(JobLane, RunsJobsInKindOrderAndNewestWins) {
  ql::JobLane lane(2);
  std::atomic<bool> release{false};
  std::vector<int> order;
  std::mutex m;
  // Block the lane so the following posts queue up.
  lane.post(1, [&](const std::atomic<bool>&) {
    while (!release.load())
      std::this_thread::sleep_for(1ms);
  });
  while (lane.idle())
    std::this_thread::sleep_for(1ms);
  lane.post(1, [&](const std::atomic<bool>&) {
    std::lock_guard<std::mutex> l(m);
    order.push_back(10);
  });
  lane.post(1, [&](const std::atomic<bool>&) {
    std::lock_guard<std::mutex> l(m);
    order.push_back(11);
  }); // replaces 10
  lane.post(0, [&](const std::atomic<bool>&) {
    std::lock_guard<std::mutex> l(m);
    order.push_back(0);
  });
  release = true;
  lane.waitIdle();
  EXPECT_EQ(order, std::vector<int>({0, 11}));
  EXPECT_TRUE(lane.idle());
}

TEST(JobLane, CancelReachesOnlyTheRunningJobOfThatKind) {
  ql::JobLane lane(2);
  std::atomic<int> cancelledSeen{0};
  std::atomic<bool> started{false};
  lane.post(1, [&](const std::atomic<bool>& cancel) {
    started = true;
    auto t0 = std::chrono::steady_clock::now();
    while (!cancel.load() && std::chrono::steady_clock::now() - t0 < 10s)
      std::this_thread::sleep_for(1ms);
    if (cancel.load()) ++cancelledSeen;
  });
  while (!started.load())
    std::this_thread::sleep_for(1ms);
  lane.cancelRunning(0); // wrong kind: ignored
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(cancelledSeen.load(), 0);
  std::atomic<bool> nextSawCancel{true};
  lane.post(1, [&](const std::atomic<bool>& cancel) { nextSawCancel = cancel.load(); });
  lane.cancelRunning(1);
  lane.waitIdle();
  EXPECT_EQ(cancelledSeen.load(), 1);
  EXPECT_FALSE(nextSawCancel.load()) << "a new job starts with a fresh cancel flag";
}

TEST(JobLane, DestructorStopsARunningJob) {
  auto t0 = std::chrono::steady_clock::now();
  {
    ql::JobLane lane(1);
    std::atomic<bool> started{false};
    lane.post(0, [&](const std::atomic<bool>& cancel) {
      started = true;
      while (!cancel.load())
        std::this_thread::sleep_for(1ms);
    });
    while (!started.load())
      std::this_thread::sleep_for(1ms);
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
}

TEST(ViewerWorker, LoadsAMeshAndReportsErrors) {
  std::atomic<int> wakes{0};
  ql::ViewerWorker w([&] { ++wakes; });
  auto mesh = load(w, [] { return cube(3); });
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->pipeline->topology().numFaces, 54);
  EXPECT_EQ(mesh->display->geometry.positions.size(), size_t(54 * 4));
  EXPECT_GT(wakes.load(), 0);
  w.requestLoad("broken.obj", []() -> ql::Mesh { throw ql::InputError("face 3: not a quad"); });
  w.waitIdle();
  auto bad = w.takeLoad();
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->mesh, nullptr);
  EXPECT_NE(bad->error.find("face 3"), std::string::npos);
  EXPECT_FALSE(w.loading());
}

TEST(ViewerWorker, SolveMatchesADirectSolve) {
  ql::ViewerWorker w;
  auto mesh = load(w, [] { return cube(3); });
  ASSERT_TRUE(mesh);
  ql::SolveRequest r;
  r.alphaMilli = 1500;
  r.threads = 2; // passed on to the solver; the solution does not depend on it
  int id = w.requestSolve(mesh, r);
  w.waitIdle();
  auto out = w.takeSolve();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->solveId, id);
  ASSERT_TRUE(out->solution) << out->error;
  ql::LayoutSolution direct = mesh->pipeline->solve(1500, ql::SolverOptions());
  EXPECT_EQ(out->solution->solver.energy, direct.solver.energy);
  EXPECT_EQ(out->solution->solver.ties, direct.solver.ties);
  EXPECT_FALSE(out->solution->ties.empty());
  EXPECT_FALSE(out->solution->solver.steps.empty()) << "the viewer records the steps";
  EXPECT_FALSE(w.solving());
}

TEST(ViewerWorker, NewAlphaWhileSolvingRestartsAndOnlyTheNewestArrives) {
  ql::ViewerWorker w;
  auto mesh = load(w, [] { return cube(4); });
  ASSERT_TRUE(mesh);
  int last = 0;
  for (int k = 0; k < 30; ++k) {
    (void)w.takeSolve(); // the UI drains whatever is there meanwhile
    ql::SolveRequest r;
    r.alphaMilli = 1000 + 100 * k;
    last = w.requestSolve(mesh, r);
    if (k % 7 == 0) std::this_thread::sleep_for(1ms);
  }
  w.waitIdle();
  auto out = w.takeSolve();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->solveId, last);
  EXPECT_EQ(out->request.alphaMilli, 1000 + 100 * 29);
  ASSERT_TRUE(out->solution);
  EXPECT_EQ(out->solution->alphaMilli, 1000 + 100 * 29);
  EXPECT_FALSE(w.takeSolve().has_value()) << "outcomes are taken once";
}

TEST(ViewerWorker, CancelStopsTheSolveWithoutAResult) {
  ql::ViewerWorker w;
  auto mesh = load(w, [] { return cube(4); });
  ASSERT_TRUE(mesh);
  w.requestSolve(mesh, ql::SolveRequest());
  w.cancelSolve();
  w.waitIdle();
  auto out = w.takeSolve();
  // Either the solve was cancelled (status cancelled, the best so far) or it finished before the cancel arrived.
  if (out) {
    ASSERT_TRUE(out->solution);
    EXPECT_EQ(out->cancelled, out->solution->solver.status == ql::SolverStatus::Cancelled);
  }
  EXPECT_FALSE(w.solving());
}

TEST(ViewerWorker, NewMeshWhileSolvingWins) {
  ql::ViewerWorker w;
  auto first = load(w, [] { return cube(4); });
  ASSERT_TRUE(first);
  w.requestSolve(first, ql::SolveRequest());
  int gen = w.requestLoad("second", [] { return cube(2); });
  w.waitIdle();
  auto loaded = w.takeLoad();
  ASSERT_TRUE(loaded.has_value());
  EXPECT_EQ(loaded->generation, gen);
  ASSERT_TRUE(loaded->mesh);
  EXPECT_EQ(loaded->mesh->pipeline->topology().numFaces, 24);
  auto solve = w.takeSolve();
  if (solve) {
    EXPECT_EQ(solve->meshGeneration, first->generation) << "a leftover solve names its (old) mesh";
  }
}

TEST(ViewerWorker, ScenesForEveryStageAndNewestWins) {
  ql::ViewerWorker w;
  auto mesh = load(w, [] { return cube(3); });
  ASSERT_TRUE(mesh);
  w.requestSolve(mesh, ql::SolveRequest());
  w.waitIdle();
  auto solved = w.takeSolve();
  ASSERT_TRUE(solved && solved->solution);
  int last = 0;
  for (int s = 0; s < ql::kStageCount; ++s) {
    ql::StageView v;
    v.stage = ql::Stage(s);
    last = w.requestScene(mesh, solved->solution, solved->solveId, v);
  }
  w.waitIdle();
  auto scene = w.takeScene();
  ASSERT_TRUE(scene.has_value());
  EXPECT_EQ(scene->sceneId, last);
  EXPECT_EQ(scene->view.stage, ql::Stage::Motorcycle);
  ASSERT_TRUE(scene->scene) << scene->error;
  EXPECT_EQ(scene->scene->vertexColors.size(), mesh->display->geometry.positions.size());
  // A bad selection comes back as an error, not an exception in the worker.
  ql::StageView bad;
  bad.stage = ql::Stage::Sta;
  bad.port = 10000;
  w.requestScene(mesh, nullptr, 0, bad);
  w.waitIdle();
  auto err = w.takeScene();
  ASSERT_TRUE(err.has_value());
  EXPECT_EQ(err->scene, nullptr);
  EXPECT_NE(err->error.find("port 10000"), std::string::npos) << err->error;
}

TEST(ViewerWorker, CancelsAndRestartsALongRealSolve) {
  const std::string path = std::string(QL_MESH_DIR) + "/bunny_qf_1k.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent: skipping the real-mesh cancel test";
  ql::ViewerWorker w;
  auto mesh = load(w, [path] { return ql::loadQuadMesh(path); });
  ASSERT_TRUE(mesh);
  w.requestSolve(mesh, ql::SolveRequest());
  auto t0 = std::chrono::steady_clock::now();
  while (!w.solving() && std::chrono::steady_clock::now() - t0 < 5s)
    std::this_thread::sleep_for(1ms);
  std::this_thread::sleep_for(300ms);
  if (!w.solving()) GTEST_SKIP() << "the solve finished in under 0.3 s: nothing to cancel";
  // Restart with another alpha while it runs: the running solve is cancelled, the new one starts.
  ql::SolveRequest second;
  second.alphaMilli = 3000;
  int id = w.requestSolve(mesh, second);
  std::this_thread::sleep_for(300ms);
  auto t1 = std::chrono::steady_clock::now();
  w.cancelSolve();
  w.waitIdle();
  EXPECT_LT(std::chrono::steady_clock::now() - t1, 5s) << "cancel is honoured between solver steps";
  auto out = w.takeSolve();
  ASSERT_TRUE(out.has_value());
  EXPECT_EQ(out->solveId, id);
  EXPECT_EQ(out->request.alphaMilli, 3000);
  ASSERT_TRUE(out->solution);
  if (out->cancelled) {
    EXPECT_EQ(out->solution->solver.status, ql::SolverStatus::Cancelled);
  }
  EXPECT_FALSE(w.solving());
}

TEST(ViewerWorker, DestroyedWhileBusy) {
  auto t0 = std::chrono::steady_clock::now();
  {
    ql::ViewerWorker w;
    w.requestLoad("a", [] { return cube(6); });
    w.requestLoad("b", [] { return cube(5); });
  }
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 30s);
}

} // namespace
