// The JSON report of one run (`quadlayout solve`): mesh, stages, candidates, solver, layout, timings.
#pragma once
#include <string>

#include "algo/output/motorcycle_export.h"
#include "algo/pipeline/pipeline.h"

namespace ql {

struct ReportInfo {
  std::string file;        // the mesh file as given (or "default")
  double loadMs = 0;       // time to read and check the file
  bool withTimings = true; // false: timings are written as 0 (byte-identical reports)
  double totalMs = 0;      // wall time of the whole run
};

// Builds the report; `solution` may be null (nothing solved: no irregular vertex, or --stages-only).
std::string buildReport(const LayoutPipeline& pipeline, const LayoutSolution* solution, const SolverOptions& options,
                        const ReportInfo& info);

// The report of `solve --layout motorcycle`: mesh and initial as in buildReport, then the motorcycle T-layout
// (patches, trails and how they stopped, nodes, T-junctions, the lower bound, the shape) and its timings.
std::string buildMotorcycleReport(const LayoutPipeline& pipeline, const MotorcycleLayout& layout,
                                  const MotorcycleGraph& graph, const ReportInfo& info, double motorcycleMs);

// Writes the candidate list (id, ports, side, X, Y, energy) as JSON, for --force-in/--force-out.
std::string buildCandidatesJson(const LayoutPipeline& pipeline, int64_t alphaMilli);

} // namespace ql
