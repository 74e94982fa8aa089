#include "algo/candidates/motorcycle.h"

#include <algorithm>

#include "algo/core/error.h"

namespace ql {

const char* toString(MotorcycleStop s) {
  switch (s) {
  case MotorcycleStop::Irregular:
    return "irregular";
  case MotorcycleStop::Boundary:
    return "boundary";
  case MotorcycleStop::Reached:
    return "reached";
  case MotorcycleStop::SameStep:
    return "same_step";
  case MotorcycleStop::HeadOn:
    return "head_on";
  }
  return "?";
}

int MotorcycleLayout::numQuadPatches() const {
  int n = 0;
  for (const MotorcyclePatch& p : patches)
    n += p.quad ? 1 : 0;
  return n;
}

namespace {

// The simultaneous run of all motorcycles (the rules of motorcycle.h).
void runMotorcycles(const QuadTopology& t, MotorcycleLayout& out) {
  const int P = int(t.ports.size());
  out.trails.assign(P, MotorcycleTrail());
  out.trailsOnEdge.assign(t.numEdges, 0);
  std::vector<int> reachedStep(t.numVertices, -1); // the first step at which a trail reached the vertex
  for (int p = 0; p < P; ++p) {
    out.trails[p].port = p;
    reachedStep[t.from(t.ports[p])] = 0;
  }
  std::vector<int> active(P), move(P, -1);
  for (int p = 0; p < P; ++p)
    active[p] = p;
  std::vector<int> edgeMover(t.numEdges, -1), arrivals(t.numVertices, 0);
  for (int step = 1; !active.empty(); ++step) {
    QL_ASSERT(step <= t.numVertices + 1, "motorcycles do not stop");
    out.steps = step;
    // The halfedge each active motorcycle takes at this step.
    for (int m : active) {
      const MotorcycleTrail& tr = out.trails[m];
      move[m] = tr.halfedges.empty() ? t.ports[m] : t.straight(tr.halfedges.back());
      QL_ASSERT(out.trailsOnEdge[move[m] / 2] == 0,
                "motorcycle of port " + std::to_string(m) + " enters trail edge " + std::to_string(move[m] / 2));
    }
    // Head-on pairs: two motorcycles on one edge from both ends.
    std::vector<char> headOn(P, 0);
    for (int m : active) {
      const int e = move[m] / 2;
      if (edgeMover[e] < 0) {
        edgeMover[e] = m;
        continue;
      }
      const int other = edgeMover[e];
      QL_ASSERT(move[other] == (move[m] ^ 1), "two motorcycles take halfedge " + std::to_string(move[m]));
      headOn[m] = headOn[other] = 1;
    }
    for (int m : active) {
      edgeMover[move[m] / 2] = -1;
      if (!headOn[m]) ++arrivals[t.to[move[m]]];
    }
    std::vector<int> still;
    for (int m : active) {
      MotorcycleTrail& tr = out.trails[m];
      tr.halfedges.push_back(move[m]);
      ++out.trailsOnEdge[move[m] / 2];
      if (headOn[m]) {
        tr.stop = MotorcycleStop::HeadOn;
        continue;
      }
      const int v = t.to[move[m]];
      if (t.irregular(v))
        tr.stop = MotorcycleStop::Irregular;
      else if (t.boundaryVertex[v])
        tr.stop = MotorcycleStop::Boundary;
      else if (reachedStep[v] >= 0 && reachedStep[v] < step)
        tr.stop = MotorcycleStop::Reached;
      else if (arrivals[v] > 1)
        tr.stop = MotorcycleStop::SameStep;
      else
        still.push_back(m);
    }
    for (int m : active) {
      if (headOn[m]) continue;
      const int v = t.to[move[m]];
      arrivals[v] = 0;
      if (reachedStep[v] < 0) reachedStep[v] = step;
    }
    active.swap(still);
  }
}

// Flood fill of the faces across non-separating edges, then each patch's boundary loops, wedges and Euler number.
void labelPatches(const QuadTopology& t, MotorcycleLayout& out) {
  const int numPatches = labelFaceRegions(
      t, [&](int e) { return out.trailsOnEdge[e] > 0; }, out.patchOfFace);
  out.patches.assign(numPatches, MotorcyclePatch());
  // Euler number of each closed region: distinct vertices and edges of its faces.
  std::vector<int> vertexStamp(t.numVertices, -1), edgeStamp(t.numEdges, -1);
  std::vector<int> vCount(numPatches, 0), eCount(numPatches, 0);
  for (int f = 0; f < t.numFaces; ++f)
    ++out.patches[out.patchOfFace[f]].faces;
  std::vector<std::vector<int>> facesOf(numPatches);
  for (int f = 0; f < t.numFaces; ++f)
    facesOf[out.patchOfFace[f]].push_back(f);
  for (int p = 0; p < numPatches; ++p) {
    for (int f : facesOf[p]) {
      const int h0 = t.faceHalfedge[f];
      int h = h0;
      do {
        if (vertexStamp[t.to[h]] != p) {
          vertexStamp[t.to[h]] = p;
          ++vCount[p];
        }
        if (edgeStamp[h / 2] != p) {
          edgeStamp[h / 2] = p;
          ++eCount[p];
        }
        h = t.next[h];
      } while (h != h0);
    }
    out.patches[p].euler = vCount[p] - eCount[p] + out.patches[p].faces;
  }
  // Boundary loops: from each untraced separating halfedge with a face, the next one around its head vertex.
  std::vector<char> traced(t.numHalfedges, 0);
  for (int h0 = 0; h0 < t.numHalfedges; ++h0) {
    if (t.face[h0] < 0 || traced[h0] || !out.separating(t, h0)) continue;
    MotorcyclePatch& patch = out.patches[out.patchOfFace[t.face[h0]]];
    std::vector<int> loop, wedge;
    int h = h0;
    do {
      traced[h] = 1;
      loop.push_back(h);
      int g = t.next[h], count = 1;
      while (!out.separating(t, g)) {
        g = t.next[g ^ 1];
        ++count;
        QL_ASSERT(count <= t.numHalfedges,
                  "patch boundary around vertex " + std::to_string(t.to[h]) + " does not close");
      }
      wedge.push_back(count); // the wedge at from(g)
      h = g;
    } while (h != h0);
    // wedge[k] belongs to loop[k + 1] (the halfedge leaving the vertex); rotate so that wedges[k] is at from(loop[k]).
    std::rotate(wedge.rbegin(), wedge.rbegin() + 1, wedge.rend());
    patch.loops.push_back(std::move(loop));
    patch.wedges.push_back(std::move(wedge));
  }
  for (MotorcyclePatch& p : out.patches) {
    if (p.loops.size() != 1 || p.euler != 1) continue;
    std::vector<int> corners;
    bool ok = true;
    for (size_t k = 0; k < p.wedges[0].size(); ++k) {
      const int w = p.wedges[0][k];
      if (w == 1)
        corners.push_back(int(k));
      else if (w != 2)
        ok = false;
    }
    if (ok && corners.size() == 4) {
      p.quad = true;
      p.cornerAt = corners;
    }
  }
}

} // namespace

MotorcycleLayout traceMotorcycles(const QuadTopology& topo) {
  MotorcycleLayout out;
  runMotorcycles(topo, out);
  labelPatches(topo, out);
  return out;
}

MotorcycleNodes motorcycleNodes(const QuadTopology& t, const MotorcycleLayout& layout) {
  MotorcycleNodes n;
  n.nodeOfVertex.assign(t.numVertices, -1);
  std::vector<char> isNode(t.numVertices, 0);
  for (int v = 0; v < t.numVertices; ++v) {
    if (t.irregular(v)) {
      isNode[v] = 1;
      continue;
    }
    const std::vector<int> out = t.outgoing(v);
    if (t.boundaryVertex[v]) {
      for (int h : out)
        if (layout.trailsOnEdge[h / 2] > 0) isNode[v] = 1;
      continue;
    }
    // A regular interior vertex: a node unless its trail edges are none or one straight pair.
    int count = 0;
    for (int h : out)
      count += layout.trailsOnEdge[h / 2] > 0 ? 1 : 0;
    const bool straightPair =
        count == 2 && ((layout.trailsOnEdge[out[0] / 2] > 0) == (layout.trailsOnEdge[out[2] / 2] > 0));
    if (count > 0 && !straightPair) isNode[v] = 1;
  }
  for (int k = 0; k < t.boundaryLoops; ++k) {
    bool any = false;
    for (int i = t.boundaryLoopStart[k]; i < t.boundaryLoopStart[k + 1]; ++i)
      any |= isNode[t.to[t.boundaryHalfedges[i]]] != 0;
    if (!any) isNode[t.from(t.boundaryHalfedges[t.boundaryLoopStart[k]])] = 1;
  }
  for (int v = 0; v < t.numVertices; ++v)
    if (isNode[v]) {
      n.nodeOfVertex[v] = int(n.vertices.size());
      n.vertices.push_back(v);
    }
  return n;
}

} // namespace ql
