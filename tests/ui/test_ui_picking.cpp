// Picking in framebuffer pixels without GL: ports under their arrows, candidates under their polylines,
// back-facing ports ignored, clicks far from everything pick nothing.
#include <gtest/gtest.h>

#include "algo/mesh/generators.h"
#include "app/scene/render_headless.h"
#include "app/viewer/viewer_picking.h"

namespace {

struct PickFixture : ::testing::Test {
  void SetUp() override {
    pipeline = std::make_unique<ql::LayoutPipeline>(std::make_shared<const ql::Mesh>(ql::makeSubdividedCube(4)));
    display = ql::buildMeshDisplay(pipeline->mesh(), pipeline->topology());
    camera = ql::defaultCamera(display, 1, 800.0f / 600.0f);
    proj = ql::ScreenProjector::from(camera, camera.projection(800.0f / 600.0f), 800, 600);
  }
  glm::vec3 point(int v) const {
    auto p = pipeline->mesh().point(ql::Mesh::VertexHandle(v));
    return glm::vec3(float(p[0]), float(p[1]), float(p[2]));
  }
  std::unique_ptr<ql::LayoutPipeline> pipeline;
  ql::MeshDisplay display;
  ql::Camera camera;
  ql::ScreenProjector proj;
};

TEST_F(PickFixture, ProjectsTheTargetToTheCentre) {
  glm::vec2 px;
  ASSERT_TRUE(proj.project(camera.target, &px));
  EXPECT_NEAR(px.x, 400.0f, 0.5f);
  EXPECT_NEAR(px.y, 300.0f, 0.5f);
  glm::vec2 behind;
  EXPECT_FALSE(proj.project(camera.eye() + (camera.eye() - camera.target), &behind));
}

TEST_F(PickFixture, PicksEachVisiblePortUnderItsArrow) {
  const ql::QuadTopology& topo = pipeline->topology();
  int visible = 0, hidden = 0;
  for (size_t p = 0; p < topo.ports.size(); ++p) {
    const int h = topo.ports[p];
    const glm::vec3 a = point(topo.from(h)), b = point(topo.to[size_t(h)]);
    glm::vec2 px;
    ASSERT_TRUE(proj.project(a + 0.4f * (b - a), &px));
    const int f = topo.face[size_t(h)];
    const glm::vec3* q = &display.geometry.positions[size_t(f) * 4];
    const bool facing = proj.facing(a, glm::cross(q[2] - q[0], q[3] - q[1]));
    const int picked = ql::pickPort(*pipeline, display, proj, px, 6.0f);
    if (facing) {
      EXPECT_EQ(picked, int(p)) << "port " << p;
      ++visible;
    } else {
      EXPECT_NE(picked, int(p)) << "port " << p << " faces away";
      ++hidden;
    }
  }
  EXPECT_GT(visible, 0);
  EXPECT_GT(hidden, 0);
  EXPECT_EQ(ql::pickPort(*pipeline, display, proj, glm::vec2(2, 2), 6.0f), -1) << "a corner of the window";
}

TEST_F(PickFixture, PicksACandidateUnderItsPolyline) {
  const auto& cands = pipeline->candidates().candidates;
  std::vector<int> ids;
  for (const ql::Candidate& c : cands)
    ids.push_back(c.id);
  int hits = 0;
  for (const ql::Candidate& c : cands) {
    auto pts = ql::candidatePolyline3d(pipeline->mesh(), pipeline->topology(), c, 2);
    ASSERT_GE(pts.size(), 2u);
    const auto& m = pts[pts.size() / 2];
    glm::vec2 px;
    if (!proj.project(glm::vec3(float(m[0]), float(m[1]), float(m[2])), &px)) continue;
    // Only this candidate among the ids: it must be found under its own midpoint.
    EXPECT_EQ(ql::pickCandidate(*pipeline, {c.id}, proj, px, 3.0f), c.id);
    if (ql::pickCandidate(*pipeline, ids, proj, px, 3.0f) >= 0) ++hits;
  }
  EXPECT_GT(hits, 0);
  EXPECT_EQ(ql::pickCandidate(*pipeline, ids, proj, glm::vec2(1, 1), 3.0f), -1);
}

// With the display, a candidate that runs only over faces turned away from the camera (behind the cube) is not
// picked under its midpoint, while one that runs only over faces towards the camera still is.
TEST_F(PickFixture, CandidatesBehindTheSurfaceAreNotPicked) {
  const ql::QuadTopology& topo = pipeline->topology();
  auto facing = [&](int f, const glm::vec3& at) {
    const glm::vec3* q = &display.geometry.positions[size_t(f) * 4];
    return proj.facing(at, glm::cross(q[2] - q[0], q[3] - q[1]));
  };
  int front = 0, back = 0;
  for (const ql::Candidate& c : pipeline->candidates().candidates) {
    bool allFront = true, allBack = true;
    for (const ql::PolylinePiece& pc : ql::candidatePieces(topo, c)) {
      std::vector<int> faces;
      if (pc.isEdge())
        faces = {topo.face[size_t(pc.halfedge)], topo.face[size_t(ql::QuadTopology::opp(pc.halfedge))]};
      else
        faces = {pc.face};
      for (int f : faces) {
        if (f < 0) continue;
        const bool toward = facing(f, display.geometry.positions[size_t(f) * 4]);
        allFront = allFront && toward;
        allBack = allBack && !toward;
      }
    }
    auto pts = ql::candidatePolyline3d(pipeline->mesh(), topo, c, 2);
    const auto& m = pts[pts.size() / 2];
    glm::vec2 px;
    if (!proj.project(glm::vec3(float(m[0]), float(m[1]), float(m[2])), &px)) continue;
    if (allBack) {
      ++back;
      EXPECT_EQ(ql::pickCandidate(*pipeline, {c.id}, proj, px, 3.0f), c.id) << "without the display";
      EXPECT_EQ(ql::pickCandidate(*pipeline, {c.id}, proj, px, 3.0f, &display), -1) << "candidate " << c.id;
    } else if (allFront) {
      ++front;
      EXPECT_EQ(ql::pickCandidate(*pipeline, {c.id}, proj, px, 3.0f, &display), c.id) << "candidate " << c.id;
    }
  }
  EXPECT_GT(front, 0);
  EXPECT_GT(back, 0);
}

TEST(PickMath, DistanceToSegment) {
  EXPECT_FLOAT_EQ(ql::distanceToSegment({0, 1}, {-1, 0}, {1, 0}), 1.0f);
  EXPECT_FLOAT_EQ(ql::distanceToSegment({3, 0}, {-1, 0}, {1, 0}), 2.0f);
  EXPECT_FLOAT_EQ(ql::distanceToSegment({2, 2}, {2, 2}, {2, 2}), 0.0f);
}

} // namespace
