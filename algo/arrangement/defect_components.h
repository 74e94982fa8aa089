// Which connected component of the mesh an arc, a patch or a defect of an arrangement lies in, and which components
// a selection lays out validly (solve_by_components.h searches one component while the others are held).
#pragma once
#include <vector>

#include "algo/arrangement/arrangement.h"
#include "algo/mesh/quad_topology.h"

namespace ql {

// The component of arc a (a piece of a selected candidate or of the mesh boundary).
int arcComponent(const LayoutCheck& layout, const QuadTopology& topo, const CandidateSet& candidates, int a);

// The component a defect lies in: an overlap's first candidate's, a bad patch's.
int defectComponent(const LayoutCheck& layout, const QuadTopology& topo, const CandidateSet& candidates,
                    const LayoutDefect& defect);

// Per component: 1 when no defect lies in it, so that the selection's part there is a quad layout of that
// component (every bad patch gives a defect, and the components share no patch, arc or node). Needs a layout built
// with collectDefects. With an overlap nothing is traced: then, as for an invalid layout without any defect, no
// component counts as valid.
std::vector<char> validComponents(const LayoutCheck& layout, const QuadTopology& topo, const CandidateSet& candidates);

} // namespace ql
