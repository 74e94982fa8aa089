#include "algo/output/layout_writers.h"

#include <algorithm>
#include <ostream>
#include <set>

#include "algo/core/error.h"
#include "algo/output/number_text.h"

namespace ql {

namespace {

// How many vertices base_complex.obj adds on the arc: two for a loop, one for an arc whose two end nodes an earlier
// arc already joins, none otherwise. `joined` holds the node pairs of the arcs seen so far.
int extraVertexCount(const LayoutArc& a, std::set<std::pair<int, int>>& joined) {
  if (a.node0 == a.node1) return 2;
  return joined.insert(std::minmax(a.node0, a.node1)).second ? 0 : 1;
}

// k points of the polyline spaced evenly by point index, from node0 towards node1: point i (1..k) at index
// i (n - 1) / (k + 1) of the n points, rounded down when the polyline has at least k inner points, otherwise at that
// fraction of the segment it falls in.
std::vector<OpenMesh::Vec3d> splitPoints(const std::vector<OpenMesh::Vec3d>& points, int k) {
  QL_ASSERT(points.size() >= 2, "arc geometry was not computed");
  const int n = int(points.size());
  std::vector<OpenMesh::Vec3d> out;
  for (int i = 1; i <= k; ++i) {
    const int q = i * (n - 1) / (k + 1), r = i * (n - 1) % (k + 1);
    if (n - 2 >= k || r == 0)
      out.push_back(points[q]);
    else
      out.push_back(points[q] + (points[q + 1] - points[q]) * (double(r) / double(k + 1)));
  }
  return out;
}

} // namespace

void writeBaseComplexObj(std::ostream& out, const LayoutCheck& layout) {
  // The vertices that split arcs, so that every arc is an edge path of its own: numbered after the nodes, by arc.
  std::set<std::pair<int, int>> joined;
  std::vector<int> firstExtra(layout.arcs.size() + 1, 0);
  std::vector<std::vector<OpenMesh::Vec3d>> extra(layout.arcs.size());
  int numSplit = 0;
  for (size_t a = 0; a < layout.arcs.size(); ++a) {
    const int k = extraVertexCount(layout.arcs[a], joined);
    if (k > 0) extra[a] = splitPoints(layout.arcs[a].points, k);
    numSplit += k > 0;
    firstExtra[a + 1] = firstExtra[a] + k;
  }
  const int numNodes = int(layout.nodes.size()), numExtra = firstExtra.back();
  out << "# quadlayout base complex: " << numNodes << " nodes, " << layout.patches.size() << " patches";
  if (numExtra > 0) out << ", " << numExtra << " extra vertices on " << numSplit << " arcs";
  out << (layout.valid ? "" : " (not a valid quad layout)") << '\n';
  for (const LayoutNode& n : layout.nodes)
    writeObjVertex(out, n.position);
  if (numExtra > 0)
    out << "# vertices " << numNodes + 1 << " to " << numNodes + numExtra
        << ": points of arcs that repeat an earlier arc's end nodes (one each) or are loops (two each)\n";
  for (size_t a = 0; a < layout.arcs.size(); ++a) {
    if (extra[a].empty()) continue;
    out << "# arc " << a << '\n';
    for (const OpenMesh::Vec3d& p : extra[a])
      writeObjVertex(out, p);
  }
  for (const LayoutPatch& p : layout.patches) {
    out << 'f';
    for (size_t k = 0; k < p.nodes.size(); ++k) {
      out << ' ' << (p.nodes[k] + 1);
      const int a = p.arcs[k], first = numNodes + firstExtra[a] + 1, count = firstExtra[a + 1] - firstExtra[a];
      for (int i = 0; i < count; ++i)
        out << ' ' << (p.forward[k] ? first + i : first + count - 1 - i);
    }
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

namespace {

const char* nodeKind(const LayoutNode& n) {
  return n.irregular ? "irregular" : n.boundary ? "boundary" : "crossing";
}

} // namespace

void writeLayoutJson(std::ostream& out, const LayoutCheck& layout) {
  const int numArcs = int(layout.arcs.size()), numPatches = int(layout.patches.size());
  QL_ASSERT(!layout.patchOfFace.empty() || numPatches == 0, "patch labels were not computed");
  // The patch on each side of each arc, from the patches' traced sides (a patch lies left of a forward side).
  std::vector<int> left(numArcs, -1), right(numArcs, -1), faces(numPatches, 0);
  for (int c = 0; c < numPatches; ++c) {
    const LayoutPatch& p = layout.patches[c];
    for (size_t k = 0; k < p.arcs.size(); ++k)
      (p.forward[k] ? left : right)[p.arcs[k]] = c;
  }
  for (int label : layout.patchOfFace)
    if (label >= 0 && label < numPatches) ++faces[label];

  out << "{\n  \"valid\": " << (layout.valid ? "true" : "false")
      << ",\n  \"counts\": {\"nodes\": " << layout.nodes.size() << ", \"arcs\": " << numArcs
      << ", \"patches\": " << numPatches << "},\n";
  out << "  \"nodes\": [";
  for (size_t i = 0; i < layout.nodes.size(); ++i) {
    const LayoutNode& n = layout.nodes[i];
    out << (i ? ",\n    " : "\n    ") << "{\"position\": ";
    writeJsonPoint(out, n.position);
    out << ", \"valence\": " << n.valence << ", \"kind\": \"" << nodeKind(n) << "\", \"vertex\": " << n.vertex << '}';
  }
  out << (layout.nodes.empty() ? "],\n" : "\n  ],\n") << "  \"arcs\": [";
  for (int a = 0; a < numArcs; ++a) {
    const LayoutArc& arc = layout.arcs[a];
    QL_ASSERT(!arc.points.empty(), "arc geometry was not computed");
    out << (a ? ",\n    " : "\n    ") << "{\"nodes\": [" << arc.node0 << ", " << arc.node1
        << "], \"candidate\": " << arc.candidate << ", \"left\": " << left[a] << ", \"right\": " << right[a]
        << ", \"points\": [";
    for (size_t i = 0; i < arc.points.size(); ++i) {
      if (i) out << ", ";
      writeJsonPoint(out, arc.points[i]);
    }
    out << "]}";
  }
  out << (numArcs == 0 ? "],\n" : "\n  ],\n") << "  \"patches\": [";
  for (int c = 0; c < numPatches; ++c) {
    const LayoutPatch& p = layout.patches[c];
    std::vector<int> across;
    for (size_t k = 0; k < p.arcs.size(); ++k)
      across.push_back(p.forward[k] ? right[p.arcs[k]] : left[p.arcs[k]]);
    out << (c ? ",\n    " : "\n    ") << "{\"corners\": ";
    writeJsonIntList(out, p.nodes);
    out << ", \"sides\": ";
    writeJsonIntList(out, p.arcs);
    out << ", \"forward\": ";
    writeJsonIntList(out, p.forward);
    out << ", \"neighbours\": ";
    writeJsonIntList(out, across);
    out << ", \"faces\": " << faces[c] << '}';
  }
  out << (numPatches == 0 ? "]\n" : "\n  ]\n") << "}\n";
}

void writePolylinesObj(std::ostream& out, const std::vector<std::vector<OpenMesh::Vec3d>>& polylines,
                       const std::string& comment) {
  out << "# " << comment << '\n';
  size_t next = 1;
  for (const auto& line : polylines) {
    for (const auto& p : line)
      writeObjVertex(out, p);
    out << 'l';
    for (size_t i = 0; i < line.size(); ++i)
      out << ' ' << (next + i);
    out << '\n';
    next += line.size();
  }
}

} // namespace ql
