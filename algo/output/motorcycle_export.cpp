#include "algo/output/motorcycle_export.h"

#include <algorithm>
#include <ostream>

#include "algo/core/error.h"
#include "algo/output/layout_writers.h"
#include "algo/output/number_text.h"

namespace ql {

namespace {

int trailEdgesAt(const QuadTopology& t, const MotorcycleLayout& l, int v) {
  int n = 0;
  for (int h : t.outgoing(v))
    n += l.trailsOnEdge[h / 2] > 0 ? 1 : 0;
  return n;
}

int separatingEdgesAt(const QuadTopology& t, const MotorcycleLayout& l, int v) {
  int n = 0;
  for (int h : t.outgoing(v))
    n += l.separating(t, h) ? 1 : 0;
  return n;
}

const char* nodeKind(const QuadTopology& t, const MotorcycleLayout& l, int v) {
  if (t.irregular(v)) return "irregular";
  if (t.boundaryVertex[v]) return "boundary";
  const int n = trailEdgesAt(t, l, v);
  return n == 4 ? "crossing" : n == 3 ? "t_junction" : "corner";
}

OpenMesh::Vec3d point(const Mesh& mesh, int v) {
  return mesh.point(Mesh::VertexHandle(v));
}

} // namespace

MotorcycleGraph buildMotorcycleGraph(const QuadTopology& t, const MotorcycleLayout& l) {
  MotorcycleGraph g;
  g.nodes = motorcycleNodes(t, l);
  const std::vector<int>& nodeOf = g.nodes.nodeOfVertex;
  std::vector<int> edgeArc(t.numEdges, -1), edgeDir(t.numEdges, -1);
  for (int u : g.nodes.vertices) {
    if (!t.boundaryVertex[u] && !t.irregular(u) && trailEdgesAt(t, l, u) == 3) ++g.tJunctions;
    for (int h0 : t.outgoing(u)) {
      if (!l.separating(t, h0) || edgeArc[h0 / 2] >= 0) continue;
      MotorcycleArc arc;
      arc.node0 = nodeOf[u];
      const int id = int(g.arcs.size());
      for (int h = h0;;) {
        arc.halfedges.push_back(h);
        edgeArc[h / 2] = id;
        edgeDir[h / 2] = h;
        const int w = t.to[h];
        if (nodeOf[w] >= 0) {
          arc.node1 = nodeOf[w];
          break;
        }
        int next = -1;
        for (int o : t.outgoing(w))
          if (o / 2 != h / 2 && l.separating(t, o)) next = o;
        QL_ASSERT(next >= 0 && edgeArc[next / 2] < 0,
                  "arc of the motorcycle layout breaks at vertex " + std::to_string(w));
        h = next;
      }
      const int f0 = t.face[h0], f1 = t.face[h0 ^ 1];
      arc.left = f0 >= 0 ? l.patchOfFace[f0] : -1;
      arc.right = f1 >= 0 ? l.patchOfFace[f1] : -1;
      g.arcs.push_back(std::move(arc));
    }
  }
  for (const MotorcycleTrail& tr : l.trails)
    for (int h : tr.halfedges)
      g.arcs[edgeArc[h / 2]].trails.push_back(tr.port);
  for (MotorcycleArc& a : g.arcs) {
    std::sort(a.trails.begin(), a.trails.end());
    a.trails.erase(std::unique(a.trails.begin(), a.trails.end()), a.trails.end());
  }
  g.patches.resize(l.patches.size());
  for (size_t p = 0; p < l.patches.size(); ++p) {
    const MotorcyclePatch& patch = l.patches[p];
    MotorcyclePatchSides& s = g.patches[p];
    if (patch.loops.empty()) continue;
    const std::vector<int>& loop = patch.loops[0];
    const int n = int(loop.size());
    int start = patch.quad ? patch.cornerAt[0] : -1;
    for (int i = 0; i < n && start < 0; ++i)
      if (nodeOf[t.from(loop[i])] >= 0) start = i;
    if (start < 0) continue;
    for (int k = 0; k < n; ++k) {
      const int i = (start + k) % n, h = loop[i];
      if (nodeOf[t.from(h)] < 0) continue;
      if (patch.quad && std::find(patch.cornerAt.begin(), patch.cornerAt.end(), i) != patch.cornerAt.end())
        s.corners.push_back(int(s.nodes.size()));
      s.nodes.push_back(nodeOf[t.from(h)]);
      s.arcs.push_back(edgeArc[h / 2]);
      s.forward.push_back(edgeDir[h / 2] == h ? 1 : 0);
    }
  }
  return g;
}

void writeMotorcycleLayoutJson(std::ostream& out, const Mesh& mesh, const QuadTopology& t, const MotorcycleLayout& l,
                               const MotorcycleGraph& g) {
  out << "{\n  \"kind\": \"motorcycle\",\n  \"counts\": {\"nodes\": " << g.nodes.vertices.size()
      << ", \"arcs\": " << g.arcs.size() << ", \"patches\": " << l.patches.size()
      << ", \"t_junctions\": " << g.tJunctions << ", \"trails\": " << l.trails.size() << "},\n";
  out << "  \"nodes\": [";
  for (size_t i = 0; i < g.nodes.vertices.size(); ++i) {
    const int v = g.nodes.vertices[i];
    out << (i ? ",\n    " : "\n    ") << "{\"position\": ";
    writeJsonPoint(out, point(mesh, v));
    out << ", \"valence\": " << separatingEdgesAt(t, l, v) << ", \"kind\": \"" << nodeKind(t, l, v)
        << "\", \"vertex\": " << v << '}';
  }
  out << (g.nodes.vertices.empty() ? "],\n" : "\n  ],\n") << "  \"arcs\": [";
  for (size_t a = 0; a < g.arcs.size(); ++a) {
    const MotorcycleArc& arc = g.arcs[a];
    out << (a ? ",\n    " : "\n    ") << "{\"nodes\": [" << arc.node0 << ", " << arc.node1 << "], \"trails\": ";
    writeJsonIntList(out, arc.trails);
    out << ", \"left\": " << arc.left << ", \"right\": " << arc.right << ", \"points\": [";
    writeJsonPoint(out, point(mesh, t.from(arc.halfedges[0])));
    for (int h : arc.halfedges) {
      out << ", ";
      writeJsonPoint(out, point(mesh, t.to[h]));
    }
    out << "]}";
  }
  out << (g.arcs.empty() ? "],\n" : "\n  ],\n") << "  \"patches\": [";
  for (size_t p = 0; p < l.patches.size(); ++p) {
    const MotorcyclePatchSides& s = g.patches[p];
    std::vector<int> across;
    for (size_t k = 0; k < s.arcs.size(); ++k) {
      const MotorcycleArc& arc = g.arcs[s.arcs[k]];
      across.push_back(s.forward[k] ? arc.right : arc.left);
    }
    out << (p ? ",\n    " : "\n    ") << "{\"quad\": " << (l.patches[p].quad ? "true" : "false") << ", \"corners\": ";
    writeJsonIntList(out, s.corners);
    out << ", \"nodes\": ";
    writeJsonIntList(out, s.nodes);
    out << ", \"sides\": ";
    writeJsonIntList(out, s.arcs);
    out << ", \"forward\": ";
    writeJsonIntList(out, s.forward);
    out << ", \"neighbours\": ";
    writeJsonIntList(out, across);
    out << ", \"loops\": " << l.patches[p].loops.size() << ", \"faces\": " << l.patches[p].faces << '}';
  }
  out << (l.patches.empty() ? "]\n" : "\n  ]\n") << "}\n";
}

void writeMotorcycleBaseComplexObj(std::ostream& out, const Mesh& mesh, const MotorcycleGraph& g) {
  out << "# quadlayout motorcycle T-layout: " << g.nodes.vertices.size() << " nodes, " << g.patches.size()
      << " patches, " << g.tJunctions << " T-junctions\n";
  for (int v : g.nodes.vertices) {
    const OpenMesh::Vec3d p = point(mesh, v);
    writeObjVertex(out, p);
  }
  for (size_t p = 0; p < g.patches.size(); ++p) {
    const MotorcyclePatchSides& s = g.patches[p];
    if (s.nodes.empty()) {
      out << "# patch " << p << " has no nodes (a closed component without irregular vertex)\n";
      continue;
    }
    out << 'f';
    for (int v : s.nodes)
      out << ' ' << (v + 1);
    out << '\n';
  }
}

void writeMotorcyclePatchesTxt(std::ostream& out, const MotorcycleLayout& layout) {
  for (int p : layout.patchOfFace)
    out << p << '\n';
}

void writeMotorcycleTrailsObj(std::ostream& out, const Mesh& mesh, const QuadTopology& t,
                              const MotorcycleLayout& layout) {
  std::vector<std::vector<OpenMesh::Vec3d>> lines;
  for (const MotorcycleTrail& tr : layout.trails) {
    std::vector<OpenMesh::Vec3d> line{point(mesh, t.from(tr.halfedges.front()))};
    for (int h : tr.halfedges)
      line.push_back(point(mesh, t.to[h]));
    lines.push_back(std::move(line));
  }
  writePolylinesObj(out, lines, "quadlayout motorcycle trails: one l line per port");
}

} // namespace ql
