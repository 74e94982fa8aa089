// Times one minimum-weight perfect matching on a random sparse graph (2000 nodes, 10000 edges), and the
// branch-and-bound's reused relaxation.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <numeric>
#include <random>
#include <vector>

#include "algo/solve/matching.h"
#include "algo/solve/relaxation.h"

namespace {

// A random graph that holds a perfect matching: a random pairing plus random extra edges.
std::vector<ql::MatchingEdge> randomGraph(int nodes, int edges, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<int> perm(nodes);
  std::iota(perm.begin(), perm.end(), 0);
  std::shuffle(perm.begin(), perm.end(), rng);
  std::uniform_int_distribution<int64_t> weight(1000, 30000);
  std::vector<ql::MatchingEdge> result;
  for (int i = 0; i + 1 < nodes; i += 2) result.push_back({perm[i], perm[i + 1], weight(rng)});
  // Extra edges join nearby nodes (as candidates join nearby ports on a mesh).
  std::uniform_int_distribution<int> node(0, nodes - 1), offset(1, 40);
  while (int(result.size()) < edges) {
    int a = node(rng), b = (a + offset(rng)) % nodes;
    result.push_back({a, b, weight(rng)});
  }
  return result;
}

void BM_MinWeightPerfectMatching(benchmark::State& state) {
  const int nodes = int(state.range(0)), edges = int(state.range(1));
  auto graph = randomGraph(nodes, edges, 7);
  for (auto _ : state) {
    auto r = ql::minWeightPerfectMatching(nodes, graph);
    benchmark::DoNotOptimize(r.weight);
  }
}
BENCHMARK(BM_MinWeightPerfectMatching)->Args({2000, 10000})->Args({200, 1000})->Unit(benchmark::kMillisecond);

// The same with a quarter of the edges forbidden and ten edges forced (a branch-and-bound node).
void BM_MatchingWithFixings(benchmark::State& state) {
  const int nodes = 2000, edges = 10000;
  auto graph = randomGraph(nodes, edges, 7);
  std::vector<char> allowed(graph.size(), 1);
  for (size_t i = 0; i < graph.size(); i += 4) allowed[i] = 0;
  std::vector<int> forced;
  for (int i = 1; i < 40; i += 4) forced.push_back(i);
  for (int id : forced) allowed[id] = 1;
  for (auto _ : state) {
    auto r = ql::minWeightPerfectMatching(nodes, graph, &allowed, &forced);
    benchmark::DoNotOptimize(r.weight);
  }
}
BENCHMARK(BM_MatchingWithFixings)->Unit(benchmark::kMillisecond);

// The branch-and-bound's relaxation: one graph kept across solves, a different edge forbidden each time, with the
// reduced costs.
void BM_ReusedRelaxationWithReducedCosts(benchmark::State& state) {
  const int nodes = int(state.range(0)), edges = int(state.range(1));
  auto graph = randomGraph(nodes, edges, 7);
  auto base = ql::minWeightPerfectMatching(nodes, graph);
  ql::MatchingRelaxation relaxation(nodes, graph);
  std::vector<char> fix(graph.size(), 0);
  std::vector<int64_t> rc;
  size_t k = 0;
  for (auto _ : state) {
    const int out = base.edges[k++ % base.edges.size()];
    fix[out] = 2;
    auto r = relaxation.solve(fix, &rc);
    fix[out] = 0;
    benchmark::DoNotOptimize(r.weight);
  }
}
BENCHMARK(BM_ReusedRelaxationWithReducedCosts)->Args({2000, 10000})->Args({200, 1000})->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
