// Quality measures of a layout (docs/quality.md): the least patch count any conforming quad layout of the mesh can
// have, and the shape of the quad patches (corner angles and opposite side lengths, measured on the surface along
// the patches' side polylines). Measurements for reports: floating point, never used for decisions.
#pragma once
#include <array>
#include <vector>

#include "algo/arrangement/arrangement.h"
#include "algo/candidates/motorcycle.h"
#include "algo/mesh/mesh.h"
#include "algo/mesh/quad_topology.h"

namespace ql {

// Summed over the components: max(1, I + ceil(B / 2) - chi) with I the interior irregular vertices, B the boundary
// vertices of valence 2 or >= 4, chi = V - E + F of the component. On a closed mesh this is irregular - chi.
int layoutLowerBound(const QuadTopology& topo);

// One quad patch: sides[k] is the polyline from corner k to corner k + 1 (k = 0..3, counter-clockwise).
struct QuadShape {
  bool measured = false;                  // false when a side has zero length or a corner has no direction
  std::array<double, 4> angleDeviation{}; // degrees: |angle at corner k - 90|
  double sideRatio = 1;                   // max over the two pairs of opposite sides of longer / shorter
};
QuadShape measureQuad(const std::array<std::vector<OpenMesh::Vec3d>, 4>& sides);

// Over the measured quad patches of one layout.
struct ShapeStats {
  int measured = 0;      // quad patches measured
  int unmeasured = 0;    // patches that are no quad (or have a degenerate side)
  double angleMean = 0;  // mean of angleDeviation over the corners of the measured patches
  double angleWorst = 0; // its maximum
  double ratioMean = 0;  // mean of sideRatio over the measured patches
  double ratioWorst = 1; // its maximum
  void add(const QuadShape& q);
  void finish(); // turns the sums into means
private:
  double angleSum_ = 0, ratioSum_ = 0;
};

// The patches of a solved layout (needs its geometry); patches that are no quad count as unmeasured.
ShapeStats layoutShape(const LayoutCheck& layout);

// The quad patches of a motorcycle T-layout (sides run through the T-junctions on them).
ShapeStats motorcycleShape(const Mesh& mesh, const QuadTopology& topo, const MotorcycleLayout& layout);

// Side k of quad patch `patch` of a motorcycle layout, as mesh vertices from corner k to corner k + 1.
std::vector<int> motorcycleSideVertices(const QuadTopology& topo, const MotorcyclePatch& patch, int k);

} // namespace ql
