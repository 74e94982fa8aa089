// `quadlayout solve` and `quadlayout table`.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

#include "algo/candidates/motorcycle.h"
#include "algo/core/decimal.h"
#include "algo/core/error.h"
#include "algo/mesh/default_mesh.h"
#include "algo/mesh/mesh_io.h"
#include "algo/output/layout_quality.h"
#include "algo/output/motorcycle_export.h"
#include "algo/output/report.h"
#include "algo/output/run_files.h"
#include "algo/pipeline/pipeline.h"
#include "app/cli/cli_args.h"
#include "app/cli/cli_commands.h"

namespace ql {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

const std::vector<OptionSpec> kSolveOptions = {
    {"alpha", true},      {"max-wid", true},   {"length", true},     {"candidates", true}, {"zigzag-paths", true}, {"out", true},        {"solver", true},
    {"time-limit", true}, {"node-limit", true}, {"memory-limit", true}, {"ties", true},      {"force-in", true},
    {"force-out", true},  {"layout", true},      {"threads", true},   {"batch-nodes", true}, {"plain-nogood", false}, {"no-timings", false},
    {"stages-only", false}, {"help", false}};

// Everything `solve` and `table` share: the parsed options.
struct SolveSettings {
  LayoutRequest request;
  SolverOptions solver;
  std::string outDir;
  bool timings = true;
  bool stagesOnly = false;
  bool motorcycle = false; // --layout motorcycle: the motorcycle T-layout instead of the optimal layout
};

// `defaultThreads`: the solver's threads when --threads is absent.
SolveSettings readSettings(const ParsedArgs& a, int defaultThreads) {
  SolveSettings s;
  s.request = parseLayoutRequest(a);
  if (a.has("solver")) {
    std::string m = a.get("solver");
    if (m == "bnb") s.solver.method = SolverMethod::BranchAndBound;
    else if (m == "glpk-nogood") s.solver.method = SolverMethod::GlpkNoGood;
    else throw UsageError("option --solver: '" + m + "' is not one of bnb, glpk-nogood");
  }
  s.solver.timeLimitSeconds = timeLimitOption(a);
  s.solver.nodeLimit = nodeLimitOption(a);
  s.solver.threads = threadsOption(a, defaultThreads);
  s.request.candidates.threads = s.solver.threads;
  s.solver.batchNodes = batchNodesOption(a);
  if (a.has("memory-limit")) {
    s.solver.memoryLimitMB = parseInteger("memory-limit", a.get("memory-limit"), 0, int64_t(1) << 40);
    if (s.solver.memoryLimitMB == 0) s.solver.memoryLimitMB = -1; // 0: no limit
  }
  if (a.has("ties")) s.solver.maxTies = int(parseInteger("ties", a.get("ties"), 1, 100000));
  if (a.has("force-in")) s.solver.forceIn = parseIdList("force-in", a.get("force-in"));
  if (a.has("force-out")) s.solver.forceOut = parseIdList("force-out", a.get("force-out"));
  if (a.has("plain-nogood")) s.solver.useDefectCuts = false;
  s.timings = !a.has("no-timings");
  s.stagesOnly = a.has("stages-only");
  if (a.has("layout")) {
    const std::string l = a.get("layout");
    if (l == "motorcycle") s.motorcycle = true;
    else if (l != "optimal") throw UsageError("option --layout: '" + l + "' is not one of optimal, motorcycle");
  }
  // The motorcycle layout runs no solve and uses no candidate: the options of those would be ignored.
  if (s.motorcycle)
    for (const char* o : {"alpha", "max-wid", "length", "candidates", "zigzag-paths", "solver", "time-limit", "node-limit", "memory-limit", "ties",
                          "force-in", "force-out", "plain-nogood", "stages-only", "threads", "batch-nodes"})
      if (a.has(o)) throw UsageError(std::string("option --") + o + " has no meaning with --layout motorcycle (no solve)");
  s.outDir = a.get("out");
  return s;
}

std::shared_ptr<const Mesh> loadMeshArgument(const std::string& arg) {
  if (arg == "default") return std::make_shared<const Mesh>(defaultMesh());
  return std::make_shared<const Mesh>(loadQuadMesh(arg));
}

void checkFixings(const LayoutPipeline& pl, const SolverOptions& o) {
  const int n = int(pl.candidates().candidates.size());
  for (int id : o.forceIn)
    if (id >= n) throw InputError("--force-in: candidate " + std::to_string(id) + " does not exist (there are " +
                                  std::to_string(n) + " candidates, ids 0.." + std::to_string(n - 1) + ")");
  for (int id : o.forceOut)
    if (id >= n) throw InputError("--force-out: candidate " + std::to_string(id) + " does not exist (there are " +
                                  std::to_string(n) + " candidates, ids 0.." + std::to_string(n - 1) + ")");
  for (int a : o.forceIn)
    for (int b : o.forceOut)
      if (a == b) throw InputError("candidate " + std::to_string(a) + " is both forced in and forced out");
}

} // namespace

