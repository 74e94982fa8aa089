// The regions of an arrangement: the connected pieces of the surface cut along the selected polylines, computed
// exactly from cells (each mesh face split by its face pieces; a cell is a sign vector of the face's chords).
// Used for the patch labels and for the defect cuts that need the mesh faces a patch meets (ALGORITHM.md 7.1).
// A touching point (passes that meet without crossing, no node) is read as the polylines pulled apart there: the
// sectors around it that the pulled-apart polylines leave connected are joined by a "bridge" (a 1-handle), so that
// the regions are exactly the traced faces' regions.
#pragma once
#include <utility>
#include <vector>

#include "algo/arrangement/arrangement_internal.h"

namespace ql {
namespace arrangement_detail {

struct RegionInfo {
  std::vector<int> cycles;  // traced faces bounding the region, ascending
  std::vector<int> faces;   // mesh faces meeting the region, each once, in flood order
  int cells = 0;            // open 2-cells
  int edgeSides = 0;        // cell sides across an edge with no polyline (each open 1-cell is counted twice)
  int interiorVertices = 0; // mesh vertices inside the region (on no polyline)
  int punctures = 0;        // irregular vertices inside the region that no selected polyline reaches
  int bridges = 0;          // joins across touching points
  // Euler characteristic of the open region.
  int euler() const { return cells - edgeSides / 2 + interiorVertices - bridges; }
  // One boundary cycle and Euler characteristic 1.
  bool disk() const { return cycles.size() + punctures == 1 && euler() == 1; }
};

class RegionFinder {
public:
  explicit RegionFinder(const Built& built);
  // The region on the left of the traced face `cycle` (flooded on first use).
  int regionOfCycle(int cycle);
  // Floods every region.
  void floodAll();
  // The region holding face f's centroid (1/2, 1/2); a centroid on a polyline goes to the cell holding
  // (1/2 + eps, 1/2 + eps^2) for an infinitesimal eps > 0. Floods that region when needed.
  int regionOfFaceCentroid(int f);
  // The pieces of every face that a chord crosses, each with the patch of its region (floods where needed).
  std::vector<FacePiece> facePieces();
  const RegionInfo& region(int r) const { return regions_[r]; }
  int numRegions() const { return int(regions_.size()); }

private:
  struct Portion {
    int chord = -1;            // index into the face's chords
    Rat s0, s1;                // parameter interval along the chord (between consecutive nodes)
    int left = -1, right = -1; // local cells
    int dartLeft = -1;         // the dart with the left cell on its left (its twin has the right cell)
  };
  // A boundary sub-interval of a dirty face between two consecutive boundary points (corners and chord ends). No
  // chord meets its inside, so all of it lies in one cell.
  struct Interval {
    int side = -1;   // the face side holding it
    Rat lo, mid;     // its start and its midpoint, as parameters along that side (lo in [0, 1))
    int corner = -1; // the corner index it starts at, or -1
    int cell = -1;   // local cell
  };
  struct DirtyFace {
    int face = -1;
    int halfedges[4] = {-1, -1, -1, -1};    // the face's halfedges (sides), in corner order
    std::vector<int> chords;                // indices into built.chords
    std::vector<Interval> intervals;        // the boundary from corner 0 counter-clockwise
    int firstOfSide[5] = {0, 0, 0, 0, 0};   // intervals of side k: firstOfSide[k] .. firstOfSide[k + 1] - 1
    std::vector<std::vector<int8_t>> cells; // sign vectors
    std::vector<Portion> portions;
    int base = 0;      // first global cell id minus numFaces
    int listedIn = -1; // the last region whose faces list this face
  };

  void buildDirty(DirtyFace& df);
  std::vector<std::pair<int, int>> buildIntervals(DirtyFace& df); // per chord: the intervals starting at its ends
  std::vector<int8_t> signs(const DirtyFace& df, const FacePoint& p, int own, int ownSign) const;
  int cellOf(const DirtyFace& df, const std::vector<int8_t>& s) const;
  int sideIndex(const DirtyFace& df, int h) const;
  int intervalAt(const DirtyFace& df, int side, const Rat& s) const;
  int cellInside(int h, const Rat& s) const; // global cell of face(h) next to the point at s along halfedge h
  int leftCellOfDart(int dart) const;        // global cell
  void flood(int cell);
  void joinBridges(RegionInfo& r, int cell, int region);
  void addCycle(RegionInfo& r, int dart);
  void sideOf(RegionInfo& r, int h, const Rat& s, int region);
  void corner(RegionInfo& r, int v, int region);
  void addTouch(const Touch& t);
  int cellNear(int face, const FacePoint& w, const RayDir& d) const; // global cell just off w in direction d

  const Built& b_;
  std::vector<int> dirtyOf_;    // per face: index into dirty_, or -1
  std::vector<int> runOf_;      // per edge: index into built.runs, or -1
  std::vector<char> onLine_;    // per vertex: on a selected polyline
  std::vector<int> vertexMark_; // per vertex: region that counted it, or -1
  std::vector<DirtyFace> dirty_;
  std::vector<int> regionOfCell_;
  std::vector<int> regionOfCycle_;
  std::vector<RegionInfo> regions_;
  std::vector<int> stack_;                        // cells of the region being flooded, still to visit
  std::vector<std::pair<int, int>> bridges_;      // pairs of global cells joined at a touching point
  std::vector<std::pair<int, int>> bridgeOfCell_; // (cell, bridge index), sorted
};

} // namespace arrangement_detail
} // namespace ql
