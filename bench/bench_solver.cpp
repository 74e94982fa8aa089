// bench_solver: the branch-and-bound against the paper's GLPK no-good loop on the same meshes, in one run, plus
// the whole pipeline after loading and a re-solve for a new alpha with the candidates reused; and
// ("threads/MESH/N") the branch-and-bound's nodes per second on N threads, over a fixed number of nodes; and
// ("candidates/MESH/FAMILY") one solve with the paper's or the extended candidates: the stages, the layout at the
// time limit and when its incumbent was found; and ("check/MESH") one validity check of the base complex, as the
// solver's oracle makes it (defects and their cuts, no geometry, no face labels).
// Each solve has a time limit (environment QL_BENCH_TIME_LIMIT, seconds, default 60). Solves shorter than 200 ms
// are repeated and averaged, for both solvers alike; "pipeline" is the first (cold) solve after the stages.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "algo/arrangement/arrangement.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/pipeline/pipeline.h"

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double timeLimit() {
  const char* s = std::getenv("QL_BENCH_TIME_LIMIT");
  return s ? std::atof(s) : 60.0;
}

// Solves until at least `minMs` have passed (at least once) and returns the last solution, with the mean wall
// time per solve (ms) and the mean of the solver's own time (solveMs) in `meanSolveMs`: one cold run of a
// sub-millisecond solve measures page faults and first allocations more than the solver.
ql::LayoutSolution timedSolve(const ql::LayoutPipeline& pl, int64_t alphaMilli, const ql::SolverOptions& o,
                              double minMs, double& meanMs, double& meanSolveMs) {
  ql::LayoutSolution sol;
  double total = 0, solveTotal = 0;
  int runs = 0;
  do {
    const auto t0 = std::chrono::steady_clock::now();
    sol = pl.solve(alphaMilli, o);
    total += msSince(t0);
    solveTotal += sol.solveMs;
    ++runs;
  } while (total < minMs);
  meanMs = total / runs;
  meanSolveMs = solveTotal / runs;
  return sol;
}

struct Case {
  std::string name;
  std::shared_ptr<const ql::Mesh> mesh;
};

void benchSolver(benchmark::State& state, const Case* c) {
  for (auto _ : state) {
    auto t0 = std::chrono::steady_clock::now();
    ql::LayoutPipeline pl(c->mesh);
    const double stagesMs = msSince(t0);
    ql::SolverOptions o;
    o.timeLimitSeconds = timeLimit();
    o.maxTies = 1;
    constexpr double kMinMs = 200; // repeat solves faster than this (same for both solvers)
    double bnbMs = 0, bnbSolveMs = 0, resolveMs = 0, resolveSolveMs = 0, glpkMs = 0, glpkSolveMs = 0;
    // The pipeline's first solve, alone: what a user waits for after loading.
    t0 = std::chrono::steady_clock::now();
    ql::LayoutSolution first = pl.solve(1000, o);
    const double firstMs = msSince(t0);
    ql::LayoutSolution ours = timedSolve(pl, 1000, o, kMinMs, bnbMs, bnbSolveMs);
    timedSolve(pl, 2000, o, kMinMs, resolveMs, resolveSolveMs);
    ql::SolverOptions g = o;
    g.method = ql::SolverMethod::GlpkNoGood;
    ql::LayoutSolution ref = timedSolve(pl, 1000, g, kMinMs, glpkMs, glpkSolveMs);
    const bool bothOptimal =
        ours.solver.status == ql::SolverStatus::Optimal && ref.solver.status == ql::SolverStatus::Optimal;
    state.counters["faces"] = double(c->mesh->n_faces());
    state.counters["candidates"] = double(pl.candidates().candidates.size());
    state.counters["stages_ms"] = stagesMs;
    state.counters["bnb_ms"] = bnbMs;
    state.counters["bnb_optimal"] = ours.solver.status == ql::SolverStatus::Optimal;
    state.counters["pipeline_ms"] = stagesMs + first.solveMs + first.validateMs;
    state.counters["first_solve_ms"] = firstMs;
    state.counters["resolve_alpha2_ms"] = resolveMs;
    state.counters["glpk_ms"] = glpkMs;
    state.counters["glpk_optimal"] = ref.solver.status == ql::SolverStatus::Optimal;
    state.counters["glpk_over_bnb"] = bnbMs > 0 ? glpkMs / bnbMs : 0;
    // The solvers alone (without the full arrangement of the result, which both then build the same way).
    state.counters["bnb_solve_ms"] = bnbSolveMs;
    state.counters["glpk_solve_ms"] = glpkSolveMs;
    state.counters["glpk_over_bnb_solve"] = bnbSolveMs > 0 ? glpkSolveMs / bnbSolveMs : 0;
    state.counters["same_energy"] = bothOptimal ? double(ours.solver.energy == ref.solver.energy) : -1;
    state.counters["N2"] = ours.best() ? double(ours.best()->patches.size()) : 0;
    state.counters["bnb_M"] = double(ours.solver.M);
    state.counters["glpk_M"] = double(ref.solver.M);
  }
}

