// Tests of the procedural meshes: validity, topology, valences, ports and the base complex size N1,
// all counted here from the mesh itself.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <vector>

#include "algo/core/error.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/pipeline/pipeline.h"

namespace {

using ql::Mesh;

// Number of vertices per valence, counted from the edge list.
std::map<int, int> valenceHistogram(const Mesh& mesh) {
  std::vector<int> valence(mesh.n_vertices(), 0);
  for (auto e : mesh.edges()) {
    ++valence[mesh.from_vertex_handle(mesh.halfedge_handle(e, 0)).idx()];
    ++valence[mesh.to_vertex_handle(mesh.halfedge_handle(e, 0)).idx()];
  }
  std::map<int, int> histogram;
  for (int v : valence)
    ++histogram[v];
  return histogram;
}

int euler(const Mesh& mesh) {
  return static_cast<int>(mesh.n_vertices()) - static_cast<int>(mesh.n_edges()) + static_cast<int>(mesh.n_faces());
}

bool irregular(const Mesh& mesh, Mesh::VertexHandle v) {
  return mesh.valence(v) != 4;
}

// Outgoing halfedges of irregular vertices.
std::vector<Mesh::HalfedgeHandle> ports(const Mesh& mesh) {
  std::vector<Mesh::HalfedgeHandle> out;
  for (auto v : mesh.vertices())
    if (irregular(mesh, v))
      for (auto h : mesh.voh_range(v))
        out.push_back(h);
  return out;
}

// Patches of the base complex: faces flooded across edges that no initial separatrix uses.
// A separatrix walks from a port with straight(h) = next(opp(next(h))) until it reaches an irregular vertex.
int baseComplexPatches(const Mesh& mesh) {
  std::vector<char> cut(mesh.n_edges(), 0);
  for (Mesh::HalfedgeHandle h : ports(mesh)) {
    size_t steps = 0;
    while (true) {
      cut[mesh.edge_handle(h).idx()] = 1;
      if (irregular(mesh, mesh.to_vertex_handle(h))) break;
      h = mesh.next_halfedge_handle(mesh.opposite_halfedge_handle(mesh.next_halfedge_handle(h)));
      if (++steps > mesh.n_halfedges()) {
        ADD_FAILURE() << "a separatrix walk did not end";
        return -1;
      }
    }
  }
  std::vector<int> patch(mesh.n_faces(), -1);
  int patches = 0;
  for (auto f0 : mesh.faces()) {
    if (patch[f0.idx()] >= 0) continue;
    std::vector<Mesh::FaceHandle> stack{f0};
    patch[f0.idx()] = patches;
    while (!stack.empty()) {
      const Mesh::FaceHandle f = stack.back();
      stack.pop_back();
      for (auto h : mesh.fh_range(f)) {
        if (cut[mesh.edge_handle(h).idx()]) continue;
        const Mesh::FaceHandle g = mesh.opposite_face_handle(h);
        if (g.is_valid() && patch[g.idx()] < 0) {
          patch[g.idx()] = patches;
          stack.push_back(g);
        }
      }
    }
    ++patches;
  }
  return patches;
}

// Every corner turns left as seen from the outward direction given for the face: the quad is not degenerate,
// not folded, and oriented outward.
template <class Outward> void expectCornersTurnOutward(const Mesh& mesh, Outward outward) {
  int bad = 0;
  for (auto f : mesh.faces()) {
    std::vector<OpenMesh::Vec3d> p;
    for (auto v : mesh.fv_range(f))
      p.push_back(mesh.point(v));
    OpenMesh::Vec3d centre = (p[0] + p[1] + p[2] + p[3]) / 4.0;
    const OpenMesh::Vec3d out = outward(centre);
    for (int k = 0; k < 4; ++k) {
      const OpenMesh::Vec3d turn = OpenMesh::cross(p[(k + 1) % 4] - p[k], p[(k + 3) % 4] - p[k]);
      if (!(OpenMesh::dot(turn, out) > 0)) ++bad;
    }
  }
  EXPECT_EQ(bad, 0) << "corners that are degenerate or turn inwards";
}

TEST(Generators, SubdividedCubeIsValidWithEightValenceThreeCorners) {
  for (int n : {1, 2, 3, 4, 7}) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const Mesh mesh = ql::makeSubdividedCube(n);
    EXPECT_NO_THROW(ql::validateQuadMesh(mesh, "cube"));
    EXPECT_EQ(mesh.n_faces(), static_cast<size_t>(6 * n * n));
    EXPECT_EQ(mesh.n_vertices(), static_cast<size_t>(6 * n * n + 2));
    EXPECT_EQ(euler(mesh), 2);
    std::map<int, int> expected{{3, 8}};
    if (n > 1) expected[4] = 6 * n * n - 6;
    EXPECT_EQ(valenceHistogram(mesh), expected);
    EXPECT_EQ(ports(mesh).size(), 24u);
    EXPECT_EQ(baseComplexPatches(mesh), 6);
    expectCornersTurnOutward(mesh, [](const OpenMesh::Vec3d& c) { return c; });
  }
}

