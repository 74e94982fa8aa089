#include "algo/pipeline/pipeline.h"
#include "algo/pipeline/warm_start.h"

#include <algorithm>
#include <cctype>
#include <chrono>

#include "algo/arrangement/arrangement_overlaps.h"
#include "algo/arrangement/defect_components.h"
#include "algo/candidates/candidate_lengths.h"
#include "algo/core/error.h"
#include "algo/solve/solve_by_components.h"

namespace ql {

namespace {

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

} // namespace

LayoutPipeline::LayoutPipeline(std::shared_ptr<const Mesh> mesh, const CandidateOptions& options)
    : mesh_(std::move(mesh)), lengthMode_(options.length), family_(options.family) {
  QL_ASSERT(mesh_ != nullptr, "pipeline without a mesh");
  auto t0 = std::chrono::steady_clock::now();
  topo_ = buildQuadTopology(*mesh_);
  timings_.topology = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  initial_ = traceInitialSeparatrices(topo_);
  timings_.initial = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  candidates_ = findCandidates(topo_, options);
  if (options.length == LengthMode::Geometric) measureGeometricLengths(*mesh_, topo_, candidates_);
  timings_.sta = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  overlaps_ = findOverlapPairs(topo_, candidates_, options.threads);
  timings_.overlaps = msSince(t0);
  // The Y = 0 candidates are exactly the initial separatrices.
  for (const Candidate& c : candidates_.candidates)
    if (c.Y == 0) initialSelection_.push_back(c.id);
  QL_ASSERT(initialSelection_.size() == initial_.separatrices.size(),
            "the Y = 0 candidates (" + std::to_string(initialSelection_.size()) + ") are not the " +
                std::to_string(initial_.separatrices.size()) + " initial separatrices");
  boundaryPorts_ = ql::boundaryPorts(candidates_, int(topo_.ports.size()));
  // On a closed mesh the base complex is always a quad layout (ALGORITHM.md 3). On an open one it need not be (an
  // annulus without corners is one patch), so it is checked once.
  initialValidByComponent_.assign(topo_.components, 1);
  if (topo_.boundaryLoops > 0) {
    const ArrangementOptions fast{false, false, topo_.components > 1};
    const LayoutCheck check = checkLayout(*mesh_, topo_, candidates_, initialSelection_, fast);
    initialValid_ = check.valid;
    if (topo_.components > 1) initialValidByComponent_ = validComponents(check, topo_, candidates_);
  }
}

LayoutProblem LayoutPipeline::problem(int64_t alphaMilli) const {
  return layoutProblem(candidates_, int(topo_.ports.size()), boundaryPorts_, alphaMilli);
}

namespace {

// The families beyond the paper's: how many times the neighbourhood search starts again with four times the nodes
// per neighbourhood instead of ending, unless the caller says (SolverOptions::searchEscalations;
// docs/extended_candidates.md).
constexpr int kSearchEscalations = 1;

// The solver's selections with the boundary gadget's edges dropped (open meshes).
void dropGadgetEdges(const BoundaryPorts& bp, SolverResult& r) {
  if (!bp.active()) return;
  r.best = candidatesOf(bp, r.best);
  for (auto& t : r.ties)
    t = candidatesOf(bp, t);
  for (SolverStep& s : r.steps)
    s.selection = candidatesOf(bp, s.selection);
}

} // namespace

SolverResult LayoutPipeline::solveWhole(const LayoutProblem& problem, const SolverOptions& optionsIn,
                                        int component) const {
  SolvePlan plan = solvePlan(optionsIn);
  SolverOptions& options = plan.options;
  const int numCandidates = int(candidates_.candidates.size());
  if (boundaryPorts_.active()) {
    // Fixings and the incumbent name candidates; the solver sees the matchings of the extended graph.
    for (const auto* ids : {&options.forceIn, &options.forceOut})
      for (int id : *ids)
        if (id < 0 || id >= numCandidates)
          throw InputError("fixing names candidate " + std::to_string(id) + ", which does not exist (the mesh has " +
                           std::to_string(numCandidates) + " candidates)");
    if (!options.incumbent.empty()) {
      std::vector<int> full = completeSelection(boundaryPorts_, candidates_, options.incumbent);
      if (full.empty()) throw InputError("incumbent: its candidates do not cover every port exactly once");
      options.incumbent = std::move(full);
    }
  }
  const ArrangementOptions fast{false, false, true};
  SelectionOracle oracle = [&](const std::vector<int>& matching) {
    LayoutCheck check = boundaryPorts_.active()
                            ? checkLayout(*mesh_, topo_, candidates_, candidatesOf(boundaryPorts_, matching), fast)
                            : checkLayout(*mesh_, topo_, candidates_, matching, fast);
    SelectionCheck out;
    out.valid = check.valid;
    if (component < 0 || check.valid) {
      for (const LayoutDefect& d : check.defects) out.cuts.push_back(d.cut);
      return out;
    }
    // Only this component is searched: the others' defects are not its concern. The held parts never overlap
    // (heldSelection), so an overlap is this component's; were it another's, nothing here would have been traced
    // and the selection stays invalid (a plain no-good).
    out.valid = !check.defects.empty();
    for (const LayoutDefect& d : check.defects) {
      const bool mine = defectComponent(check, topo_, candidates_, d) == component;
      if (mine) out.cuts.push_back(d.cut);
      if (mine || d.kind == LayoutDefect::Overlap) out.valid = false;
    }
    return out;
  };
  SolverResult r = solveWarmStarted(problem, oracle, options, plan.early);
  dropGadgetEdges(boundaryPorts_, r);
  return r;
}

SolvePlan LayoutPipeline::solvePlan(const SolverOptions& options) const {
  SolvePlan plan;
  plan.options = options;
  const bool given = options.searchEscalations >= 0;
  const int byFamily = family_ == CandidateFamily::Paper ? 0 : kSearchEscalations;
  const int escalations = given ? options.searchEscalations : byFamily;
  plan.options.searchEscalations = escalations;
  // --candidates zigzag: a first phase with the paper's candidates and, beside it, one with the extended family's;
  // then the whole family from the cheaper of their layouts (warm_start.h).
  if (family_ == CandidateFamily::Zigzag && options.method == SolverMethod::BranchAndBound) {
    WarmPhase first;
    first.held.resize(2);
    // The paper's problem is solved as --candidates paper solves it.
    first.searchEscalations = {given ? escalations : 0, escalations};
    for (const Candidate& c : candidates_.candidates) {
      if (c.zigzag || c.immersed) first.held[0].push_back(c.id);
      if (c.zigzag) first.held[1].push_back(c.id);
    }
    plan.early.push_back(std::move(first));
  }
  return plan;
}

void LayoutPipeline::heldSelection(const LayoutProblem& whole, const std::vector<int>& incumbent,
                                   std::vector<int>& held, std::vector<char>& valid) const {
  if (!isPerfect(whole, completeSelection(boundaryPorts_, candidates_, incumbent)))
    throw InputError("incumbent: its candidates do not cover every port exactly once");
  // The incumbent's part of each component is held while another is searched, but never one that overlaps
  // itself: an arrangement with an overlap traces nothing, so no other component could be judged. Such a part is
  // replaced by the base complex's.
  const ArrangementOptions defectsOnly{false, false, true};
  held = incumbent;
  LayoutCheck check = checkLayout(*mesh_, topo_, candidates_, held, defectsOnly);
  std::vector<char> overlapping(topo_.components, 0);
  for (const LayoutDefect& d : check.defects)
    if (d.kind == LayoutDefect::Overlap) overlapping[defectComponent(check, topo_, candidates_, d)] = 1;
  if (std::find(overlapping.begin(), overlapping.end(), 1) != overlapping.end()) {
    auto componentOf = [&](int id) { return topo_.vertexComponent(candidates_.candidates[id].vertex0); };
    held.clear();
    for (int id : incumbent)
      if (!overlapping[componentOf(id)]) held.push_back(id);
    for (int id : initialSelection_)
      if (overlapping[componentOf(id)]) held.push_back(id);
    std::sort(held.begin(), held.end());
    check = checkLayout(*mesh_, topo_, candidates_, held, defectsOnly);
  }
  valid = validComponents(check, topo_, candidates_);
}

int LayoutPipeline::componentWithoutPorts() const {
  if (topo_.components < 2) return -1;
  std::vector<char> hasPort(topo_.components, 0), open(topo_.components, 0);
  for (int h : topo_.ports) hasPort[topo_.vertexComponent(topo_.from(h))] = 1;
  for (int h : topo_.boundaryHalfedges) open[topo_.faceComponent[topo_.face[h ^ 1]]] = 1;
  for (int k = 0; k < topo_.components; ++k)
    if (!hasPort[k] && !open[k]) return k;
  return -1;
}

LayoutSolution LayoutPipeline::solve(int64_t alphaMilli, const SolverOptions& optionsIn) const {
  LayoutSolution sol;
  sol.alphaMilli = alphaMilli;
  SolverOptions options = optionsIn;
  // Overlap pairs as cuts (7.1, cut 1); findOverlapPairs leaves out the pairs that share a port, which the
  // matching itself keeps apart.
  for (const auto& pr : overlaps_) options.initialCuts.push_back(SelectionCut{{pr.first, pr.second}, {}});
  const bool userIncumbent = !options.incumbent.empty();
  if (!userIncumbent) {
    // The base complex is a valid incumbent unless the user's fixings exclude it.
    bool usable = true;
    std::vector<char> inInitial(candidates_.candidates.size(), 0);
    for (int id : initialSelection_) inInitial[id] = 1;
    for (int id : options.forceOut)
      if (id >= 0 && id < int(inInitial.size()) && inInitial[id]) usable = false;
    for (int id : options.forceIn)
      if (id >= 0 && id < int(inInitial.size()) && !inInitial[id]) usable = false;
    if (usable && initialValid_) options.incumbent = initialSelection_;
  }
  auto t0 = std::chrono::steady_clock::now();
  const int bare = componentWithoutPorts();
  if (bare >= 0) {
    // A closed component without an irregular vertex is a torus of regular quads: one patch, never a disk.
    sol.solver.status = SolverStatus::Infeasible;
    sol.solver.failure = "component " + std::to_string(bare + 1) + " of " + std::to_string(topo_.components) +
                         " (face " + std::to_string(topo_.componentFirstFace[bare]) +
                         ") has no irregular vertex: it stays one patch that is not a disk, so the mesh has no quad "
                         "layout";
  } else if (topo_.components > 1) {
    // One component at a time, the others held (solve_by_components.h).
    // The ids are checked here: the components' solves see only their own share of them.
    const int numCandidates = int(candidates_.candidates.size());
    for (const auto* ids : {&options.forceIn, &options.forceOut, &options.incumbent})
      for (int id : *ids)
        if (id < 0 || id >= numCandidates)
          throw InputError(std::string(ids == &options.incumbent ? "incumbent" : "fixing") + " names candidate " +
                           std::to_string(id) + ", which does not exist (the mesh has " +
                           std::to_string(numCandidates) + " candidates)");
    ComponentBlocks blocks;
    blocks.count = topo_.components;
    blocks.firstFace = topo_.componentFirstFace;
    blocks.background = initialSelection_;
    blocks.backgroundValid = initialValidByComponent_;
    const LayoutProblem whole = problem(alphaMilli);
    if (userIncumbent) heldSelection(whole, options.incumbent, blocks.background, blocks.backgroundValid);
    for (const Candidate& c : candidates_.candidates) {
      blocks.ofCandidate.push_back(topo_.vertexComponent(c.vertex0));
      blocks.weight.push_back(whole.candidates[c.id].weight);
    }
    sol.solver = solveByComponents(blocks, options, [&](const SolverOptions& o, int component) {
      return solveWhole(whole, o, component);
    });
  } else {
    sol.solver = solveWhole(problem(alphaMilli), options);
  }
  sol.solveMs = msSince(t0);
  t0 = std::chrono::steady_clock::now();
  for (const auto& sel : sol.solver.ties) sol.ties.push_back(arrangement(sel, true));
  if (sol.ties.empty() && !sol.solver.best.empty()) sol.ties.push_back(arrangement(sol.solver.best, true));
  sol.validateMs = msSince(t0);
  return sol;
}

LayoutCheck LayoutPipeline::arrangement(const std::vector<int>& selection, bool withLabels, bool withPieces) const {
  ArrangementOptions o;
  o.computePieces = withPieces;
  o.computeGeometry = true;
  o.computeLabels = withLabels;
  o.collectDefects = true;
  return checkLayout(*mesh_, topo_, candidates_, selection, o);
}

} // namespace ql
