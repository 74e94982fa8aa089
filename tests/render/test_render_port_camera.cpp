// The camera of the sta stage: the picked port's STAs (rectangles and polylines, gathered here from the
// pipeline) are in the picture, centred, and fill a large part of it. GL-free: the points are projected with the
// camera's own matrices.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>

#include "algo/mesh/mesh_io.h"
#include "app/scene/render_headless.h"
#include "tests/render/render_fixture.h"

namespace {

// The corners of the port's STA rectangles, the points of its STAs' polylines and the corners of the faces round
// the port's vertex (where its arrow is drawn).
std::vector<glm::vec3> staPoints(const ql::LayoutPipeline& pipe, const ql::MeshDisplay& display, int port) {
  std::vector<glm::vec3> out;
  const ql::QuadTopology& topo = pipe.topology();
  for (int h : topo.outgoing(topo.from(topo.ports[size_t(port)])))
    for (int k = 0; k < 4 && topo.face[size_t(h)] >= 0; ++k)
      out.push_back(display.geometry.positions[size_t(4 * topo.face[size_t(h)] + k)]);
  for (int id : pipe.candidates().ofPort[size_t(port)]) {
    const ql::Candidate& c = pipe.candidates().candidates[size_t(id)];
    for (int f : ql::staRectangleFaces(pipe.topology(), c))
      for (int k = 0; k < 4; ++k)
        out.push_back(display.geometry.positions[size_t(4 * f + k)]);
    for (const OpenMesh::Vec3d& p : ql::candidatePolyline3d(pipe.mesh(), pipe.topology(), c, 6))
      out.emplace_back(float(p[0]), float(p[1]), float(p[2]));
  }
  return out;
}

// The bounding box of the points in normalised device coordinates (the picture is [-1, 1] x [-1, 1]).
struct ScreenBox {
  float x0 = 1e30f, x1 = -1e30f, y0 = 1e30f, y1 = -1e30f;
  bool inFront = true;
  float centreX() const { return 0.5f * (x0 + x1); }
  float centreY() const { return 0.5f * (y0 + y1); }
  // The larger of the box's width and height as a fraction of the picture's.
  float fill() const { return 0.5f * std::max(x1 - x0, y1 - y0); }
};

ScreenBox project(const ql::Camera& camera, float aspect, const std::vector<glm::vec3>& points) {
  const glm::mat4 m = camera.projection(aspect) * camera.view();
  ScreenBox box;
  for (const glm::vec3& p : points) {
    const glm::vec4 q = m * glm::vec4(p, 1);
    if (!(q.w > 0)) box.inFront = false;
    box.x0 = std::min(box.x0, q.x / q.w), box.x1 = std::max(box.x1, q.x / q.w);
    box.y0 = std::min(box.y0, q.y / q.w), box.y1 = std::max(box.y1, q.y / q.w);
  }
  return box;
}

// Checks the framing of every port; returns how many ports were checked.
int checkPorts(const ql::LayoutPipeline& pipe, const ql::MeshDisplay& display, const std::string& name,
               float minimumFill) {
  int checked = 0;
  for (bool ortho : {false, true})
    for (int port = 0; port < int(pipe.topology().ports.size()); ++port) {
      const std::vector<glm::vec3> points = staPoints(pipe, display, port);
      if (points.empty()) continue;
      const float aspect = 4.0f / 3.0f;
      const ql::Camera camera = ql::portCamera(pipe, display, port, 1, aspect, ortho);
      const ScreenBox box = project(camera, aspect, points);
      SCOPED_TRACE(name + " port " + std::to_string(port) + (ortho ? " orthographic" : " perspective"));
      EXPECT_TRUE(box.inFront);
      EXPECT_GE(box.x0, -1.0f);
      EXPECT_LE(box.x1, 1.0f);
      EXPECT_GE(box.y0, -1.0f);
      EXPECT_LE(box.y1, 1.0f);
      EXPECT_LT(std::fabs(box.centreX()), 0.1f) << "off centre";
      EXPECT_LT(std::fabs(box.centreY()), 0.1f) << "off centre";
      EXPECT_GT(box.fill(), minimumFill) << "the STAs fill too little of the picture";
      ++checked;
    }
  return checked;
}

TEST(PortCamera, FramesThePickedPortsStas) {
  for (const char* name : {"torus", "cube3"}) {
    auto& mesh = qlrender::testMesh(name);
    EXPECT_GT(checkPorts(*mesh.pipeline, mesh.display, name, 0.6f), 0) << name;
  }
}

// fandisk_quad's port 5 (STAs on one side of the model) was drawn in a corner of the picture.
TEST(PortCamera, FramesTheStasOfARealMesh) {
  const std::filesystem::path path = std::filesystem::path(QL_MESH_DIR) / "fandisk_quad.obj";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent: skipping the real-mesh test";
  auto mesh = std::make_shared<const ql::Mesh>(ql::loadQuadMesh(path.string()));
  ql::LayoutPipeline pipe(mesh);
  const ql::MeshDisplay display = ql::buildMeshDisplay(*mesh, pipe.topology());
  EXPECT_GT(checkPorts(pipe, display, "fandisk_quad", 0.6f), 0);
}

} // namespace
