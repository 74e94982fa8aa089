// Collinear overlaps of positive length between candidate polylines (cut 1 of ALGORITHM.md 7.1). Every face piece
// spans its face from boundary to boundary, so two face pieces of one face overlap exactly when they are the same
// chord (the same unordered pair of endpoints); two edge pieces overlap when they lie on the same edge.
#pragma once
#include <utility>
#include <vector>

#include "algo/candidates/candidates.h"

namespace ql {

// Lexicographic order of face points (u, then v).
int compareFacePoint(const FacePoint& a, const FacePoint& b);

// True when the chords a0-b0 and a1-b1 of one face are the same chord (in either direction).
bool sameChord(const FacePoint& a0, const FacePoint& b0, const FacePoint& a1, const FacePoint& b1);

// All pairs of candidates whose polylines share a piece of positive length (cut 1) and that have no port in common,
// each pair (a < b) once. Two candidates at one port always share its edge, and the matching already keeps them
// apart, so they are left out: on meshes with long regular strips they are nearly all of the overlapping pairs.
// The candidates' pieces are generated and the faces' pieces compared on `threads` threads; the pairs do not depend
// on it.
std::vector<std::pair<int, int>> findOverlapPairs(const QuadTopology& topo, const CandidateSet& candidates,
                                                  int threads = 1);

} // namespace ql
