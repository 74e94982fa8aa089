#include "algo/output/report.h"

#include <map>

#include "algo/output/json_writer.h"

namespace ql {

namespace {

const char* sideName(StaSide s) { return s == StaSide::Left ? "left" : (s == StaSide::Right ? "right" : "none"); }

} // namespace

std::string buildReport(const LayoutPipeline& pl, const LayoutSolution* sol, const SolverOptions& options,
                        const ReportInfo& info) {
  const QuadTopology& t = pl.topology();
  auto ms = [&](double v) { return info.withTimings ? v : 0.0; };
  JsonWriter w;
  w.beginObject();
  w.beginObject("mesh");
  w.value("file", info.file);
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

  const InitialLayout& in = pl.initial();
  w.beginObject("initial");
  w.value("separatrices", int(in.separatrices.size()));
  w.value("patches", in.numPatches);
  w.value("energy", in.energy);
  w.endObject();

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
  w.endObject();

  if (sol) {
    const SolverResult& r = sol->solver;
    w.beginObject("solver");
    w.value("method", toString(options.method));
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
                       ", \"energy\": " + JsonWriter::milliText(candidateEnergy(c, alphaMilli)) + "}";
    w.raw("", line);
  }
  w.endArray();
  w.endObject();
  return w.str();
}

} // namespace ql
