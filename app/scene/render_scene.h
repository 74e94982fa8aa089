// Turns the pipeline's stages into what the engine draws (colours per face, lines, arrows, points).
// Pure CPU and GL-free: the viewer's worker thread builds scenes, the main thread only uploads them.
#pragma once
#include <string>
#include <vector>

#include "algo/pipeline/pipeline.h"
#include "engine/scene.h"

namespace ql {

// The stages of ALGORITHM.md 8, in navigator order, then the motorcycle T-layout (docs/motorcycle.md), a reference
// that needs no solve.
enum class Stage : int { Mesh = 0, Ports, Initial, Sta, Candidates, Steps, Layout, Ties, Motorcycle };
constexpr int kStageCount = 9;

// "mesh", "ports", "initial", "sta", "candidates", "steps", "layout", "ties", "motorcycle".
const char* stageName(Stage s);
// A longer title for the navigator ("Initial separatrices (N1)").
const char* stageTitle(Stage s);
// Parses a stage name; false when unknown.
bool parseStage(const std::string& text, Stage* out);
// True for the stages that need a solution (steps, layout, ties).
inline bool stageNeedsSolution(Stage s) {
  return s == Stage::Steps || s == Stage::Layout || s == Stage::Ties;
}

// Which stage to show and its sub-selection.
struct StageView {
  Stage stage = Stage::Mesh;
  int port = 0;               // sta: the picked port
  int candidate = -1;         // sta: show only this STA of the port (-1: all of them)
  int step = -1;              // steps: the solver step (-1: the last one)
  int tie = 0;                // ties: which equal-optimal layout (0: the optimum)
  int64_t alphaMilli = 1000;  // candidates: energies En = X + alpha Y for the colours (thousandths)
  std::vector<int> forcedIn;  // candidates fixed in by the user (drawn green from the candidates stage on)
  std::vector<int> forcedOut; // candidates fixed out (drawn red)
  bool greyed = false;        // steps, layout, ties: the solution shown is the last valid one, kept greyed while the
                              // current fixings leave no layout
};

// Sizes in pixels at the screenshot reference height (720 px), colours straight RGBA.
struct FigureStyle {
  float separatrixWidth = 3.2f; // layout arcs and initial separatrices
  float geodesicWidth = 3.0f;   // STA geodesics
  float candidateWidth = 1.3f;  // all candidates
  float portWidth = 2.2f;       // port arrows
  float irregularRadius = 4.6f; // irregular vertices
  float crossingRadius = 2.8f;  // crossing nodes
  glm::vec4 surfaceColor{0.87f, 0.87f, 0.89f, 1.0f};
  glm::vec4 separatrixColor{0.11f, 0.12f, 0.16f, 1.0f};
  bool showIrregular = true; // irregular vertices in every stage
};

// Per-mesh data built once: the surface (4 vertices per face, face f at 4f..4f+3) and face neighbours.
struct MeshDisplay {
  SurfaceGeometry geometry;
  std::vector<float> packedVertices; // geometry packed for upload (packSurfaceVertices), built off the UI thread
  std::vector<std::vector<int>> faceNeighbors; // faces across each edge
  float meanEdgeLength = 1;
};

// Builds the surface of a quad mesh (smooth area-weighted normals, each quad split along its shorter diagonal).
MeshDisplay buildMeshDisplay(const Mesh& mesh, const QuadTopology& topo);

// Faces of the rectangle of an STA (chart cells 0 <= i < X, 0 <= j < Y of the candidate's port0 chart).
std::vector<int> staRectangleFaces(const QuadTopology& topo, const Candidate& c);

// One stage, ready to upload.
struct StageScene {
  std::vector<uint32_t> vertexColors; // per surface vertex; alpha 0 on the faces that `pieces` replaces
  SurfaceGeometry pieces;             // the cut faces of a layout, split exactly along its arcs (may be empty)
  std::vector<uint32_t> pieceColors;  // per vertex of `pieces`
  Overlay overlay;
  std::string caption; // one line: what is shown, with counts
};

// Builds the scene of `view` (the fixings drawn in every stage but the motorcycle one). `solution` may be null for
// the stages before steps. Throws InputError when the port, step or tie is out of range or the stage needs a
// solution that is missing.
StageScene buildStageScene(const LayoutPipeline& pipeline, const MeshDisplay& display, const LayoutSolution* solution,
                           const StageView& view, const FigureStyle& style = FigureStyle());

} // namespace ql
