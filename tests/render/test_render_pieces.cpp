// Exact patch colours in the layout stages: the faces an arc crosses are drawn as their pieces (not as one colour),
// the pieces on the two sides of an arc get different colours, and the golden comparison tells the exact colours
// from one colour per face. The scene is built in world space, so this holds at every image size.
#include <gtest/gtest.h>

#include <set>

#include "algo/mesh/generators.h"
#include "engine/camera.h"
#include "engine/image.h"
#include "tests/render/render_fixture.h"

namespace {

// Checks the layout scene of `sel` (the view's layout): returns the number of arc sides checked.
int checkLayoutScene(const std::string& name, const ql::LayoutPipeline& pl, const ql::MeshDisplay& display,
                     const ql::LayoutSolution& sol, const ql::StageView& view, const std::vector<int>& sel) {
  const ql::StageScene scene = ql::buildStageScene(pl, display, &sol, view);
  const ql::LayoutCheck check = pl.arrangement(sel, true, true);
  // Every face that a selected polyline crosses (a face piece of a candidate) is hidden and drawn as pieces.
  std::set<int> crossed;
  for (int id : sel)
    for (const ql::PolylinePiece& p : ql::candidatePieces(pl.topology(), pl.candidates().candidates[size_t(id)]))
      if (p.face >= 0) crossed.insert(p.face);
  EXPECT_FALSE(crossed.empty()) << name;
  std::set<int> pieceFaces;
  for (const ql::FacePiece& p : check.pieces)
    pieceFaces.insert(p.face);
  EXPECT_EQ(pieceFaces, crossed) << name;
  for (int f = 0; f < pl.topology().numFaces; ++f) {
    const bool hidden = ql::unpackColor(scene.vertexColors[size_t(f) * 4]).a == 0;
    EXPECT_EQ(hidden, crossed.count(f) == 1) << name << ": face " << f;
  }
  // The pieces in the scene: one colour per piece, in the arrangement's order.
  size_t vertex = 0;
  std::vector<uint32_t> color;
  for (const ql::FacePiece& p : check.pieces) {
    EXPECT_LE(vertex + p.corners.size(), scene.pieceColors.size()) << name;
    if (vertex + p.corners.size() > scene.pieceColors.size()) return 0;
    for (size_t k = 1; k < p.corners.size(); ++k)
      EXPECT_EQ(scene.pieceColors[vertex + k], scene.pieceColors[vertex]) << name;
    color.push_back(scene.pieceColors[vertex]);
    vertex += p.corners.size();
  }
  EXPECT_EQ(vertex, scene.pieces.positions.size()) << name;
  // Across an arc inside a face the colour changes: the piece left of dart d and the one left of d ^ 1 differ (in a
  // layout; an invalid step may have one region on both sides of an arc, and shows its bad patches all in red).
  int sides = 0;
  for (size_t i = 0; i < check.pieces.size(); ++i)
    for (size_t j = i + 1; j < check.pieces.size() && check.pieces[j].face == check.pieces[i].face; ++j)
      for (int d : check.pieces[i].sideDart)
        for (int e : check.pieces[j].sideDart)
          if (d >= 0 && e == (d ^ 1) && check.valid) {
            ++sides;
            EXPECT_NE(color[i], color[j]) << name << ": pieces " << i << " and " << j << " of face "
                                          << check.pieces[i].face << " across arc " << d / 2;
          }
  return sides;
}

} // namespace

TEST(PatchColours, LayoutColoursNeverCrossAnArc) {
  struct Case {
    std::string name;
    std::shared_ptr<const ql::Mesh> mesh;
  };
  std::vector<Case> cases = {{"gen:torus", std::make_shared<const ql::Mesh>(ql::makeTorusWithDefects())}};
  for (const Case& c : cases) {
    ql::LayoutPipeline pl(c.mesh);
    const ql::MeshDisplay display = ql::buildMeshDisplay(pl.mesh(), pl.topology());
    ql::SolverOptions o;
    o.recordSteps = true;
    o.maxTies = 2;
    const ql::LayoutSolution sol = pl.solve(1000, o);
    ASSERT_FALSE(sol.solver.best.empty()) << c.name;
    ql::StageView v;
    v.stage = ql::Stage::Layout;
    EXPECT_GT(checkLayoutScene(c.name, pl, display, sol, v, sol.solver.best), 0) << c.name;
    v.stage = ql::Stage::Steps;
    v.step = int(sol.solver.steps.size()) - 1;
    const ql::SolverStep& last = sol.solver.steps.back();
    if (!last.fractional) checkLayoutScene(c.name + " last step", pl, display, sol, v, last.selection);
  }
}

// One colour per face (the staircase) is not what the torus layout golden shows: the comparison notices it.
TEST(GoldenComparison, OneColourPerFaceIsDetected) {
  QL_REQUIRE_RENDERER();
  auto& torus = qlrender::testMesh("torus");
  ql::StageView v;
  v.stage = ql::Stage::Layout;
  const ql::Image exact = qlrender::renderStage(torus, v); // builds the solution
  ql::StageScene scene = ql::buildStageScene(*torus.pipeline, torus.display, torus.solution.get(), v);
  ASSERT_FALSE(scene.pieces.positions.empty());
  for (uint32_t& c : scene.vertexColors)
    c |= 0xff000000u; // the cut faces shown whole again, in their label's colour
  scene.pieces = ql::SurfaceGeometry();
  scene.pieceColors.clear();
  ql::ScreenshotOptions shot;
  shot.width = 160;
  shot.height = 120;
  shot.supersample = 2;
  const ql::Camera camera = ql::defaultCamera(torus.display, 1, 160.0f / 120.0f);
  const ql::Image perFace = qlrender::sharedRenderer()->render(torus.display, scene, camera, ql::DrawStyle(), shot);
  const auto same = qlrender::compareWithGolden(exact, perFace);
  EXPECT_FALSE(same.match) << same.message;
  EXPECT_GT(same.comparison.differingPixels, 0);
}
