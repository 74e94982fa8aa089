#include "algo/arrangement/defect_components.h"

#include "algo/core/error.h"

namespace ql {

int arcComponent(const LayoutCheck& layout, const QuadTopology& topo, const CandidateSet& candidates, int a) {
  const LayoutArc& arc = layout.arcs[a];
  if (arc.candidate >= 0) return topo.vertexComponent(candidates.candidates[arc.candidate].vertex0);
  const int v = layout.nodes[arc.node0].vertex; // a boundary arc ends at boundary vertices
  QL_ASSERT(v >= 0, "boundary arc " + std::to_string(a) + " does not start at a mesh vertex");
  return topo.vertexComponent(v);
}

int defectComponent(const LayoutCheck& layout, const QuadTopology& topo, const CandidateSet& candidates,
                    const LayoutDefect& defect) {
  if (defect.kind == LayoutDefect::Overlap)
    return topo.vertexComponent(candidates.candidates[defect.cut.S.front()].vertex0);
  const LayoutPatch& p = layout.patches[defect.patch];
  QL_ASSERT(!p.arcs.empty(), "patch " + std::to_string(defect.patch) + " has no arc");
  return arcComponent(layout, topo, candidates, p.arcs.front());
}

std::vector<char> validComponents(const LayoutCheck& layout, const QuadTopology& topo, const CandidateSet& candidates) {
  std::vector<char> valid(topo.components, 1);
  if (layout.valid) return valid;
  if (layout.defects.empty()) return std::vector<char>(topo.components, 0); // nothing to place the fault in
  for (const LayoutDefect& d : layout.defects) {
    // With an overlap nothing was traced, so no component is known to be valid.
    if (d.kind == LayoutDefect::Overlap) return std::vector<char>(topo.components, 0);
    valid[defectComponent(layout, topo, candidates, d)] = 0;
  }
  return valid;
}

} // namespace ql
