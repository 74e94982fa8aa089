// The quad-layout test of an arrangement's traced faces (ALGORITHM.md 6) and its defects with their cuts (7.1):
// overlaps, bad disk patches, bad patches. Internal to the arrangement; not part of the library's interface.
#pragma once
#include <utility>
#include <vector>

#include "algo/arrangement/arrangement_internal.h"
#include "algo/arrangement/arrangement_regions.h"

namespace ql {
namespace arrangement_detail {

// Collinear overlaps of positive length among the selected polylines, as candidate id pairs (a <= b).
std::vector<std::pair<int, int>> selectionOverlaps(const Built& b);

// Adds one Overlap defect per pair of selectionOverlaps (its cut: the pair's candidates).
void addOverlapDefects(const std::vector<std::pair<int, int>>& overlaps, LayoutCheck& out);

// The patches of the traced faces (dartNode: per dart, its tail node), each tested for being a quad, the Euler
// characteristic and the verdict. Returns per patch whether a node or an arc repeats along it.
std::vector<char> testPatches(const Built& b, const std::vector<int>& dartNode, int numNodes, LayoutCheck& out);

// True when the regions are needed: for the labels or the pieces, or for the cuts of bad patches that are not
// (known) simple disks.
bool regionsNeeded(const Built& b, const std::vector<char>& repeated, const ArrangementOptions& options,
                   const LayoutCheck& out);

// The defects of an invalid layout whose patches are all disks with no repeated node or arc: every patch that is no
// quad is a BadDiskPatch.
void collectDiskDefects(const Built& b, LayoutCheck& out);

// The defects of an invalid layout, with the regions: a disk patch with no repeated node or arc that is no quad is a
// BadDiskPatch, any other bad patch a BadPatch (one per region).
void collectDefects(const Built& b, RegionFinder& regions, const std::vector<char>& repeated, LayoutCheck& out);

} // namespace arrangement_detail
} // namespace ql
