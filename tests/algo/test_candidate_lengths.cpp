// `--length geometric` (ALGORITHM.md 4, beyond the paper): L_ext and L_wid measured on the surface.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <set>

#include "algo/candidates/candidate_lengths.h"
#include "algo/mesh/generators.h"
#include "algo/pipeline/pipeline.h"

using namespace ql;

namespace {

// A planar "plus" of unit cells (a 3-cell-wide cross in a 9 x 9 square) whose column i has width xs[i+1] - xs[i]
// and row j height ys[j+1] - ys[j]: an open mesh with four reflex corners (eight ports), all of it axis-aligned.
Mesh plusMesh(const std::vector<double>& xs, const std::vector<double>& ys) {
  Mesh mesh;
  std::map<std::pair<int, int>, Mesh::VertexHandle> vertex;
  auto at = [&](int i, int j) {
    auto it = vertex.find({i, j});
    if (it != vertex.end()) return it->second;
    return vertex[{i, j}] = mesh.add_vertex(Mesh::Point(xs[size_t(i)], ys[size_t(j)], 0));
  };
  for (int i = 0; i < 9; ++i)
    for (int j = 0; j < 9; ++j)
      if ((i >= 3 && i < 6) || (j >= 3 && j < 6))
        mesh.add_face(std::vector<Mesh::VertexHandle>{at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return mesh;
}

std::vector<double> uniform(int n) {
  std::vector<double> v;
  for (int i = 0; i <= n; ++i)
    v.push_back(i);
  return v;
}

} // namespace

TEST(CandidateLengths, OnEqualEdgesTheyAreTheEdgeCounts) {
  for (const Mesh& m : {makeSubdividedCube(4), plusMesh(uniform(9), uniform(9))}) {
    auto mesh = std::make_shared<Mesh>(m);
    CandidateOptions geometric;
    geometric.length = LengthMode::Geometric;
    LayoutPipeline edges(mesh), measured(mesh, geometric);
    ASSERT_EQ(edges.candidates().candidates.size(), measured.candidates().candidates.size());
    ASSERT_FALSE(edges.candidates().candidates.empty());
    EXPECT_EQ(measured.lengthMode(), LengthMode::Geometric);
    for (size_t i = 0; i < edges.candidates().candidates.size(); ++i) {
      const Candidate& e = edges.candidates().candidates[i];
      const Candidate& g = measured.candidates().candidates[i];
      EXPECT_EQ(e.extMilli, -1);
      EXPECT_EQ(g.extMilli, 1000 * g.X) << "candidate " << i;
      EXPECT_EQ(g.widMilli, 1000 * g.Y) << "candidate " << i;
      EXPECT_EQ(candidateEnergy(g, 1000), candidateEnergy(e, 1000)) << "candidate " << i;
    }
  }
}

// On an axis-aligned planar grid of uneven columns and rows every STA rectangle is an axis-aligned box: its L_ext is
// the distance from v0 to v1 along e0 and its L_wid the distance across, read here off the two vertices alone.
TEST(CandidateLengths, OnAnUnevenPlanarGridTheyAreTheRectangleSides) {
  const std::vector<double> xs{0, 1, 3, 3.5, 4, 6, 7.25, 8, 11, 12};
  const std::vector<double> ys{0, 2, 2.5, 4, 5, 5.5, 8, 9, 9.75, 10.5};
  auto mesh = std::make_shared<Mesh>(plusMesh(xs, ys));
  CandidateOptions geometric;
  geometric.length = LengthMode::Geometric;
  LayoutPipeline pl(mesh, geometric);
  const double unit = meanEdgeLength(*mesh);
  int wide = 0;
  for (const Candidate& c : pl.candidates().candidates) {
    const Mesh::Point p0 = mesh->point(Mesh::VertexHandle(c.vertex0)), p1 = mesh->point(Mesh::VertexHandle(c.vertex1));
    const Mesh::Point w = mesh->point(mesh->to_vertex_handle(Mesh::HalfedgeHandle(c.halfedge0)));
    const Mesh::Point dir = (w - p0).normalized();
    const Mesh::Point d = p1 - p0;
    const double along = std::abs(d | dir), across = (d - dir * (d | dir)).norm();
    EXPECT_NEAR(double(c.extMilli), 1000 * along / unit, 0.5 + 1e-6) << "candidate " << c.id;
    EXPECT_NEAR(double(c.widMilli), 1000 * across / unit, 0.5 + 1e-6) << "candidate " << c.id;
    EXPECT_EQ(candidateEnergy(c, 1000), c.extMilli + c.widMilli); // alpha = 1
    wide += c.Y > 0;
  }
  EXPECT_GT(wide, 0);
  // Both solvers find one optimum, and it differs from the edge-count one's weights.
  SolverOptions bnb, glpk;
  bnb.timeLimitSeconds = glpk.timeLimitSeconds = 30;
  glpk.method = SolverMethod::GlpkNoGood;
  LayoutSolution a = pl.solve(2500, bnb), b = pl.solve(2500, glpk);
  ASSERT_EQ(a.solver.status, SolverStatus::Optimal) << a.solver.failure;
  ASSERT_EQ(b.solver.status, SolverStatus::Optimal) << b.solver.failure;
  EXPECT_EQ(a.solver.energy, b.solver.energy);
  int64_t sum = 0;
  for (int id : a.solver.best)
    sum += candidateEnergy(pl.candidates().candidates[size_t(id)], 2500);
  EXPECT_EQ(sum, a.solver.energy);
  ASSERT_NE(a.best(), nullptr);
  EXPECT_TRUE(a.best()->valid);
}

TEST(CandidateLengths, AlphaRoundsTheWidthTermHalfUp) {
  Candidate c;
  c.X = 3;
  c.Y = 2;
  EXPECT_EQ(candidateEnergy(c, 1500), 3000 + 3000);
  c.extMilli = 2999;
  c.widMilli = 1001;
  EXPECT_EQ(candidateEnergy(c, 1000), 4000);
  EXPECT_EQ(candidateEnergy(c, 1500), 2999 + 1502); // 1501.5 rounds up
  EXPECT_EQ(candidateEnergy(c, 1499), 2999 + 1500); // 1500.499 rounds down
  EXPECT_EQ(parseLengthMode("geometric"), LengthMode::Geometric);
  EXPECT_EQ(parseLengthMode("edges"), LengthMode::Edges);
  EXPECT_THROW(parseLengthMode("metres"), InputError);
}

// A vertex at 1e300 makes its edges' lengths overflow to infinity: the measured lengths would all be 0 or NaN, so
// the pipeline rejects the mesh with one line naming an edge; counted in edges the same mesh is laid out.
TEST(CandidateLengths, OverflowingEdgeLengthsAreAnInputError) {
  auto mesh = std::make_shared<Mesh>(makeSubdividedCube(2));
  mesh->set_point(Mesh::VertexHandle(0), Mesh::Point(1e300, 0, 0));
  CandidateOptions geometric;
  geometric.length = LengthMode::Geometric;
  try {
    LayoutPipeline measured(mesh, geometric);
    ADD_FAILURE() << "a mesh with an edge of infinite length was measured";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    EXPECT_NE(message.find("vertex 0"), std::string::npos) << message;
    EXPECT_NE(message.find("too long to measure"), std::string::npos) << message;
  }
  EXPECT_NO_THROW(LayoutPipeline edges(mesh));
  // Finite but large coordinates are measured: the lengths scale away.
  auto large = std::make_shared<Mesh>(makeSubdividedCube(2));
  for (auto v : large->vertices())
    large->set_point(v, large->point(v) * 1e100);
  LayoutPipeline measured(large, geometric);
  for (const Candidate& c : measured.candidates().candidates)
    EXPECT_EQ(c.extMilli, 1000 * c.X) << "candidate " << c.id;
}
