#include "algo/layout_export.h"

#include <charconv>
#include <ostream>

#include "algo/error.h"

namespace ql {

namespace {

// x with 17 significant digits (round-trips every double), locale independent.
void writeNumber(std::ostream& out, double x) {
  char buf[64];
  auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, 17);
  QL_ASSERT(r.ec == std::errc(), "number formatting failed");
  out.write(buf, r.ptr - buf);
}

void writeVertex(std::ostream& out, const OpenMesh::Vec3d& p) {
  out << 'v';
  for (int k = 0; k < 3; ++k) {
    out << ' ';
    writeNumber(out, p[k]);
  }
  out << '\n';
}

} // namespace

void writeBaseComplexObj(std::ostream& out, const LayoutCheck& layout) {
  out << "# quadlayout base complex: " << layout.nodes.size() << " nodes, " << layout.patches.size() << " patches"
      << (layout.valid ? "" : " (not a valid quad layout)") << '\n';
  for (const LayoutNode& n : layout.nodes)
    writeVertex(out, n.position);
  for (const LayoutPatch& p : layout.patches) {
    out << 'f';
    for (int v : p.nodes)
      out << ' ' << (v + 1);
    out << '\n';
  }
}

void writePatchesTxt(std::ostream& out, const LayoutCheck& layout) {
  QL_ASSERT(!layout.patchOfFace.empty() || layout.patches.empty(), "patch labels were not computed");
  for (int p : layout.patchOfFace)
    out << p << '\n';
}

void writeSeparatricesObj(std::ostream& out, const LayoutCheck& layout) {
  std::vector<std::vector<OpenMesh::Vec3d>> lines;
  int current = -1;
  for (const LayoutArc& a : layout.arcs) {
    if (a.candidate < 0) continue; // a piece of the mesh boundary (open meshes), no separatrix
    QL_ASSERT(!a.points.empty(), "arc geometry was not computed");
    if (a.candidate != current) {
      QL_ASSERT(a.candidate > current, "arcs are not grouped by candidate in ascending order");
      current = a.candidate;
      lines.emplace_back(a.points.begin(), a.points.end());
      continue;
    }
    lines.back().insert(lines.back().end(), a.points.begin() + 1, a.points.end()); // the shared node once
  }
  writePolylinesObj(out, lines, "quadlayout separatrices: " + std::to_string(lines.size()) + " polylines");
}

void writePolylinesObj(std::ostream& out, const std::vector<std::vector<OpenMesh::Vec3d>>& polylines,
                       const std::string& comment) {
  out << "# " << comment << '\n';
  size_t next = 1;
  for (const auto& line : polylines) {
    for (const auto& p : line)
      writeVertex(out, p);
    out << 'l';
    for (size_t i = 0; i < line.size(); ++i)
      out << ' ' << (next + i);
    out << '\n';
    next += line.size();
  }
}

} // namespace ql