void printSolveHelp() {
  std::printf(
      "usage: quadlayout solve MESH [options]\n"
      "Computes the optimal quad patch layout of MESH and prints one JSON report on stdout.\n"
      "MESH: an OBJ, OFF, PLY or OM file of an all-quad mesh (closed, or open: its boundary is kept as layout\n"
      "      arcs), or 'default'.\n"
      "\n"
      "  --alpha A          weight of L_wid in En = L_ext + alpha L_wid, A >= 1, up to 3 decimals (default 2\n"
      "                     with --candidates zigzag, 1 with paper and extended)\n"
      "  --max-wid W        sweep STAs up to L_wid = W (default unlimited)\n"
      "  --length L         edges (L_ext, L_wid as edge counts, the paper; default) or geometric (measured on\n"
      "                     the surface: the STA rectangle's mean side lengths, in mean edge lengths)\n"
      "  --candidates C     paper (the STAs of injective rectangles: the paper), extended (also those of\n"
      "                     immersed rectangles, which may overlap themselves) or zigzag (also separatrices\n"
      "                     that shift sideways any number of times; default): docs/extended_candidates.md\n"
      "  --zigzag-paths K   zigzag: the zig-zag paths searched from each port, to its K nearest\n"
      "                     far ports, 1..1000 (default 4)\n"
      "  --solver S         bnb (branch-and-bound with matching bounds, default) or glpk-nogood (the paper's loop with GLPK)\n"
      "  --plain-nogood     glpk-nogood: add only the paper's Eqn. 4 cuts, not the defect cuts\n"
      "  --time-limit S     stop after S seconds and report the incumbent and the gap (default 60; 0: none)\n"
      "  --node-limit N     stop after N branch-and-bound nodes / BIP solves (default none)\n"
      "  --memory-limit MB  bnb: stop when the open nodes hold MB megabytes, counted by size, and report\n"
      "                     the incumbent and the gap (default 4096; 0: none)\n"
      "  --ties K           collect up to K equal-optimal layouts, the optimum included (default 16)\n"
      "  --threads N        threads of the zig-zag search, the overlap pairs and bnb's open nodes, 1..1024\n"
      "                     (default: every core); the result and the report do not depend on N\n"
      "  --batch-nodes B    bnb: open nodes taken and evaluated together per step, 1..4096 (default 16); the\n"
      "                     search depends on B (1: one node at a time), never on --threads\n"
      "  --force-in I,J     candidate ids that must be in the layout (ids: see candidates.json)\n"
      "  --force-out K,L    candidate ids that must not be in the layout\n"
      "  --layout L         optimal (the certified quad layout, default) or motorcycle (the motorcycle-graph\n"
      "                     T-layout: no solve; with --out its report.json, initial_separatrices.obj,\n"
      "                     base_complex.obj, patches.txt, separatrices.obj and layout.json)\n"
      "  --out DIR          also write report.json, candidates.json, initial_separatrices.obj,\n"
      "                     base_complex.obj, patches.txt, separatrices.obj, layout.json, bip.lp and\n"
      "                     tie_K/ into DIR\n"
      "  --stages-only      stop after the stages (topology, initial separatrices, STAs): no solve\n"
      "  --no-timings       write all timings as 0, so that reports are byte-identical between runs\n"
      "                     (a solve stopped by --time-limit depends on the machine's speed; --node-limit does not)\n");
}

