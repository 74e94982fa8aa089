// Writers of the layout files: the base complex (OBJ), the patch label of every input face, and the selected
// separatrices as OBJ polylines. Each writes into a stream (the caller writes files atomically); the same layout
// always gives the same bytes, and numbers are written with 17 significant digits independently of the locale.
#pragma once
#include <iosfwd>
#include <string>
#include <vector>

#include "algo/arrangement/arrangement.h"

namespace ql {

// The base complex as a manifold polygon mesh: nodes as the first `v` lines (an irregular node exactly at its input
// vertex), patches as `f` lines (patch k is face k + 1, counter-clockwise seen from outside, its corners in order).
// An arc whose end nodes an earlier arc (lower id) already joins gets one more vertex and a loop two, points of its
// polyline written after the nodes by arc; a face lists them between the corners of that side, so every arc is an
// edge path of its own and a reader merges no arcs. Needs a layout built with computeGeometry.
void writeBaseComplexObj(std::ostream& out, const LayoutCheck& layout);

// One patch id per input face, in input order, one per line. Needs a layout built with computeLabels.
void writePatchesTxt(std::ostream& out, const LayoutCheck& layout);

// The selected separatrices: per candidate (ascending id) its arcs joined in order, as `v` lines and one `l` line.
// Needs a layout built with computeGeometry.
void writeSeparatricesObj(std::ostream& out, const LayoutCheck& layout);

// The layout as JSON for fitting and texturing tools, one element per line: nodes (position, valence, kind, mesh
// vertex), arcs (end nodes, candidate or -1 for a piece of the mesh boundary, the patches on their left and right
// seen from outside or -1, polyline from node0 to node1) and patches (corners counter-clockwise, sides as arcs with
// their direction, the patch across each side or -1, and how many mesh faces carry the patch's label). Patch k is
// face k + 1 of base_complex.obj and label k of patches.txt. Needs a layout built with geometry and labels.
void writeLayoutJson(std::ostream& out, const LayoutCheck& layout);

// Polylines as OBJ: a `# comment` line, then per polyline its `v` lines and one `l` line (1-based).
void writePolylinesObj(std::ostream& out, const std::vector<std::vector<OpenMesh::Vec3d>>& polylines,
                       const std::string& comment);

} // namespace ql
