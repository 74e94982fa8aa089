// The whole method as one stateful object: built once per mesh (topology, initial separatrices, candidates),
// then solve(alpha) redoes only the optimisation. Every stage's result stays readable (for the viewer).
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "algo/arrangement/arrangement.h"
#include "algo/candidates/candidates.h"
#include "algo/candidates/separatrices.h"
#include "algo/mesh/mesh.h"
#include "algo/mesh/quad_topology.h"
#include "algo/pipeline/warm_start.h"
#include "algo/solve/boundary_gadget.h"
#include "algo/solve/solver.h"

namespace ql {

// What the command line and the viewer ask of the method: how the candidates are found and measured (fixed when a
// pipeline is built) and the weight alpha of the energy En = L_ext + alpha L_wid (given to each solve).
struct LayoutRequest {
  CandidateOptions candidates; // largest L_wid swept, length mode, candidate family
  int64_t alphaMilli = 1000;   // alpha in thousandths (>= 1000)
};

struct StageTimings {
  double topology = 0, initial = 0, sta = 0, overlaps = 0; // ms, measured by the constructor
};

// How LayoutPipeline::solve runs the solver on the whole mesh.
struct SolvePlan {
  SolverOptions options;        // the caller's, with SolverOptions::searchEscalations resolved (never -1)
  std::vector<WarmPhase> early; // the phases before the whole problem (solveWarmStarted); empty: one plain solve
};

// Result of one solve: the solver's answer and the arrangement of the best layout and of each tie.
struct LayoutSolution {
  int64_t alphaMilli = 1000;
  SolverResult solver;
  std::vector<LayoutCheck> ties;  // ties[k] is the arrangement of solver.ties[k]; ties[0] is the best layout
  double solveMs = 0, validateMs = 0;
  const LayoutCheck* best() const { return ties.empty() ? nullptr : &ties[0]; }
};

class LayoutPipeline {
public:
  // Runs topology, initial separatrices, the STA sweep and the overlap pairs. Throws InputError on bad options.
  LayoutPipeline(std::shared_ptr<const Mesh> mesh, const CandidateOptions& options = {});

  const Mesh& mesh() const { return *mesh_; }
  std::shared_ptr<const Mesh> meshPtr() const { return mesh_; }
  const QuadTopology& topology() const { return topo_; }
  const InitialLayout& initial() const { return initial_; }
  const CandidateSet& candidates() const { return candidates_; }
  const std::vector<std::pair<int, int>>& overlapPairs() const { return overlaps_; }
  const StageTimings& timings() const { return timings_; }
  // How the candidates' lengths were measured (CandidateOptions::length).
  LengthMode lengthMode() const { return lengthMode_; }
  // Which candidate family was swept (CandidateOptions::family).
  CandidateFamily family() const { return family_; }
  // The candidate ids of the initial separatrices (the base complex selection, a valid incumbent).
  const std::vector<int>& initialSelection() const { return initialSelection_; }
  // Whether the base complex is a quad layout: always on a closed mesh; on an open mesh not when, e.g., a boundary
  // loop has no corner.
  bool initialIsLayout() const { return initialValid_; }

  // The integer program for a given alpha (weights = energies in thousandths). On an open mesh whose candidates
  // reach the boundary its nodes and edges include the boundary gadget (boundary_gadget.h) after the ports and
  // candidates.
  LayoutProblem problem(int64_t alphaMilli) const;
  const BoundaryPorts& boundaryPorts() const { return boundaryPorts_; }
  // Solves for alpha (thousandths) with the given options (incumbent and overlap cuts are added here). A mesh of
  // several components is solved one component at a time (solve_by_components.h).
  // Const and thread-compatible: several solves may run on one pipeline from different threads.
  LayoutSolution solve(int64_t alphaMilli, const SolverOptions& options) const;
  // How solve() runs the solver with these options (docs/extended_candidates.md, "The solve in two phases"):
  // - SolverOptions::searchEscalations, when -1, becomes 1 for the extended and zig-zag families and 0 for the
  //   paper's; any other value is kept and used by every problem;
  // - the zig-zag family with the branch-and-bound has one phase before the whole problem, of two alternatives:
  //   the paper's problem (the immersed and zig-zag candidates held), with 0 escalations unless the caller gave a
  //   value, and the extended family's problem (the zig-zag candidates held).
  SolvePlan solvePlan(const SolverOptions& options) const;
  // Full arrangement (geometry and labels) of any selection, e.g. a solver step for display; with `withPieces` also
  // the pieces of the cut faces (LayoutCheck::pieces).
  LayoutCheck arrangement(const std::vector<int>& selection, bool withLabels = true, bool withPieces = false) const;

private:
  // One solve of the whole mesh (`problem` is problem(alpha)); the result names candidates only (the gadget's edges dropped). With component >= 0
  // the oracle judges that component only (the others are held by the fixings; their defects are ignored).
  SolverResult solveWhole(const LayoutProblem& problem, const SolverOptions& options, int component = -1) const;
  // What a several-component solve holds from a user's incumbent (which must cover every port once): its parts,
  // except those that overlap themselves, which become the base complex's; and which parts are quad layouts.
  void heldSelection(const LayoutProblem& whole, const std::vector<int>& incumbent, std::vector<int>& held,
                     std::vector<char>& valid) const;
  // A closed component without ports (a torus of regular quads, which has no quad layout), or -1.
  int componentWithoutPorts() const;

  std::shared_ptr<const Mesh> mesh_;
  LengthMode lengthMode_ = LengthMode::Edges;
  CandidateFamily family_ = CandidateFamily::Paper;
  QuadTopology topo_;
  InitialLayout initial_;
  CandidateSet candidates_;
  std::vector<std::pair<int, int>> overlaps_;
  std::vector<int> initialSelection_;
  BoundaryPorts boundaryPorts_;
  bool initialValid_ = true;
  std::vector<char> initialValidByComponent_; // per component: the base complex is a quad layout there
  StageTimings timings_;
};

} // namespace ql
