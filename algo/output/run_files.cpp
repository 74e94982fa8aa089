#include "algo/output/run_files.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "algo/core/error.h"
#include "algo/output/layout_writers.h"
#include "algo/output/motorcycle_export.h"
#include "algo/output/report.h"
#include "util/file_util.h"

namespace ql {

namespace {

template <class Writer> std::string toText(Writer&& w) {
  std::ostringstream out;
  w(out);
  return out.str();
}

std::string initialSeparatricesObj(const LayoutPipeline& pl) {
  std::vector<std::vector<OpenMesh::Vec3d>> lines;
  const Mesh& m = pl.mesh();
  const QuadTopology& t = pl.topology();
  for (const InitialSeparatrix& s : pl.initial().separatrices) {
    std::vector<OpenMesh::Vec3d> l;
    l.push_back(m.point(Mesh::VertexHandle(t.from(s.halfedges.front()))));
    for (int h : s.halfedges) l.push_back(m.point(Mesh::VertexHandle(t.to[h])));
    lines.push_back(std::move(l));
  }
  return toText([&](std::ostream& o) {
    writePolylinesObj(o, lines, "quadlayout initial separatrices: one l line per separatrix");
  });
}

// Writes every file of `files` (relative path -> content) under dir, each atomically.
void writeFiles(const std::string& dir, const std::map<std::string, std::string>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError(dir + ": cannot create the output folder (" + ec.message() + ")");
  for (const auto& kv : files) {
    fs::path p = fs::path(dir) / kv.first;
    if (p.has_parent_path()) {
      fs::create_directories(p.parent_path(), ec);
      if (ec) throw InputError(p.parent_path().string() + ": cannot create folder (" + ec.message() + ")");
    }
    writeFileAtomically(p.string(), kv.second);
  }
}

} // namespace

void writeRunFiles(const std::string& dir, const LayoutPipeline& pl, const LayoutSolution* sol,
                   const SolverOptions& options, const std::string& reportJson) {
  // Everything first, in memory; then the files.
  std::map<std::string, std::string> files; // relative path -> content (sorted: deterministic order)
  files["report.json"] = reportJson;
  files["candidates.json"] = buildCandidatesJson(pl, sol ? sol->alphaMilli : 1000);
  files["initial_separatrices.obj"] = initialSeparatricesObj(pl);
  if (sol && sol->best()) {
    const LayoutCheck& best = *sol->best();
    files["base_complex.obj"] = toText([&](std::ostream& o) { writeBaseComplexObj(o, best); });
    files["patches.txt"] = toText([&](std::ostream& o) { writePatchesTxt(o, best); });
    files["separatrices.obj"] = toText([&](std::ostream& o) { writeSeparatricesObj(o, best); });
    files["layout.json"] = toText([&](std::ostream& o) { writeLayoutJson(o, best); });
    std::ostringstream lp;
    const BoundaryPorts& bp = pl.boundaryPorts();
    if (bp.active())
      lp << "\\ open mesh: constraints p" << bp.numPorts << " and up and variables x" << bp.firstAuxEdge()
         << " and up are the boundary gadget (zero cost), which lets a candidate to the boundary cover one port\n";
    writeLp(lp, pl.problem(sol->alphaMilli), sol->solver.cutPool, options.forceIn, options.forceOut);
    files["bip.lp"] = lp.str();
    for (size_t k = 0; k < sol->ties.size() && k < sol->solver.ties.size(); ++k) {
      const std::string d = "tie_" + std::to_string(k + 1) + "/";
      const LayoutCheck& tie = sol->ties[k];
      files[d + "base_complex.obj"] = toText([&](std::ostream& o) { writeBaseComplexObj(o, tie); });
      files[d + "patches.txt"] = toText([&](std::ostream& o) { writePatchesTxt(o, tie); });
      files[d + "separatrices.obj"] = toText([&](std::ostream& o) { writeSeparatricesObj(o, tie); });
      files[d + "layout.json"] = toText([&](std::ostream& o) { writeLayoutJson(o, tie); });
    }
  }
  writeFiles(dir, files);
}

void writeMotorcycleRunFiles(const std::string& dir, const LayoutPipeline& pl, const MotorcycleLayout& layout,
                             const MotorcycleGraph& graph, const std::string& reportJson) {
  std::map<std::string, std::string> files;
  const Mesh& m = pl.mesh();
  const QuadTopology& t = pl.topology();
  files["report.json"] = reportJson;
  files["initial_separatrices.obj"] = initialSeparatricesObj(pl);
  files["base_complex.obj"] = toText([&](std::ostream& o) { writeMotorcycleBaseComplexObj(o, m, graph); });
  files["patches.txt"] = toText([&](std::ostream& o) { writeMotorcyclePatchesTxt(o, layout); });
  files["separatrices.obj"] = toText([&](std::ostream& o) { writeMotorcycleTrailsObj(o, m, t, layout); });
  files["layout.json"] = toText([&](std::ostream& o) { writeMotorcycleLayoutJson(o, m, t, layout, graph); });
  writeFiles(dir, files);
}

} // namespace ql