TEST(Generators, SubdividedCubeHasSideTwoCentredAtOrigin) {
  const Mesh mesh = ql::makeSubdividedCube(3);
  OpenMesh::Vec3d lo(1e9, 1e9, 1e9), hi(-1e9, -1e9, -1e9);
  for (auto v : mesh.vertices()) {
    lo.minimize(mesh.point(v));
    hi.maximize(mesh.point(v));
  }
  EXPECT_EQ(lo, OpenMesh::Vec3d(-1, -1, -1));
  EXPECT_EQ(hi, OpenMesh::Vec3d(1, 1, 1));
}

TEST(Generators, SubdividedCubeRejectsBadSize) {
  EXPECT_THROW(ql::makeSubdividedCube(0), ql::InputError);
  EXPECT_THROW(ql::makeSubdividedCube(-3), ql::InputError);
}

TEST(Generators, LargeCubeRoundsToNearestSubdivision) {
  EXPECT_EQ(ql::makeLargeCube(6 * 20 * 20 + 30).n_faces(), static_cast<size_t>(6 * 20 * 20));
  EXPECT_EQ(ql::makeLargeCube(0).n_faces(), 6u);
}

TEST(Generators, TorusWithDefectsHasGenusOneAndDefectPairs) {
  const ql::TorusOptions options;
  const Mesh mesh = ql::makeTorusWithDefects(options);
  EXPECT_NO_THROW(ql::validateQuadMesh(mesh, "torus"));
  const int quads = options.ringSegments * options.tubeSegments;
  EXPECT_EQ(mesh.n_faces(), static_cast<size_t>(quads));
  EXPECT_EQ(euler(mesh), 0);
  const int k = options.defectPairs;
  EXPECT_EQ(valenceHistogram(mesh), (std::map<int, int>{{3, 2 * k}, {4, quads - 4 * k}, {5, 2 * k}}));
  // Outward from the tube's centre circle in the xy-plane.
  const double R = options.majorRadius;
  expectCornersTurnOutward(mesh, [R](const OpenMesh::Vec3d& c) {
    const double rho = std::hypot(c[0], c[1]);
    return c - OpenMesh::Vec3d(R * c[0] / rho, R * c[1] / rho, 0);
  });
}

TEST(Generators, TorusDefectsFormSeparatedGroupsOfTwoThreesAndTwoFives) {
  // Irregular vertices within two edges of each other belong to one edge rotation.
  const ql::TorusOptions options;
  const Mesh mesh = ql::makeTorusWithDefects(options);
  std::vector<int> group(mesh.n_vertices(), -1);
  std::vector<std::map<int, int>> groups;
  for (auto v0 : mesh.vertices()) {
    if (!irregular(mesh, v0) || group[v0.idx()] >= 0) continue;
    groups.emplace_back();
    std::vector<Mesh::VertexHandle> stack{v0};
    group[v0.idx()] = static_cast<int>(groups.size()) - 1;
    while (!stack.empty()) {
      const Mesh::VertexHandle v = stack.back();
      stack.pop_back();
      ++groups.back()[static_cast<int>(mesh.valence(v))];
      for (auto w : mesh.vv_range(v))
        for (auto x : mesh.vv_range(w))
          for (Mesh::VertexHandle y : {Mesh::VertexHandle(w), Mesh::VertexHandle(x)})
            if (irregular(mesh, y) && group[y.idx()] < 0) {
              group[y.idx()] = group[v0.idx()];
              stack.push_back(y);
            }
    }
  }
  ASSERT_EQ(groups.size(), static_cast<size_t>(options.defectPairs));
  for (const auto& g : groups)
    EXPECT_EQ(g, (std::map<int, int>{{3, 2}, {5, 2}}));
}

