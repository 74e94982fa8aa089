// The paper's reference loop: solve the binary program with GLPK, check the selection, add the no-good cut of
// Eqn. 4 (and, with useDefectCuts, the initial and the oracle's cuts), solve again (ALGORITHM.md 7).
#include <glpk.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "algo/core/error.h"
#include "algo/solve/matching.h"
#include "algo/solve/solver.h"
#include "algo/solve/solver_internal.h"

namespace ql {
namespace detail {
namespace {

// Owns a GLPK problem with GLPK's terminal output off. GLPK keeps one environment per thread; the project uses
// GLPK only here, so the environment is freed with the problem (no leak per worker thread).
class GlpkProblem {
public:
  GlpkProblem() {
    glp_term_out(GLP_OFF);
    lp_ = glp_create_prob();
  }
  ~GlpkProblem() {
    glp_delete_prob(lp_);
    glp_free_env();
  }
  GlpkProblem(const GlpkProblem&) = delete;
  GlpkProblem& operator=(const GlpkProblem&) = delete;
  glp_prob* get() const { return lp_; }

private:
  glp_prob* lp_ = nullptr;
};

// Adds the row sum_{S} x - sum_{C} x <= |S| - 1.
void addCutRow(glp_prob* lp, const SelectionCut& cut) {
  const int row = glp_add_rows(lp, 1);
  std::vector<int> ind(1);
  std::vector<double> val(1);
  for (int s : cut.S) {
    ind.push_back(s + 1);
    val.push_back(1.0);
  }
  for (int c : cut.C) {
    ind.push_back(c + 1);
    val.push_back(-1.0);
  }
  glp_set_mat_row(lp, row, int(ind.size()) - 1, ind.data(), val.data());
  glp_set_row_bnds(lp, row, GLP_UP, 0.0, double(cut.S.size()) - 1.0);
}

struct CallbackInfo {
  const SolveControl* control;
};

// Stops GLPK's search when the solve is cancelled or out of time.
void glpkCallback(glp_tree* tree, void* info) {
  const auto* ci = static_cast<const CallbackInfo*>(info);
  if (ci->control->cancelled() || ci->control->timeUp()) glp_ios_terminate(tree);
}

enum class BipOutcome { Solved, Infeasible, Cancelled, TimeUp, NodeLimit };

} // namespace

SolverResult solveGlpkNoGood(const LayoutProblem& problem, const SelectionOracle& oracle,
                             const SolverOptions& options) {
  SolverResult result;
  SolveControl control(options);
  const int n = int(problem.candidates.size());
  CutPool pool(n);
  pool.addAll(options.initialCuts.list());

  std::vector<char> fix(n, 0); // 1 in, 2 out
  for (int id : options.forceIn) fix[id] = 1;
  for (int id : options.forceOut) {
    if (fix[id] == 1) {
      result.status = SolverStatus::Infeasible;
      result.failure = "candidate " + std::to_string(id) + " is in both forceIn and forceOut";
      result.cutPool = pool.cuts();
      return result;
    }
    fix[id] = 2;
  }

  bool haveIncumbent = false;
  std::vector<int> incumbent;
  int64_t incumbentEnergy = 0;
  if (!options.incumbent.empty() && respectsFixings(options.incumbent, options)) {
    haveIncumbent = true;
    incumbent = options.incumbent;
    std::sort(incumbent.begin(), incumbent.end());
    incumbentEnergy = selectionEnergy(problem, incumbent);
  }

  // The matching relaxation at the root: the same infeasibility message as the branch-and-bound, and a first
  // lower bound for the gap.
  int64_t lowerBound = 0;
  {
    std::vector<char> allowed(n, 1);
    std::vector<int> forced;
    for (int id = 0; id < n; ++id) {
      if (fix[id] == 2) allowed[id] = 0;
      if (fix[id] == 1) forced.push_back(id);
    }
    MatchingResult root = minWeightPerfectMatching(problem.numPorts, problem.candidates, &allowed, &forced);
    ++result.relaxations;
    if (!root.feasible) {
      result.status = SolverStatus::Infeasible;
      result.failure = "no perfect matching of the " + std::to_string(problem.numPorts) + " ports by the " +
                       std::to_string(n) + " candidates with " + fixingsText(options);
      result.cutPool = pool.cuts();
      return result;
    }
    lowerBound = root.weight;
  }

  // Eqn. 5: one binary column per candidate, one row per port.
  GlpkProblem owner;
  glp_prob* lp = owner.get();
  glp_set_obj_dir(lp, GLP_MIN);
  if (n > 0) glp_add_cols(lp, n);
  for (int id = 0; id < n; ++id) {
    glp_set_col_kind(lp, id + 1, GLP_BV);
    glp_set_obj_coef(lp, id + 1, double(problem.candidates[id].weight));
    if (fix[id] == 1) glp_set_col_bnds(lp, id + 1, GLP_FX, 1.0, 1.0);
    if (fix[id] == 2) glp_set_col_bnds(lp, id + 1, GLP_FX, 0.0, 0.0);
  }
  {
    std::vector<std::vector<int>> ofPort(problem.numPorts);
    for (int id = 0; id < n; ++id) {
      ofPort[problem.candidates[id].a].push_back(id + 1);
      ofPort[problem.candidates[id].b].push_back(id + 1);
    }
    if (problem.numPorts > 0) glp_add_rows(lp, problem.numPorts);
    for (int p = 0; p < problem.numPorts; ++p) {
      std::vector<int> ind(1);
      ind.insert(ind.end(), ofPort[p].begin(), ofPort[p].end());
      std::vector<double> val(ind.size(), 1.0);
      glp_set_mat_row(lp, p + 1, int(ind.size()) - 1, ind.data(), val.data());
      glp_set_row_bnds(lp, p + 1, GLP_FX, 1.0, 1.0);
    }
  }
  if (options.useDefectCuts)
    for (const SelectionCut& cut : pool.cuts()) addCutRow(lp, cut);

  CallbackInfo info{&control};
  auto solveBip = [&](std::vector<int>& selection) -> BipOutcome {
    glp_iocp parm;
    glp_init_iocp(&parm);
    parm.presolve = GLP_ON;
    parm.msg_lev = GLP_MSG_OFF;
    parm.cb_func = glpkCallback;
    parm.cb_info = &info;
    double ms = control.remainingMs();
    parm.tm_lim = ms >= double(INT_MAX) ? INT_MAX : std::max(1, int(ms));
    const int rc = glp_intopt(lp, &parm);
    ++result.relaxations;
    ++result.nodes;
    if (rc == GLP_ENOPFS || rc == GLP_ENOFEAS) return BipOutcome::Infeasible;
    if (rc == GLP_ESTOP) return control.cancelled() ? BipOutcome::Cancelled : BipOutcome::TimeUp;
    if (rc == GLP_ETMLIM) return BipOutcome::TimeUp;
    QL_ASSERT(rc == 0, "glp_intopt failed with code " + std::to_string(rc));
    const int status = glp_mip_status(lp);
    if (status == GLP_NOFEAS) return BipOutcome::Infeasible;
    QL_ASSERT(status == GLP_OPT, "glp_intopt ended with MIP status " + std::to_string(status));
    selection.clear();
    for (int id = 0; id < n; ++id)
      if (glp_mip_col_val(lp, id + 1) > 0.5) selection.push_back(id);
    QL_ASSERT(isPerfect(problem, selection), "GLPK's solution is not a perfect matching");
    QL_ASSERT(std::llround(glp_mip_obj_val(lp)) == selectionEnergy(problem, selection),
              "GLPK's objective differs from the selection's energy");
    return BipOutcome::Solved;
  };

  bool optimal = false;
  int64_t optimum = 0;
  BipOutcome stop = BipOutcome::Solved;
  std::vector<int> selection;
  auto report = [&](bool force) {
    SolverProgress p;
    p.nodes = result.nodes;
    p.leastOpenBound = optimal ? optimum : lowerBound;
    p.hasIncumbent = optimal || haveIncumbent;
    p.incumbent = optimal ? optimum : incumbentEnergy;
    control.progress(p, force);
  };
  report(true);
  while (true) {
    if (control.cancelled()) {
      stop = BipOutcome::Cancelled;
      break;
    }
    if (control.timeUp()) {
      stop = BipOutcome::TimeUp;
      break;
    }
    if (options.nodeLimit >= 0 && result.nodes >= options.nodeLimit) {
      stop = BipOutcome::NodeLimit;
      break;
    }
    BipOutcome outcome = solveBip(selection);
    if (outcome == BipOutcome::Infeasible) break;
    if (outcome != BipOutcome::Solved) {
      stop = outcome;
      break;
    }
    const int64_t energy = selectionEnergy(problem, selection);
    lowerBound = energy;
    if (optimal && energy > optimum) break;
    if (!optimal && haveIncumbent && energy > incumbentEnergy) break; // the incumbent is optimal

    {
      SolverStep step;
      step.bound = energy;
      if (options.recordSteps) step.selection = selection;
      SelectionCheck check = oracle(selection);
      ++result.validityChecks;
      if (!optimal) ++result.M;
      step.valid = check.valid;
      step.cuts = check.cuts;
      recordStep(options, result, std::move(step));
      if (check.valid) {
        if (!optimal) {
          optimal = true;
          optimum = energy;
        }
        result.ties.push_back(selection);
        if (int(result.ties.size()) >= options.maxTies) break;
      } else if (options.useDefectCuts) {
        for (const SelectionCut& cut : check.cuts) {
          for (int id : cut.S) QL_ASSERT(id >= 0 && id < n, "oracle cut names candidate " + std::to_string(id));
          for (int id : cut.C) QL_ASSERT(id >= 0 && id < n, "oracle cut names candidate " + std::to_string(id));
          int k = pool.add(cut);
          if (k >= 0) addCutRow(lp, pool.cuts()[k]);
        }
      } else {
        for (const SelectionCut& cut : check.cuts) pool.add(cut);
      }
      // Eqn. 4: exclude exactly this selection.
      SelectionCut nogood;
      nogood.S = selection;
      addCutRow(lp, nogood);
    }
    report(false);
  }

  result.cutPool = pool.cuts();
  SolveEnd end;
  end.optimal = optimal;
  end.optimum = optimum;
  end.stopped = stop != BipOutcome::Solved;
  end.cancelled = stop == BipOutcome::Cancelled;
  end.stopWhy = end.cancelled                    ? "cancelled"
                : stop == BipOutcome::NodeLimit ? "limit of " + std::to_string(options.nodeLimit) + " BIP solves reached"
                                                : "time limit of " + secondsText(options.timeLimitSeconds) + " s reached";
  end.searched = std::to_string(result.nodes) + " BIP solves";
  end.boundName = "lower bound";
  end.bound = lowerBound;
  end.incumbent = haveIncumbent ? &incumbent : nullptr;
  end.incumbentEnergy = incumbentEnergy;
  finishResult(options, end, result);
  report(true);
  return result;
}

} // namespace detail
} // namespace ql
