// Safety turning areas (ALGORITHM.md 4) and their candidate separatrices with geodesic pieces (5). The pieces are
// not stored: candidatePieces generates them from the candidate's chart (X, Y, side) when they are needed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "algo/core/rational.h"
#include "algo/mesh/quad_topology.h"

namespace ql {

enum class StaSide : int8_t { None = 0, Left = 1, Right = 2 }; // None for Y = 0 (initial separatrices)

// How L_ext and L_wid are measured (ALGORITHM.md 4): as edge counts (the paper), or on the surface (beyond the paper).
enum class LengthMode : int8_t { Edges = 0, Geometric = 1 };
const char* toString(LengthMode m); // "edges", "geometric"
// Parses "edges" or "geometric" (the value of --length); throws InputError naming --length otherwise.
LengthMode parseLengthMode(const std::string& text);

// A point of the surface inside or on the boundary of one mesh face, in that face's frame
// (see QuadTopology: corner 0 at (0,0), 1 at (1,0), 2 at (1,1), 3 at (0,1)).
struct FacePoint {
  Rat u, v;
};

// One straight piece of a candidate's polyline, in order from port0's vertex to port1's vertex.
// An edge piece runs along the whole mesh halfedge `halfedge` (face = -1). A face piece runs straight
// through face `face` between two points of its boundary (possibly mesh vertices), never along an edge.
struct PolylinePiece {
  int halfedge = -1; // edge piece: the halfedge traversed, from(h) -> to(h)
  int face = -1;     // face piece: the face crossed
  FacePoint a, b;    // face piece: start and end in the face frame
  bool isEdge() const { return halfedge >= 0; }
};

// One kept STA = one candidate separatrix P_i.
struct Candidate {
  int id = -1;
  int port0 = -1, port1 = -1;         // diagonal ports (port indices); port0 is e0, whose chart (X, Y) is in;
                                      // port1 = -1 when it ends on the mesh boundary (open meshes: it covers one
                                      // port, and v1 is a regular boundary vertex, e1 its interior edge)
  int halfedge0 = -1, halfedge1 = -1; // the port halfedges e0 = v0 -> (1,0), e1 = v1 -> (X-1, Y)
  int vertex0 = -1, vertex1 = -1;     // v0 = from(e0), v1 = from(e1)
  bool endsOnBoundary() const { return port1 < 0; }
  StaSide side = StaSide::None;
  int X = 0, Y = 0;                   // corner in e0's chart: L_ext = X, L_wid = Y
  // --length geometric: L_ext and L_wid measured on the surface (the means of the STA rectangle's two sides along
  // x and along y), in thousandths of the mesh's mean edge length, rounded to integers once; -1: the edge counts X
  // and Y are the lengths.
  int64_t extMilli = -1, widMilli = -1;
  // --candidates extended or zigzag: found by the immersed rule only, not by the paper's injective sweep.
  bool immersed = false;
  // --candidates zigzag: a zig-zag separatrix (zigzag.h); its explicitPieces are its polyline, X counts its
  // advances and Y its shifts, and side is None.
  bool zigzag = false;
  // For tests and hand-made candidates only: when non-empty, these pieces are the candidate's polyline instead of
  // the geodesic generated from its chart. findCandidates leaves it empty.
  std::vector<PolylinePiece> explicitPieces;
};

// Which separatrices are candidates: the paper's STAs, whose rectangles are injective (ALGORITHM.md 4); those
// together with the STAs of immersed rectangles, which may overlap themselves; or both together with zig-zag
// separatrices, which shift sideways any number of times (beyond the paper: docs/extended_candidates.md).
enum class CandidateFamily : int8_t { Paper = 0, Extended = 1, Zigzag = 2 };
const char* toString(CandidateFamily f); // "paper", "extended", "zigzag"
// Parses "paper", "extended" or "zigzag" (the value of --candidates); throws InputError naming --candidates
// otherwise.
CandidateFamily parseCandidateFamily(const std::string& text);
// The family of the quadlayout tool (command line and viewer) when --candidates is not given: the one that gives
// the coarser layouts on the corpus (docs/extended_candidates.md, "Measured, and the default"). CandidateOptions
// itself keeps the paper's family, so that the library reads ALGORITHM.md unless asked otherwise.
constexpr CandidateFamily kToolDefaultFamily = CandidateFamily::Zigzag;
// The tool's alpha, in thousandths, when --alpha is not given: the paper's 1 for the paper's and the extended
// family, 2 for the zig-zag family, whose layouts on the corpus are coarser with it (docs/extended_candidates.md,
// "Alpha"). The library's requests keep 1.
constexpr int64_t toolDefaultAlphaMilli(CandidateFamily f) { return f == CandidateFamily::Zigzag ? 2000 : 1000; }

struct CandidateOptions {
  int maxWid = -1;           // largest L_wid swept, by both rules (-1: unlimited)
  LengthMode length = LengthMode::Edges; // Geometric: the pipeline measures the lengths (candidate_lengths.h)
  CandidateFamily family = CandidateFamily::Paper;
  // --candidates zigzag: the zig-zag paths searched from each port (its cheapest far ports), and the states one
  // port's search may settle, in multiples of the mesh's vertex count.
  int zigzagPerPort = 4;
  int zigzagStatesPerVertex = 4;
  // Threads of the zig-zag search (the ports' searches run side by side); the candidates do not depend on it.
  int threads = 1;
};

struct CandidateStats {
  int count = 0;         // candidates kept
  int wid0 = 0;          // candidates with Y = 0 (the initial separatrices)
  int widPositive = 0;   // STAs with Y >= 1 (zig-zag separatrices not included)
  int staLeft = 0;       // left STAs with Y >= 1
  int staRight = 0;      // right STAs with Y >= 1
  int droppedSelfPort = 0; // STAs dropped because e1 == e0 (a chart wrapping round onto its own port)
  int toBoundary = 0;      // candidates that end on the mesh boundary (open meshes)
  // --candidates extended only:
  int immersed = 0;           // candidates that only the immersed rule found (not the paper's injective one)
  int droppedSelfOverlap = 0; // immersed STAs dropped because their polyline shares a piece with itself
  int budgetStops = 0;        // immersed sweeps (port and side) that their budget ended
  // --candidates zigzag only:
  int zigzag = 0;               // zig-zag separatrices kept
  int zigzagDominated = 0;      // zig-zag paths dropped because an STA joins the same two ports at most as long
  int zigzagSelfOverlap = 0;    // zig-zag paths dropped because their polyline shares a piece with itself
  int zigzagBudgetStops = 0;    // ports whose zig-zag search its state budget ended
};

// Which candidates' polylines meet each mesh face, as CSR arrays (int32 to keep it small).
struct CandidateIndex {
  int numCandidates = -1;               // size of the candidate list it was built for (-1: not built)
  std::vector<int32_t> faceOffsets;     // numFaces + 1: candidates of face f are faceCandidates[faceOffsets[f]..[f+1])
  std::vector<int32_t> faceCandidates;  // ascending ids, each once per face: a face piece in f, or an edge piece
                                        // along one of f's edges
  // True when built for a list of `count` candidates on a mesh of `numFaces` faces.
  bool builtFor(int count, int numFaces) const {
    return numCandidates == count && int(faceOffsets.size()) == numFaces + 1;
  }
};

struct CandidateSet {
  std::vector<Candidate> candidates;     // ordered by id
  std::vector<std::vector<int>> ofPort;  // port index -> candidate ids touching it
  CandidateStats stats;
  CandidateIndex index;                  // built by findCandidates; stale after edits (see buildCandidateIndex)
};

// One STA as the sweep of one port and side found it (before de-duplication).
struct StaFind {
  int port0 = -1, port1 = -1;   // port1 = -1: the STA ends on the mesh boundary (open meshes, ALGORITHM.md 9)
  int halfedge1 = -1;           // e1 = v1 -> (X-1, Y) (a port, or the interior edge of a boundary vertex)
  StaSide side = StaSide::None; // the sweep's side (Left or Right, also for Y = 0)
  int X = 0, Y = 0;
};

// How a sweep narrows its rectangle: Injective (the paper, ALGORITHM.md 4) stops a row at an irregular vertex and
// at a vertex the rectangle already holds; Immersed stops it only at an irregular (or boundary) vertex, keeps only
// the STAs with Y <= X, ends the column walk when column 1 comes back to its start or no later row can hold such
// an STA, and ends the sweep once it has met more chart vertices above row 0 than the mesh has vertices
// (docs/extended_candidates.md).
enum class SweepRule : int8_t { Injective = 0, Immersed = 1 };

// Runs the STA sweep of port `port` on side `side` (Left or Right) and returns what it finds, in sweep order.
// `budgetSpent` (optional): set to whether the immersed rule's budget ended the sweep.
std::vector<StaFind> sweepPort(const QuadTopology& topo, int port, StaSide side, int maxWid = -1,
                               SweepRule rule = SweepRule::Injective, bool* budgetSpent = nullptr);

// Whether c's polyline runs twice along one mesh edge or one chord of a face (a collinear overlap with itself).
bool overlapsItself(const QuadTopology& topo, const Candidate& c);

// How many of the candidates `ids` (a selection) only the immersed rule found (--candidates extended).
int countImmersed(const CandidateSet& set, const std::vector<int>& ids);

// How many of the candidates `ids` (a selection) are zig-zag separatrices (--candidates zigzag).
int countZigzag(const CandidateSet& set, const std::vector<int>& ids);

// Sweeps every port on both sides (with --candidates extended or zigzag also by the immersed rule), keeps one
// candidate per STA, adds the zig-zag separatrices (--candidates zigzag), and builds the face index.
CandidateSet findCandidates(const QuadTopology& topo, const CandidateOptions& options = {});

// Clears `out` and fills it with the pieces of c's polyline, in order from vertex0 to vertex1: its explicitPieces
// when it has some, else the geodesic representative (0,0)->(1,0)->(X-1,Y)->(X,Y) of its chart. Throws InputError
// when c has neither explicit pieces nor a usable chart.
void candidatePieces(const QuadTopology& topo, const Candidate& c, std::vector<PolylinePiece>& out);

// The pieces of c's polyline (see above).
std::vector<PolylinePiece> candidatePieces(const QuadTopology& topo, const Candidate& c);

// Appends the pieces of c's polyline (see above) to `out`.
void appendCandidatePieces(const QuadTopology& topo, const Candidate& c, std::vector<PolylinePiece>& out);

// How many face pieces and edge pieces c's polyline has (explicit or generated), without building them.
struct PieceCounts {
  int64_t face = 0, edge = 0;
};
PieceCounts candidatePieceCounts(const Candidate& c);

// The face index of a candidate list, from its pieces (explicit or generated); e.g. after adding candidates
// by hand: set.index = buildCandidateIndex(topo, set.candidates).
CandidateIndex buildCandidateIndex(const QuadTopology& topo, const std::vector<Candidate>& candidates);

// Energy in thousandths of a candidate with the given extents.
inline int64_t candidateEnergy(int X, int Y, int64_t alphaMilli) { return 1000 * int64_t(X) + alphaMilli * int64_t(Y); }

// Energy En = L_ext + alpha L_wid in thousandths of a candidate, for alpha in thousandths (the one place where
// alpha meets a candidate; a solve computes it for its own alpha): from its measured lengths when it has them (alpha L_wid rounded half up to
// a thousandth, in integers), else from X and Y.
inline int64_t candidateEnergy(const Candidate& c, int64_t alphaMilli) {
  if (c.extMilli < 0) return candidateEnergy(c.X, c.Y, alphaMilli);
  return c.extMilli + (alphaMilli * c.widMilli + 500) / 1000;
}

// The candidate's geodesic in 3D, for display and export: v0, then the end of each piece, with
// `samplesPerPiece` points per face piece (bilinear in each face).
std::vector<OpenMesh::Vec3d> candidatePolyline3d(const Mesh& mesh, const QuadTopology& topo, const Candidate& c,
                                                 int samplesPerPiece = 1);

// 3D point of a face point (bilinear in the face's four corners).
OpenMesh::Vec3d facePointPosition(const Mesh& mesh, const QuadTopology& topo, int face, const FacePoint& p);

} // namespace ql
