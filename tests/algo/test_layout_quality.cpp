// Quality measures (algo/layout_quality.h): the lower bound on generated meshes where it follows from Euler's
// formula by hand, and the shape measure on flat grids whose angles and side ratios are known in closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "algo/candidates/motorcycle.h"
#include "algo/mesh/generators.h"
#include "algo/output/layout_quality.h"
#include "algo/pipeline/pipeline.h"
#include "polyominoes.h"

using namespace ql;
using qltest::Cell;
using qltest::gridMesh;
using qltest::rectangle;

namespace {

// Two meshes side by side in one (two components).
Mesh joined(const Mesh& a, const Mesh& b) {
  Mesh out = a;
  std::vector<Mesh::VertexHandle> map;
  for (auto v : b.vertices())
    map.push_back(out.add_vertex(b.point(v) + Mesh::Point(10, 0, 0)));
  for (auto f : b.faces()) {
    std::vector<Mesh::VertexHandle> vs;
    for (auto v : b.fv_range(f))
      vs.push_back(map[v.idx()]);
    out.add_face(vs);
  }
  return out;
}

// The single patch of a grid without ports (a rectangle of w x h cells), after moving its points.
ShapeStats gridShape(int w, int h, const std::function<Mesh::Point(const Mesh::Point&)>& move) {
  Mesh mesh = gridMesh(rectangle(w, h));
  for (auto v : mesh.vertices())
    mesh.set_point(v, move(mesh.point(v)));
  const QuadTopology t = buildQuadTopology(mesh);
  const MotorcycleLayout l = traceMotorcycles(t);
  EXPECT_EQ(l.numPatches(), 1);
  EXPECT_EQ(l.numQuadPatches(), 1);
  return motorcycleShape(mesh, t, l);
}

} // namespace

TEST(LayoutQuality, LowerBoundOnGeneratedMeshes) {
  // Closed: irregular - chi. Cube: 8 corners, chi 2. Torus: 4 pairs of rotations, 16 irregular, chi 0.
  EXPECT_EQ(layoutLowerBound(buildQuadTopology(makeSubdividedCube(3))), 6);
  EXPECT_EQ(layoutLowerBound(buildQuadTopology(makeTorusWithDefects())), 16);
  TorusOptions two;
  two.defectPairs = 2;
  EXPECT_EQ(layoutLowerBound(buildQuadTopology(makeTorusWithDefects(two))), 8);
  // Open: I + ceil(B / 2) - chi. Rectangle: 4 corners -> 1. Plus sign (8 convex corners, 4 reflex): 6 - 1 = 5,
  // the centre and its four arms. L (5 convex, 1 reflex): 3 - 1 = 2.
  EXPECT_EQ(layoutLowerBound(buildQuadTopology(gridMesh(rectangle(5, 3)))), 1);
  std::set<Cell> plus;
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      if ((i >= 3 && i < 6) || (j >= 3 && j < 6)) plus.insert({i, j});
  EXPECT_EQ(layoutLowerBound(buildQuadTopology(gridMesh(plus))), 5);
  std::set<Cell> ell = rectangle(4, 4);
  for (int i = 2; i < 4; ++i)
    for (int j = 2; j < 4; ++j)
      ell.erase({i, j});
  EXPECT_EQ(layoutLowerBound(buildQuadTopology(gridMesh(ell))), 2);
  // Components add up: cube (6) + plus (5).
  EXPECT_EQ(layoutLowerBound(buildQuadTopology(joined(makeSubdividedCube(2), gridMesh(plus)))), 11);
  // The motorcycle layout of the cube reaches it.
  EXPECT_EQ(traceMotorcycles(buildQuadTopology(makeSubdividedCube(4))).numPatches(), 6);
}

TEST(LayoutQuality, FlatSquareGridIsPerfect) {
  const ShapeStats s = gridShape(5, 5, [](const Mesh::Point& p) { return p; });
  EXPECT_EQ(s.measured, 1);
  EXPECT_NEAR(s.angleMean, 0.0, 1e-9);
  EXPECT_NEAR(s.angleWorst, 0.0, 1e-9);
  EXPECT_NEAR(s.ratioMean, 1.0, 1e-12);
  EXPECT_NEAR(s.ratioWorst, 1.0, 1e-12);
  // A 6 x 3 rectangle: right angles, opposite sides equal.
  const ShapeStats r = gridShape(6, 3, [](const Mesh::Point& p) { return p; });
  EXPECT_NEAR(r.angleWorst, 0.0, 1e-9);
  EXPECT_NEAR(r.ratioWorst, 1.0, 1e-12);
}

TEST(LayoutQuality, ShearedGridShowsItsAngle) {
  // x += s y: a parallelogram. Every corner is off 90 degrees by atan(s); opposite sides stay equal.
  const double s = 0.5, expected = std::atan(s) * 180.0 / M_PI;
  const ShapeStats q = gridShape(4, 4, [&](const Mesh::Point& p) { return Mesh::Point(p[0] + s * p[1], p[1], 0); });
  EXPECT_EQ(q.measured, 1);
  EXPECT_NEAR(q.angleMean, expected, 1e-9);
  EXPECT_NEAR(q.angleWorst, expected, 1e-9);
  EXPECT_NEAR(q.ratioWorst, 1.0, 1e-12);
  // x *= 1 + t y on a 4 x 4 grid: the top side is 1 + 4t times the bottom (t = 1/8: 1.5); the right side has
  // length sqrt(16 t^2 + 1) times the left, less than 1.5.
  const double t = 0.125;
  const ShapeStats z =
      gridShape(4, 4, [&](const Mesh::Point& p) { return Mesh::Point(p[0] * (1 + t * p[1]), p[1], 0); });
  EXPECT_NEAR(z.ratioWorst, 1.5, 1e-12);
  EXPECT_NEAR(z.ratioMean, 1.5, 1e-12);
  // corners (0,0) and (0,4) stay right angles; the two on the right are off by atan(4 t) = atan(1/2)
  EXPECT_NEAR(z.angleWorst, std::atan(0.5) * 180.0 / M_PI, 1e-9);
  EXPECT_NEAR(z.angleMean, std::atan(0.5) * 180.0 / M_PI / 2, 1e-9);
}

TEST(LayoutQuality, SolvedCubeHasSquarePatches) {
  LayoutPipeline pl(std::make_shared<const Mesh>(makeSubdividedCube(3)));
  SolverOptions o;
  const LayoutSolution sol = pl.solve(1000, o);
  ASSERT_TRUE(sol.best());
  const ShapeStats s = layoutShape(*sol.best());
  EXPECT_EQ(s.measured, 6);
  EXPECT_EQ(s.unmeasured, 0);
  EXPECT_NEAR(s.angleWorst, 0.0, 1e-9);
  EXPECT_NEAR(s.ratioWorst, 1.0, 1e-12);
}