void printTableHelp() {
  std::printf(
      "usage: quadlayout table MESH... [--alpha A] [--length L] [--candidates C] [--time-limit S (default 60, 0: none)]\n"
      "                                [--node-limit N] [--solver S] [--max-wid W] [--jobs J] [--threads N]\n"
      "                                [--batch-nodes B] [--zigzag-paths K] [--no-timings]\n"
      "Solves each mesh and prints a Markdown table with the paper's Table 1 columns (model, N1, N2, M, T)\n"
      "plus irregular vertices, ports, candidates, energy, whether the optimum was proven, and the quality\n"
      "columns: LB (the least patch count of any quad layout), MC (patches of the motorcycle T-layout), N2 / LB,\n"
      "and the shape of N2's patches: corner angles' mean and worst deviation from 90 degrees, mean and worst\n"
      "ratio of opposite side lengths (docs/quality.md); last, whether N2's layout passed the exact quad-layout\n"
      "test (valid: yes or no).\n"
      "T is the time in seconds from the loaded mesh to the proven layout (0 with --no-timings).\n"
      "--jobs J solves J meshes at once (default 1); the rows stay in input order, and with --node-limit the table\n"
      "is the same for every J.\n"
      "--threads N: threads of each mesh's zig-zag search, overlap pairs and branch-and-bound, 1..1024 (default:\n"
      "the cores divided by J, at least 1); the table does not depend on N. --batch-nodes B as for solve.\n");
}

int runSolve(const std::vector<std::string>& args) {
  auto tStart = std::chrono::steady_clock::now();
  ParsedArgs a = parseArgs(args, kSolveOptions);
  if (a.positional.size() != 1) throw UsageError("solve takes exactly one MESH");
  SolveSettings s = readSettings(a, defaultThreads());
  ReportInfo info;
  info.file = a.positional[0];
  info.withTimings = s.timings;
  auto t0 = std::chrono::steady_clock::now();
  auto mesh = loadMeshArgument(info.file);
  info.loadMs = msSince(t0);
  LayoutPipeline pl(mesh, s.request.candidates);
  checkFixings(pl, s.solver);
  if (s.motorcycle) {
    if (pl.topology().irregularVertices.empty())
      std::fprintf(stderr, "quadlayout: %s has no irregular vertex: no motorcycle starts\n", info.file.c_str());
    auto tm = std::chrono::steady_clock::now();
    const MotorcycleLayout mc = traceMotorcycles(pl.topology());
    const MotorcycleGraph graph = buildMotorcycleGraph(pl.topology(), mc);
    const double mcMs = msSince(tm);
    info.totalMs = msSince(tStart);
    std::string report = buildMotorcycleReport(pl, mc, graph, info, mcMs);
    if (!s.outDir.empty()) writeMotorcycleRunFiles(s.outDir, pl, mc, graph, report);
    std::fputs(report.c_str(), stdout);
    return 0;
  }
  if (pl.topology().irregularVertices.empty() || s.stagesOnly) {
    if (pl.topology().irregularVertices.empty())
      std::fprintf(stderr, "quadlayout: %s has no irregular vertex: nothing to lay out\n", info.file.c_str());
    info.totalMs = msSince(tStart);
    std::string report = buildReport(pl, nullptr, s.solver, info);
    if (!s.outDir.empty()) writeRunFiles(s.outDir, pl, nullptr, s.solver, report);
    std::fputs(report.c_str(), stdout);
    return 0;
  }
  LayoutSolution sol = pl.solve(s.request.alphaMilli, s.solver);
  if (sol.solver.status == SolverStatus::Infeasible) throw InputError(sol.solver.failure);
  info.totalMs = msSince(tStart);
  std::string report = buildReport(pl, &sol, s.solver, info);
  if (!s.outDir.empty()) writeRunFiles(s.outDir, pl, &sol, s.solver, report);
  std::fputs(report.c_str(), stdout);
  return 0;
}

