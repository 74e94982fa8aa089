// `--length geometric` (ALGORITHM.md 4, beyond the paper): L_ext and L_wid of every candidate measured on the
// surface instead of counted in edges, for meshes whose edges are not uniform.
#pragma once
#include "algo/candidates/candidates.h"

namespace ql {

// The mean length of the mesh's edges (the unit of the measured lengths); 0 for a mesh without edges.
double meanEdgeLength(const Mesh& mesh);

// Sets extMilli and widMilli of every candidate with a chart: L_ext is the mean length of the STA rectangle's two
// sides along x (row 0 from (0,0) to (X,0) and row Y from (0,Y) to (X,Y)), L_wid the mean of its two sides along y
// (columns 0 and X from row 0 to row Y), each a sum of mesh edge lengths, in thousandths of the mean edge length,
// rounded to the nearest integer. On a mesh of equal edges they are 1000 X and 1000 Y. Candidates with explicit
// pieces keep their edge counts.
void measureGeometricLengths(const Mesh& mesh, const QuadTopology& topo, CandidateSet& set);

} // namespace ql