TEST(Generators, TorusWithoutDefectsIsRegular) {
  ql::TorusOptions options;
  options.defectPairs = 0;
  const Mesh mesh = ql::makeTorusWithDefects(options);
  EXPECT_NO_THROW(ql::validateQuadMesh(mesh, "torus"));
  EXPECT_EQ(valenceHistogram(mesh), (std::map<int, int>{{4, 48 * 24}}));
}

TEST(Generators, TorusRejectsTooSmallGrid) {
  ql::TorusOptions options;
  options.ringSegments = 8;
  EXPECT_THROW(ql::makeTorusWithDefects(options), ql::InputError);
}

TEST(Generators, SpiralBlobHasManyMorePatchesThanIrregularVertices) {
  const Mesh mesh = ql::makeSpiralBlob();
  EXPECT_NO_THROW(ql::validateQuadMesh(mesh, "blob"));
  EXPECT_EQ(euler(mesh), 2);
  const int quads = static_cast<int>(mesh.n_faces());
  EXPECT_LE(quads, 5000);
  EXPECT_EQ(valenceHistogram(mesh), (std::map<int, int>{{3, 8}, {4, static_cast<int>(mesh.n_vertices()) - 8}}));
  const int patches = baseComplexPatches(mesh);
  RecordProperty("N1", patches);
  EXPECT_GE(patches, 20 * 8);
  expectCornersTurnOutward(mesh, [](const OpenMesh::Vec3d& c) { return c; });
}

TEST(Generators, SpiralBlobRejectsBadOptions) {
  ql::SpiralBlobOptions options;
  options.twist = 0;
  EXPECT_THROW(ql::makeSpiralBlob(options), ql::InputError);
  options.twist = 1;
  options.n = 2;
  EXPECT_THROW(ql::makeSpiralBlob(options), ql::InputError);
}

// The zigzag is there to browse ties: each of its steps - 1 connectors goes with its lower or its upper bar at the
// same energy, so the optimum has 2^(steps - 1) layouts, all different, all of one energy.
TEST(Generators, ZigzagHasTwoToTheConnectorsEqualEnergyLayouts) {
  for (int steps : {2, 3, 4}) {
    ql::ZigzagOptions o;
    o.steps = steps;
    const Mesh mesh = ql::makeZigzag(o);
    EXPECT_NO_THROW(ql::validateQuadMesh(mesh, "zigzag"));
    EXPECT_EQ(euler(mesh), 1);
    EXPECT_EQ(static_cast<int>(mesh.n_faces()), (3 * steps - 1) * o.width * o.width);
    ql::LayoutPipeline pl(std::make_shared<Mesh>(mesh));
    ql::SolverOptions so;
    so.maxTies = 16;
    const ql::LayoutSolution sol = pl.solve(1000, so);
    ASSERT_EQ(sol.solver.status, ql::SolverStatus::Optimal) << steps;
    ASSERT_EQ(sol.solver.ties.size(), size_t(1) << (steps - 1)) << steps;
    for (size_t k = 0; k < sol.ties.size(); ++k) {
      EXPECT_TRUE(sol.ties[k].valid) << steps << " tie " << k;
      for (size_t j = 0; j < k; ++j)
        EXPECT_NE(sol.solver.ties[j], sol.solver.ties[k]) << steps;
    }
  }
}

TEST(Generators, ZigzagRejectsBadOptions) {
  ql::ZigzagOptions o;
  o.steps = 1;
  EXPECT_THROW(ql::makeZigzag(o), ql::InputError);
  o.steps = 3;
  o.width = 0;
  EXPECT_THROW(ql::makeZigzag(o), ql::InputError);
}

} // namespace
