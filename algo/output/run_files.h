// Writing the files of `quadlayout solve --out DIR` (also used by the viewer's export).
#pragma once
#include <string>

#include "algo/output/motorcycle_export.h"
#include "algo/pipeline/pipeline.h"

namespace ql {

// Writes report.json (the given text), candidates.json, initial_separatrices.obj and, with a solution,
// base_complex.obj, patches.txt, separatrices.obj, layout.json, bip.lp and tie_K/ (K = 1.. number of ties; tie_1 is the
// optimum). Everything is computed before the first file is written; each file is written atomically.
void writeRunFiles(const std::string& dir, const LayoutPipeline& pipeline, const LayoutSolution* solution,
                   const SolverOptions& options, const std::string& reportJson);

// The files of `solve --layout motorcycle --out DIR`: report.json (the given text), initial_separatrices.obj, and
// the motorcycle T-layout's base_complex.obj, patches.txt, separatrices.obj (its trails) and layout.json.
void writeMotorcycleRunFiles(const std::string& dir, const LayoutPipeline& pipeline, const MotorcycleLayout& layout,
                             const MotorcycleGraph& graph, const std::string& reportJson);

} // namespace ql
