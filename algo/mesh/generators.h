// Procedural quad meshes (all quads, oriented outward, one component; all closed but the zigzag) for tests,
// benchmarks and demos.
#pragma once
#include "algo/mesh/mesh.h"

namespace ql {

// A cube of side 2 centred at the origin, each face split n x n (n >= 1): 6n^2 quads, 6n^2 + 2 vertices,
// eight valence-3 corners (24 ports, 12 initial separatrices, N1 = 6).
Mesh makeSubdividedCube(int n);

// makeSubdividedCube(n) with n = round(sqrt(targetQuads / 6)), at least 1 (n = 408 gives about one million quads).
Mesh makeLargeCube(int targetQuads);

struct TorusOptions {
  int ringSegments = 48;    // quads around the torus' central axis (>= 4 * defectPairs, >= 6)
  int tubeSegments = 24;    // quads around the tube (>= 5 * defectPairs, >= 6)
  int defectPairs = 4;      // edge rotations; each one makes two valence-3 and two valence-5 vertices
  double majorRadius = 1.0; // distance from the axis to the centre of the tube
  double minorRadius = 0.4; // radius of the tube
};

// A ringSegments x tubeSegments quad grid on a torus (genus 1) with defectPairs edge rotations placed on a
// diagonal, so that no two rotations share a grid row or column: rotation k turns the edge shared by two quads of
// one column into the other diagonal of the hexagon they form, which makes a valence-3 pair (the old edge's ends)
// and a valence-5 pair (the new edge's ends). Vertex positions are relaxed on the torus around the defects.
Mesh makeTorusWithDefects(const TorusOptions& options = {});

struct SpiralBlobOptions {
  int n = 12;           // cube subdivision per face (3..400): 6 n^2 quads
  int twist = 1;        // columns by which the upper half of the side belt is shifted (0 < twist < 4n)
  double squash = 0.75; // z scale of the final ellipsoid-like shape (x and y keep radius 1)
};

// A genus-0 blob: a subdivided cube whose side belt (the 4n x n ring of quads around the z axis) is cut along its
// middle vertex ring and glued back shifted by `twist` columns. Every vertex keeps its valence (eight valence-3
// corners, the rest valence 4), but the vertical grid lines become helices, so the initial separatrices wind
// around the blob many times and the base complex has far more patches than the cube's six (with
// gcd(n, twist) = 1, N1 = 2 n (n + 2), e.g. 336 patches for the default n = 12). Positions: the cube
// projected to the unit sphere, the upper part turned by the twist, relaxed on the sphere, then squashed in z.
Mesh makeSpiralBlob(const SpiralBlobOptions& options = {});

struct ZigzagOptions {
  int steps = 3; // horizontal bars (2..8)
  int width = 3; // quads across a bar (1..40)
};

// A flat open staircase of `steps` horizontal bars, each 2 width x width quads, bar s + 1 resting on the right half
// of bar s through a width x width connector (z = 0, centred at the origin, about 2 units across). Each connector
// can be cut off its lower or its upper bar at the same energy, so the optimum has 2^(steps - 1) equal-energy
// layouts (measured for steps 2..4): a mesh to browse ties on.
Mesh makeZigzag(const ZigzagOptions& options = {});

} // namespace ql
