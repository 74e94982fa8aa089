// bench_stages: milliseconds per stage (topology, initial separatrices, STA sweep) on the real meshes and on a
// generated cube of about one million quads, with the peak heap of the stages relative to the mesh itself;
// "stages/MESH" sweeps the paper's candidates, "extended/MESH" the extended family (--candidates extended),
// "zigzag/MESH" the zig-zag family on one thread and "zigzag_cores/MESH" on every core (the tool's default);
// "overlaps/MESH" and "overlaps_cores/MESH" list the overlap pairs of the paper's candidates on one thread and on
// every core.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "algo/arrangement/arrangement_overlaps.h"
#include "algo/candidates/candidates.h"
#include "algo/candidates/separatrices.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "alloc_counter.h"

namespace {

struct MeshCase {
  std::string name;
  std::shared_ptr<ql::Mesh> mesh;
  long long meshBytes = 0; // heap held by the OpenMesh mesh
};

std::vector<MeshCase>& cases() {
  static std::vector<MeshCase> all;
  return all;
}

void addCase(const std::string& name, const std::function<ql::Mesh()>& make) {
  long long before = qlbench::bytesInUse.load();
  MeshCase c;
  c.name = name;
  c.mesh = std::make_shared<ql::Mesh>(make());
  c.meshBytes = qlbench::bytesInUse.load() - before;
  cases().push_back(c);
}

void benchStages(benchmark::State& state, const MeshCase* c, ql::CandidateFamily family, int threads) {
  ql::CandidateOptions options;
  options.family = family;
  options.threads = threads;
  double topo = 0, initial = 0, sta = 0;
  long long peakExtra = 0;
  size_t candidates = 0;
  for (auto _ : state) {
    long long base = qlbench::bytesInUse.load();
    qlbench::resetPeak();
    auto t0 = std::chrono::steady_clock::now();
    ql::QuadTopology t = ql::buildQuadTopology(*c->mesh);
    auto t1 = std::chrono::steady_clock::now();
    ql::InitialLayout in = ql::traceInitialSeparatrices(t);
    auto t2 = std::chrono::steady_clock::now();
    ql::CandidateSet cs = ql::findCandidates(t, options);
    auto t3 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(in.numPatches);
    candidates = cs.candidates.size();
    topo += std::chrono::duration<double, std::milli>(t1 - t0).count();
    initial += std::chrono::duration<double, std::milli>(t2 - t1).count();
    sta += std::chrono::duration<double, std::milli>(t3 - t2).count();
    peakExtra = std::max(peakExtra, qlbench::peakBytes.load() - base);
  }
  const double n = double(state.iterations());
  state.counters["faces"] = double(c->mesh->n_faces());
  state.counters["topology_ms"] = topo / n;
  state.counters["initial_ms"] = initial / n;
  state.counters["sta_ms"] = sta / n;
  state.counters["candidates"] = double(candidates);
  state.counters["threads"] = double(threads);
  state.counters["mesh_MB"] = double(c->meshBytes) / 1e6;
  state.counters["stages_peak_MB"] = double(peakExtra) / 1e6;
  // Peak of everything in memory during the stages (mesh included) over the mesh alone.
  state.counters["peak_over_mesh"] = double(c->meshBytes + peakExtra) / double(std::max(1LL, c->meshBytes));
}

// The overlap pairs of the paper's candidates (findOverlapPairs, the pipeline's stage after the sweep) on `threads`
// threads.
void benchOverlaps(benchmark::State& state, const MeshCase* c, int threads) {
  const ql::QuadTopology t = ql::buildQuadTopology(*c->mesh);
  const ql::CandidateSet cs = ql::findCandidates(t, {});
  size_t pairs = 0;
  long long peakExtra = 0;
  for (auto _ : state) {
    long long base = qlbench::bytesInUse.load();
    qlbench::resetPeak();
    pairs = ql::findOverlapPairs(t, cs, threads).size();
    peakExtra = std::max(peakExtra, qlbench::peakBytes.load() - base);
  }
  state.counters["candidates"] = double(cs.candidates.size());
  state.counters["pairs"] = double(pairs);
  state.counters["threads"] = double(threads);
  state.counters["peak_MB"] = double(peakExtra) / 1e6;
}

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  std::filesystem::path dir(QL_MESH_DIR);
  if (std::filesystem::is_directory(dir)) {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.is_regular_file() && e.path().extension() == ".obj") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const std::string& f : files)
      addCase(std::filesystem::path(f).filename().string(), [&] { return ql::loadQuadMesh(f); });
  } else {
    std::fprintf(stderr, "bench_stages: real meshes folder %s is absent: only the generated mesh is measured\n",
                 QL_MESH_DIR);
  }
  addCase("generated_cube_408 (998784 quads)", [] { return ql::makeSubdividedCube(408); });
  for (const MeshCase& c : cases())
    benchmark::RegisterBenchmark(("stages/" + c.name).c_str(), benchStages, &c, ql::CandidateFamily::Paper, 1)
        ->Unit(benchmark::kMillisecond);
  for (const MeshCase& c : cases())
    benchmark::RegisterBenchmark(("extended/" + c.name).c_str(), benchStages, &c, ql::CandidateFamily::Extended, 1)
        ->Unit(benchmark::kMillisecond);
  for (const MeshCase& c : cases())
    benchmark::RegisterBenchmark(("zigzag/" + c.name).c_str(), benchStages, &c, ql::CandidateFamily::Zigzag, 1)
        ->Unit(benchmark::kMillisecond);
  const int cores = int(std::max(1u, std::thread::hardware_concurrency()));
  for (const MeshCase& c : cases())
    benchmark::RegisterBenchmark(("zigzag_cores/" + c.name).c_str(), benchStages, &c, ql::CandidateFamily::Zigzag,
                                 cores)
        ->Unit(benchmark::kMillisecond);
  for (const MeshCase& c : cases())
    for (int threads : {1, cores})
      benchmark::RegisterBenchmark(("overlaps" + std::string(threads == 1 ? "" : "_cores") + "/" + c.name).c_str(),
                                   benchOverlaps, &c, threads)
          ->Unit(benchmark::kMillisecond);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
