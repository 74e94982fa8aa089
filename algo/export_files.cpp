#include "algo/export_files.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>

#include "algo/atomic_file.h"
#include "algo/error.h"
#include "algo/report.h"

namespace ql {

namespace {

std::string fmtPoint(const OpenMesh::Vec3d& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", p[0], p[1], p[2]);
  return buf;
}

// Polylines as OBJ: `v` lines then one `l` line per polyline.
std::string polylinesObj(const std::string& title, const std::vector<std::vector<OpenMesh::Vec3d>>& lines) {
  std::string out = "# " + title + "\n";
  for (const auto& l : lines)
    for (const auto& p : l) out += fmtPoint(p);
  size_t base = 1;
  for (const auto& l : lines) {
    out += "l";
    for (size_t i = 0; i < l.size(); ++i) out += " " + std::to_string(base + i);
    out += "\n";
    base += l.size();
  }
  return out;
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
  return polylinesObj("quadlayout initial separatrices: one l line per separatrix", lines);
}

std::string separatricesObj(const LayoutPipeline& pl, const std::vector<int>& selection) {
  std::vector<std::vector<OpenMesh::Vec3d>> lines;
  for (int id : selection)
    lines.push_back(candidatePolyline3d(pl.mesh(), pl.topology(), pl.candidates().candidates[id], 4));
  return polylinesObj("quadlayout selected separatrices (geodesic representatives): one l line per candidate, "
                      "in candidate id order",
                      lines);
}

// The layout's base complex: nodes as vertices, traced patches as quads (counter-clockwise, 1-based).
std::string baseComplexObj(const LayoutCheck& layout) {
  std::string out = "# quadlayout base complex: " + std::to_string(layout.nodes.size()) + " nodes, " +
                    std::to_string(layout.patches.size()) + " patches\n";
  for (const LayoutNode& n : layout.nodes) out += fmtPoint(n.position);
  for (const LayoutPatch& p : layout.patches) {
    out += "f";
    for (int n : p.nodes) out += " " + std::to_string(n + 1);
    out += "\n";
  }
  return out;
}

std::string patchesTxt(const LayoutCheck& layout) {
  std::string out;
  out.reserve(layout.patchOfFace.size() * 4);
  for (int p : layout.patchOfFace) out += std::to_string(p) + "\n";
  return out;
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
    files["base_complex.obj"] = baseComplexObj(best);
    files["patches.txt"] = patchesTxt(best);
    files["separatrices.obj"] = separatricesObj(pl, sol->solver.best);
    std::ostringstream lp;
    writeLp(lp, pl.problem(sol->alphaMilli), sol->solver.cutPool, options.forceIn, options.forceOut);
    files["bip.lp"] = lp.str();
    for (size_t k = 0; k < sol->ties.size() && k < sol->solver.ties.size(); ++k) {
      const std::string d = "tie_" + std::to_string(k + 1) + "/";
      files[d + "base_complex.obj"] = baseComplexObj(sol->ties[k]);
      files[d + "patches.txt"] = patchesTxt(sol->ties[k]);
      files[d + "separatrices.obj"] = separatricesObj(pl, sol->solver.ties[k]);
    }
  }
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

} // namespace ql