namespace {

// One row of the table for one mesh (the mesh is loaded, its stages built and solved here).
std::string tableRow(const std::string& file, const SolveSettings& s) {
  auto mesh = loadMeshArgument(file);
  auto t0 = std::chrono::steady_clock::now();
  LayoutPipeline pl(mesh, s.request.candidates);
  std::string name = file;
  size_t slash = name.find_last_of('/');
  if (slash != std::string::npos) name = name.substr(slash + 1);
  const QuadTopology& t = pl.topology();
  char buf[1024];
  if (t.irregularVertices.empty()) {
    std::snprintf(buf, sizeof buf,
                  "| %s | 0 | 0 | 0 | %d | - | - | - | - | nothing to lay out | %d | %d | - | - | - | - | - | - |\n",
                  name.c_str(), pl.initial().numPatches, layoutLowerBound(t), traceMotorcycles(t).numPatches());
    return buf;
  }
  LayoutSolution sol = pl.solve(s.request.alphaMilli, s.solver);
  const double secs = s.timings ? msSince(t0) / 1000.0 : 0.0;
  const LayoutCheck* best = sol.best();
  const int n2 = best ? int(best->patches.size()) : 0, lb = layoutLowerBound(t);
  const ShapeStats shape = best ? layoutShape(*best) : ShapeStats();
  std::snprintf(buf, sizeof buf,
                "| %s | %d | %d | %d | %d | %d | %lld | %.2f | %s | %s | %d | %d | %.2f | %.1f | %.1f | %.2f | %.2f "
                "| %s |\n",
                name.c_str(), int(t.irregularVertices.size()), int(t.ports.size()),
                int(pl.candidates().candidates.size()), pl.initial().numPatches, n2, (long long)sol.solver.M, secs,
                milliText(sol.solver.energy).c_str(),
                sol.solver.status == SolverStatus::Optimal ? "yes" : toString(sol.solver.status), lb,
                traceMotorcycles(t).numPatches(), double(n2) / lb, shape.angleMean, shape.angleWorst,
                shape.ratioMean, shape.ratioWorst, !best ? "-" : best->valid ? "yes" : "no");
  return buf;
}

} // namespace

int runTable(const std::vector<std::string>& args) {
  std::vector<OptionSpec> specs = {{"alpha", true},   {"time-limit", true}, {"node-limit", true}, {"solver", true},
                                   {"max-wid", true}, {"length", true},     {"candidates", true}, {"zigzag-paths", true}, {"jobs", true},       {"threads", true},       {"batch-nodes", true},
                                   {"no-timings", false}, {"help", false}};
  ParsedArgs a = parseArgs(args, specs);
  if (a.positional.empty()) throw UsageError("table needs at least one MESH");
  const int jobs = a.has("jobs") ? int(parseInteger("jobs", a.get("jobs"), 1, 256)) : 1;
  SolveSettings s = readSettings(a, std::max(1, defaultThreads() / jobs)); // the cores shared by the J solves
  s.solver.maxTies = 1;
  const int files = int(a.positional.size());
  std::printf("| model | irregular | ports | candidates | N1 | N2 | M | T (s) | energy | optimal | LB | MC | N2 / LB "
              "| angle mean | angle worst | ratio mean | ratio worst | valid |\n");
  std::printf("|:---|---:|---:|---:|---:|---:|---:|---:|---:|:---:|---:|---:|---:|---:|---:|---:|---:|:---:|\n");
  std::fflush(stdout);
  if (jobs == 1) {
    for (const std::string& file : a.positional) {
      std::fputs(tableRow(file, s).c_str(), stdout);
      std::fflush(stdout);
    }
    return 0;
  }
  // Rows are made by `jobs` threads, each taking the next mesh, and printed in input order as soon as every row
  // before them is there. A mesh that fails ends the table at its row, as in a serial run.
  std::vector<std::string> rows(static_cast<size_t>(files));
  std::vector<std::exception_ptr> errors(static_cast<size_t>(files));
  std::vector<char> done(static_cast<size_t>(files), 0);
  std::mutex mutex;
  std::condition_variable ready;
  std::atomic<int> next{0};
  std::atomic<bool> stop{false};
  auto work = [&] {
    for (int i = next++; i < files && !stop; i = next++) {
      std::string row;
      std::exception_ptr error;
      try {
        row = tableRow(a.positional[size_t(i)], s);
      } catch (...) {
        error = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(mutex);
      rows[size_t(i)] = std::move(row);
      errors[size_t(i)] = error;
      done[size_t(i)] = 1;
      ready.notify_all();
    }
  };
  std::vector<std::thread> threads;
  struct Join {
    std::vector<std::thread>& threads;
    std::atomic<bool>& stop;
    ~Join() {
      stop = true;
      for (std::thread& t : threads) t.join();
    }
  } joinLater{threads, stop};
  for (int k = 0; k < std::min(jobs, files); ++k) threads.emplace_back(work);
  for (int i = 0; i < files; ++i) {
    std::unique_lock<std::mutex> lock(mutex);
    ready.wait(lock, [&] { return done[size_t(i)] != 0; });
    if (errors[size_t(i)]) std::rethrow_exception(errors[size_t(i)]);
    std::fputs(rows[size_t(i)].c_str(), stdout);
    std::fflush(stdout);
  }
  return 0;
}

} // namespace ql
