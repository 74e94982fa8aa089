#include "algo/candidates/separatrices.h"

#include <algorithm>

#include "algo/core/error.h"

namespace ql {

InitialLayout traceInitialSeparatrices(const QuadTopology& topo) {
  InitialLayout out;
  const int P = int(topo.ports.size());
  out.separatrixOfPort.assign(P, -1);
  out.edgeOnSeparatrix.assign(topo.numEdges, 0);
  for (int p = 0; p < P; ++p) {
    if (out.separatrixOfPort[p] >= 0) continue;
    InitialSeparatrix sep;
    sep.port0 = p;
    int h = topo.ports[p];
    for (;;) {
      sep.halfedges.push_back(h);
      QL_ASSERT(int(sep.halfedges.size()) <= topo.numHalfedges, "initial separatrix from port " + std::to_string(p) +
                                                                   " does not end");
      int v = topo.to[h];
      if (topo.irregular(v) || topo.boundaryVertex[v]) break;
      h = topo.straight(h);
    }
    int last = sep.halfedges.back();
    int endPort = topo.portOfHalfedge[last ^ 1];
    if (endPort < 0) {
      // Ends on the boundary (open meshes): the far end holds no port.
      sep.port1 = -1;
    } else {
      QL_ASSERT(out.separatrixOfPort[endPort] < 0 || endPort == p,
                "initial separatrices from ports " + std::to_string(p) + " and another both end at port " +
                    std::to_string(endPort));
      sep.port1 = endPort;
    }
    QL_ASSERT(sep.port1 != p, "initial separatrix of port " + std::to_string(p) + " returns to itself");
    int id = int(out.separatrices.size());
    out.separatrixOfPort[p] = id;
    if (sep.port1 >= 0) out.separatrixOfPort[sep.port1] = id;
    for (int g : sep.halfedges) out.edgeOnSeparatrix[g / 2] = 1;
    out.energy += sep.length();
    out.separatrices.push_back(std::move(sep));
  }
  // Flood fill the base complex: faces adjacent across edges not on any initial separatrix.
  out.numPatches = labelFaceRegions(
      topo, [&](int e) { return out.edgeOnSeparatrix[e] != 0; }, out.patchOfFace);
  return out;
}

} // namespace ql
