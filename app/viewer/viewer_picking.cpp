#include "app/viewer/viewer_picking.h"

#include <algorithm>
#include <limits>

namespace ql {
namespace {

glm::vec3 toGlm(const OpenMesh::Vec3d& p) {
  return glm::vec3(float(p[0]), float(p[1]), float(p[2]));
}

} // namespace

bool ScreenProjector::project(const glm::vec3& p, glm::vec2* px) const {
  glm::vec4 c = viewProj * glm::vec4(p, 1.0f);
  if (c.w <= 1e-9f) return false;
  glm::vec2 ndc(c.x / c.w, c.y / c.w);
  *px = glm::vec2((ndc.x * 0.5f + 0.5f) * float(width), (0.5f - ndc.y * 0.5f) * float(height));
  return true;
}

bool ScreenProjector::facing(const glm::vec3& p, const glm::vec3& n) const {
  glm::vec3 toEye = orthographic ? -viewDir : eye - p;
  return glm::dot(n, toEye) > 0.0f;
}

ScreenProjector ScreenProjector::from(const Camera& camera, const glm::mat4& projection, int width, int height) {
  ScreenProjector s;
  s.viewProj = projection * camera.view();
  s.eye = camera.eye();
  s.orthographic = camera.orthographic;
  s.viewDir = glm::normalize(camera.target - camera.eye());
  s.width = std::max(width, 1);
  s.height = std::max(height, 1);
  return s;
}

float distanceToSegment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
  glm::vec2 d = b - a;
  float len2 = glm::dot(d, d);
  float t = len2 > 0 ? std::clamp(glm::dot(p - a, d) / len2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * d));
}

int pickPort(const LayoutPipeline& pipeline, const MeshDisplay& display, const ScreenProjector& proj,
             const glm::vec2& px, float maxDistance) {
  const QuadTopology& topo = pipeline.topology();
  const Mesh& mesh = pipeline.mesh();
  const auto& pos = display.geometry.positions;
  int best = -1;
  float bestDist = maxDistance;
  for (size_t port = 0; port < topo.ports.size(); ++port) {
    int h = topo.ports[port];
    glm::vec3 a = toGlm(mesh.point(Mesh::VertexHandle(topo.from(h))));
    glm::vec3 b = toGlm(mesh.point(Mesh::VertexHandle(topo.to[size_t(h)])));
    int f = topo.face[size_t(h)];
    if (f >= 0 && size_t(f) * 4 + 3 < pos.size()) {
      const glm::vec3* q = &pos[size_t(f) * 4];
      glm::vec3 n = glm::cross(q[2] - q[0], q[3] - q[1]);
      if (!proj.facing(a, n)) continue;
    }
    glm::vec2 sa, sb;
    if (!proj.project(a, &sa) || !proj.project(a + 0.5f * (b - a), &sb)) continue;
    // Prefer the arrow body over its tail (the tails of a vertex's ports coincide).
    float d = distanceToSegment(px, sa + 0.25f * (sb - sa), sb);
    if (d < bestDist) bestDist = d, best = int(port);
  }
  return best;
}

int pickCandidate(const LayoutPipeline& pipeline, const std::vector<int>& ids, const ScreenProjector& proj,
                  const glm::vec2& px, float maxDistance, const MeshDisplay* display) {
  const auto& cands = pipeline.candidates().candidates;
  const QuadTopology& topo = pipeline.topology();
  int best = -1;
  float bestDist = maxDistance;
  auto consider = [&](int id, const glm::vec3& a, const glm::vec3& b) {
    glm::vec2 sa, sb;
    if (!proj.project(a, &sa) || !proj.project(b, &sb)) return;
    float d = distanceToSegment(px, sa, sb);
    if (d < bestDist) bestDist = d, best = id;
  };
  if (!display) {
    for (int id : ids) {
      if (id < 0 || id >= int(cands.size())) continue;
      auto pts = candidatePolyline3d(pipeline.mesh(), topo, cands[size_t(id)], 2);
      for (size_t i = 1; i < pts.size(); ++i)
        consider(id, toGlm(pts[i - 1]), toGlm(pts[i]));
    }
    return best;
  }
  // With the display: piece by piece, skipping the pieces on faces turned away from the camera (behind the surface).
  const auto& pos = display->geometry.positions;
  auto faceFacing = [&](int f, const glm::vec3& p) {
    if (f < 0 || size_t(f) * 4 + 3 >= pos.size()) return false;
    const glm::vec3* q = &pos[size_t(f) * 4];
    return proj.facing(p, glm::cross(q[2] - q[0], q[3] - q[1]));
  };
  auto inFace = [&](int f, const FacePoint& t) {
    const glm::vec3* q = &pos[size_t(f) * 4];
    const float u = float(t.u.toDouble()), v = float(t.v.toDouble());
    return (1 - u) * (1 - v) * q[0] + u * (1 - v) * q[1] + u * v * q[2] + (1 - u) * v * q[3];
  };
  std::vector<PolylinePiece> pieces;
  for (int id : ids) {
    if (id < 0 || id >= int(cands.size())) continue;
    candidatePieces(topo, cands[size_t(id)], pieces);
    for (const PolylinePiece& pc : pieces) {
      if (pc.isEdge()) {
        const glm::vec3 a = toGlm(pipeline.mesh().point(Mesh::VertexHandle(topo.from(pc.halfedge))));
        const glm::vec3 b = toGlm(pipeline.mesh().point(Mesh::VertexHandle(topo.to[size_t(pc.halfedge)])));
        const glm::vec3 m = 0.5f * (a + b);
        if (faceFacing(topo.face[size_t(pc.halfedge)], m) ||
            faceFacing(topo.face[size_t(QuadTopology::opp(pc.halfedge))], m))
          consider(id, a, b);
      } else if (size_t(pc.face) * 4 + 3 < pos.size()) {
        const glm::vec3 a = inFace(pc.face, pc.a), b = inFace(pc.face, pc.b);
        if (faceFacing(pc.face, 0.5f * (a + b))) consider(id, a, b);
      }
    }
  }
  return best;
}

} // namespace ql