// Nodes per second of one node-limited solve (environment QL_BENCH_NODES, default 60000 nodes) on `threads`
// threads: the tree is the same for every thread count, so the times compare the same work.
void benchThreads(benchmark::State& state, const Case* c, int threads) {
  const char* nodesText = std::getenv("QL_BENCH_NODES");
  const int64_t nodes = nodesText ? std::atoll(nodesText) : 60000;
  for (auto _ : state) {
    ql::LayoutPipeline pl(c->mesh);
    ql::SolverOptions o;
    o.nodeLimit = nodes;
    o.maxTies = 1;
    o.threads = threads;
    const auto t0 = std::chrono::steady_clock::now();
    ql::LayoutSolution sol = pl.solve(1000, o);
    const double ms = msSince(t0);
    state.counters["threads"] = threads;
    state.counters["batch"] = o.batchNodes;
    state.counters["nodes"] = double(sol.solver.nodes);
    state.counters["solve_ms"] = ms;
    state.counters["nodes_per_s"] = ms > 0 ? 1000.0 * double(sol.solver.nodes) / ms : 0;
    state.counters["optimal"] = sol.solver.status == ql::SolverStatus::Optimal;
    state.counters["energy"] = double(sol.solver.energy);
  }
}

// One solve with the candidate family `family` on every core, within the time limit: the stages' time, N2 and the
// time at which the last incumbent improvement arrived (the layout a user sees from then on).
void benchFamily(benchmark::State& state, const Case* c, ql::CandidateFamily family) {
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    ql::CandidateOptions co;
    co.family = family;
    ql::LayoutPipeline pl(c->mesh, co);
    const double stagesMs = msSince(t0);
    ql::SolverOptions o;
    o.timeLimitSeconds = timeLimit();
    o.maxTies = 1;
    o.threads = int(std::max(1u, std::thread::hardware_concurrency()));
    int64_t lastIncumbent = -1;
    double lastImprovementMs = 0;
    const auto solveStart = std::chrono::steady_clock::now();
    o.progress = [&](const ql::SolverProgress& p) {
      if (p.hasIncumbent && p.incumbent != lastIncumbent) {
        lastIncumbent = p.incumbent;
        lastImprovementMs = msSince(solveStart);
      }
    };
    ql::LayoutSolution sol = pl.solve(1000, o);
    state.counters["faces"] = double(c->mesh->n_faces());
    state.counters["candidates"] = double(pl.candidates().candidates.size());
    state.counters["immersed"] = double(pl.candidates().stats.immersed);
    state.counters["zigzag"] = double(pl.candidates().stats.zigzag);
    state.counters["stages_ms"] = stagesMs;
    state.counters["solve_ms"] = sol.solveMs;
    state.counters["last_improvement_ms"] = lastImprovementMs;
    state.counters["optimal"] = sol.solver.status == ql::SolverStatus::Optimal;
    state.counters["N2"] = sol.best() ? double(sol.best()->patches.size()) : 0;
    state.counters["energy"] = double(sol.solver.energy) / 1000.0;
  }
}

void benchCheck(benchmark::State& state, const Case* c) {
  const ql::LayoutPipeline pl(c->mesh);
  const ql::ArrangementOptions oracle{false, false, true};
  size_t patches = 0;
  int crossings = 0;
  for (auto _ : state) {
    const ql::LayoutCheck check =
        ql::checkLayout(pl.mesh(), pl.topology(), pl.candidates(), pl.initialSelection(), oracle);
    patches = check.patches.size();
    crossings = check.numCrossings();
  }
  state.counters["patches"] = double(patches);
  state.counters["crossings"] = double(crossings);
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  static std::vector<Case> cases;
  cases.push_back({"default_blob", std::make_shared<const ql::Mesh>(ql::makeSpiralBlob())});
  cases.push_back({"torus_defects", std::make_shared<const ql::Mesh>(ql::makeTorusWithDefects())});
  std::filesystem::path dir(QL_MESH_DIR);
  if (std::filesystem::is_directory(dir)) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".obj" && e.file_size() < (4u << 20))
        files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files)
      cases.push_back({std::filesystem::path(f).filename().string(), std::make_shared<const ql::Mesh>(ql::loadQuadMesh(f))});
  } else {
    std::fprintf(stderr, "bench_solver: real meshes folder %s is absent: only generated meshes are measured\n",
                 QL_MESH_DIR);
  }
  for (const Case& c : cases)
    benchmark::RegisterBenchmark(("solver/" + c.name).c_str(), benchSolver, &c)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1);
  std::vector<int> threadCounts = {1, 2};
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  if (cores > 2) threadCounts.push_back(cores);
  for (const Case& c : cases)
    for (int t : threadCounts)
      benchmark::RegisterBenchmark(("threads/" + c.name + "/" + std::to_string(t)).c_str(), benchThreads, &c, t)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
  for (const Case& c : cases)
    for (ql::CandidateFamily f :
         {ql::CandidateFamily::Paper, ql::CandidateFamily::Extended, ql::CandidateFamily::Zigzag})
      benchmark::RegisterBenchmark(("candidates/" + c.name + "/" + ql::toString(f)).c_str(), benchFamily, &c, f)
          ->Unit(benchmark::kMillisecond)
          ->Iterations(1);
  for (const Case& c : cases)
    benchmark::RegisterBenchmark(("check/" + c.name).c_str(), benchCheck, &c)->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
