// bench_solver: our branch-and-bound against the paper's GLPK no-good loop on the same meshes, in one run, plus
// the whole pipeline after loading and a re-solve for a new alpha with the candidates reused.
// Each solve has a time limit (environment QL_BENCH_TIME_LIMIT, seconds, default 60).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "algo/generators.h"
#include "algo/mesh_io.h"
#include "algo/pipeline.h"

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

double timeLimit() {
  const char* s = std::getenv("QL_BENCH_TIME_LIMIT");
  return s ? std::atof(s) : 60.0;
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
    t0 = std::chrono::steady_clock::now();
    ql::LayoutSolution ours = pl.solve(1000, o);
    const double bnbMs = msSince(t0);
    t0 = std::chrono::steady_clock::now();
    ql::LayoutSolution again = pl.solve(2000, o);
    const double resolveMs = msSince(t0);
    ql::SolverOptions g = o;
    g.method = ql::SolverMethod::GlpkNoGood;
    t0 = std::chrono::steady_clock::now();
    ql::LayoutSolution ref = pl.solve(1000, g);
    const double glpkMs = msSince(t0);
    const bool bothOptimal =
        ours.solver.status == ql::SolverStatus::Optimal && ref.solver.status == ql::SolverStatus::Optimal;
    state.counters["faces"] = double(c->mesh->n_faces());
    state.counters["candidates"] = double(pl.candidates().candidates.size());
    state.counters["stages_ms"] = stagesMs;
    state.counters["bnb_ms"] = bnbMs;
    state.counters["bnb_optimal"] = ours.solver.status == ql::SolverStatus::Optimal;
    state.counters["pipeline_ms"] = stagesMs + ours.solveMs + ours.validateMs;
    state.counters["resolve_alpha2_ms"] = resolveMs;
    state.counters["glpk_ms"] = glpkMs;
    state.counters["glpk_optimal"] = ref.solver.status == ql::SolverStatus::Optimal;
    state.counters["glpk_over_bnb"] = bnbMs > 0 ? glpkMs / bnbMs : 0;
    state.counters["same_energy"] = bothOptimal ? double(ours.solver.energy == ref.solver.energy) : -1;
    state.counters["N2"] = ours.best() ? double(ours.best()->patches.size()) : 0;
    state.counters["bnb_M"] = double(ours.solver.M);
    state.counters["glpk_M"] = double(ref.solver.M);
  }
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
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
