#include "algo/output/report.h"

#include <map>

#include "algo/candidates/motorcycle.h"
#include "algo/output/json_writer.h"
#include "algo/output/layout_quality.h"

namespace ql {

namespace {

const char* sideName(StaSide s) { return s == StaSide::Left ? "left" : (s == StaSide::Right ? "right" : "none"); }

void writeShape(JsonWriter& w, const ShapeStats& s) {
  w.beginObject("shape");
  w.value("measured", s.measured);
  w.value("unmeasured", s.unmeasured);
  w.value("angle_deviation_mean", s.angleMean, 3);
  w.value("angle_deviation_worst", s.angleWorst, 3);
  w.value("side_ratio_mean", s.ratioMean, 3);
  w.value("side_ratio_worst", s.ratioWorst, 3);
  w.endObject();
}

void writeMesh(JsonWriter& w, const QuadTopology& t, const std::string& file) {
  w.beginObject("mesh");
  w.value("file", file);
  w.value("vertices", t.numVertices);
  w.value("edges", t.numEdges);
  w.value("faces", t.numFaces);
  w.value("euler", t.euler);
  w.value("genus", t.genus);
  w.value("boundary_loops", t.boundaryLoops);
  w.value("components", t.components);
  w.value("irregular_vertices", int(t.irregularVertices.size()));
  std::map<int, int> hist;
  for (int v : t.irregularVertices) ++hist[t.valence[v]];
  w.beginObject("valence_histogram");
  for (auto& kv : hist) w.value(std::to_string(kv.first), kv.second);
  w.endObject();
  w.value("ports", int(t.ports.size()));
  w.endObject();
}

void writeInitial(JsonWriter& w, const InitialLayout& in) {
  w.beginObject("initial");
  w.value("separatrices", int(in.separatrices.size()));
  w.value("patches", in.numPatches);
  w.value("energy", in.energy);
  w.endObject();
}

} // namespace

std::string buildReport(const LayoutPipeline& pl, const LayoutSolution* sol, const SolverOptions& options,
                        const ReportInfo& info) {
  const QuadTopology& t = pl.topology();
  auto ms = [&](double v) { return info.withTimings ? v : 0.0; };
  JsonWriter w;
  w.beginObject();
  writeMesh(w, t, info.file);
  writeInitial(w, pl.initial());

  const CandidateStats& cs = pl.candidates().stats;
  w.beginObject("candidates");
  w.value("length", toString(pl.lengthMode()));
  w.value("count", cs.count);
  w.value("wid0", cs.wid0);
  w.value("wid_pos", cs.widPositive);
  w.value("sta_left", cs.staLeft);
  w.value("sta_right", cs.staRight);
  w.value("to_boundary", cs.toBoundary);
  w.value("overlap_pairs", int(pl.overlapPairs().size()));
  if (pl.family() != CandidateFamily::Paper) { // absent for the paper's family
    w.value("family", toString(pl.family()));
    w.value("immersed", cs.immersed);
    w.value("dropped_self_overlap", cs.droppedSelfOverlap);
    w.value("budget_stops", cs.budgetStops);
  }
  if (pl.family() == CandidateFamily::Zigzag) {
    w.value("zigzag", cs.zigzag);
    w.value("zigzag_dominated", cs.zigzagDominated);
    w.value("zigzag_self_overlap", cs.zigzagSelfOverlap);
    w.value("zigzag_budget_stops", cs.zigzagBudgetStops);
  }
  w.endObject();

  if (sol) {
    const SolverResult& r = sol->solver;
    w.beginObject("solver");
    w.value("method", toString(options.method));
    if (options.method == SolverMethod::BranchAndBound) w.value("batch_nodes", options.batchNodes);
    w.milli("alpha", sol->alphaMilli);
    w.value("relaxations", r.relaxations);
    w.value("nodes", r.nodes);
    w.value("validity_checks", r.validityChecks);
    w.value("M", r.M);
    w.value("incumbent_improvements", r.improvements);
    w.value("optimal", r.status == SolverStatus::Optimal);
    w.milli("gap", r.gap);
    w.value("ties", int(r.ties.size()));
    w.value("status", toString(r.status));
    w.value("cuts", int(r.cutPool.size()));
    if (!r.failure.empty()) w.value("failure", r.failure);
    w.endObject();
    const LayoutCheck* best = sol->best();
    w.beginObject("layout");
    w.value("patches", best ? int(best->patches.size()) : 0);
    w.value("separatrices", int(r.best.size()));
    w.value("crossings", best ? best->numCrossings() : 0);
    w.milli("energy", r.energy);
    w.value("valid", best ? best->valid : false);
    w.value("lower_bound", layoutLowerBound(t));
    w.value("motorcycle_patches", traceMotorcycles(t).numPatches());
    writeShape(w, best ? layoutShape(*best) : ShapeStats());
    if (pl.family() != CandidateFamily::Paper) // absent for the paper's family
      w.value("immersed_separatrices", countImmersed(pl.candidates(), r.best));
    if (pl.family() == CandidateFamily::Zigzag)
      w.value("zigzag_separatrices", countZigzag(pl.candidates(), r.best));
    w.endObject();
  } else if (t.irregularVertices.empty()) {
    w.value("status", "nothing to lay out: the mesh has no irregular vertex");
  } else {
    w.value("status", "stages only: not solved");
  }

  w.beginObject("timings_ms");
  w.value("load", ms(info.loadMs), 3);
  w.value("topology", ms(pl.timings().topology), 3);
  w.value("initial", ms(pl.timings().initial), 3);
  w.value("sta", ms(pl.timings().sta), 3);
  w.value("overlaps", ms(pl.timings().overlaps), 3);
  if (sol) {
    w.value("solve", ms(sol->solveMs), 3);
    w.value("validate", ms(sol->validateMs), 3);
  }
  w.value("total", ms(info.totalMs), 3);
  w.endObject();
  w.endObject();
  return w.str();
}

std::string buildMotorcycleReport(const LayoutPipeline& pl, const MotorcycleLayout& mc, const MotorcycleGraph& graph,
                                  const ReportInfo& info, double motorcycleMs) {
  const QuadTopology& t = pl.topology();
  auto ms = [&](double v) { return info.withTimings ? v : 0.0; };
  JsonWriter w;
  w.beginObject();
  writeMesh(w, t, info.file);
  writeInitial(w, pl.initial());
  int stops[kMotorcycleStops] = {};
  for (const MotorcycleTrail& tr : mc.trails) ++stops[int(tr.stop)];
  w.beginObject("layout");
  w.value("kind", "motorcycle");
  w.value("patches", mc.numPatches());
  w.value("quad_patches", mc.numQuadPatches());
  w.value("trails", int(mc.trails.size()));
  w.value("steps", mc.steps);
  w.beginObject("stops");
  for (int k = 0; k < kMotorcycleStops; ++k) w.value(toString(MotorcycleStop(k)), stops[k]);
  w.endObject();
  w.value("nodes", int(graph.nodes.vertices.size()));
  w.value("arcs", int(graph.arcs.size()));
  w.value("t_junctions", graph.tJunctions);
  w.value("lower_bound", layoutLowerBound(t));
  writeShape(w, motorcycleShape(pl.mesh(), t, mc));
  w.endObject();
  w.beginObject("timings_ms");
  w.value("load", ms(info.loadMs), 3);
  w.value("topology", ms(pl.timings().topology), 3);
  w.value("initial", ms(pl.timings().initial), 3);
  w.value("motorcycle", ms(motorcycleMs), 3);
  w.value("total", ms(info.totalMs), 3);
  w.endObject();
  w.endObject();
  return w.str();
}

std::string buildCandidatesJson(const LayoutPipeline& pl, int64_t alphaMilli) {
  JsonWriter w;
  w.beginObject();
  w.milli("alpha", alphaMilli);
  w.beginArray("candidates");
  for (const Candidate& c : pl.candidates().candidates) {
    std::string line = "{\"id\": " + std::to_string(c.id) + ", \"port0\": " + std::to_string(c.port0) +
                       ", \"port1\": " + std::to_string(c.port1) + ", \"vertex0\": " + std::to_string(c.vertex0) +
                       ", \"vertex1\": " + std::to_string(c.vertex1) + ", \"side\": \"" + sideName(c.side) +
                       "\", \"X\": " + std::to_string(c.X) + ", \"Y\": " + std::to_string(c.Y) +
                       ", \"energy\": " + JsonWriter::milliText(candidateEnergy(c, alphaMilli)) +
                       (c.immersed ? ", \"immersed\": true" : "") + // --candidates extended or zigzag only
                       (c.zigzag ? ", \"zigzag\": true}" : "}");     // --candidates zigzag only
    w.raw("", line);
  }
  w.endArray();
  w.endObject();
  return w.str();
}

} // namespace ql
