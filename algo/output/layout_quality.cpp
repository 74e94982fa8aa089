#include "algo/output/layout_quality.h"

#include <algorithm>
#include <cmath>

#include "algo/core/error.h"

namespace ql {

int layoutLowerBound(const QuadTopology& t) {
  const int C = t.components;
  std::vector<long long> chi(C, 0), interior(C, 0), boundary(C, 0);
  for (int v = 0; v < t.numVertices; ++v) {
    const int c = t.vertexComponent(v);
    ++chi[c];
    if (!t.irregular(v)) continue;
    ++(t.boundaryVertex[v] ? boundary : interior)[c];
  }
  for (int e = 0; e < t.numEdges; ++e) {
    const int f = t.face[2 * e] >= 0 ? t.face[2 * e] : t.face[2 * e + 1];
    --chi[t.faceComponent[f]];
  }
  for (int f = 0; f < t.numFaces; ++f)
    ++chi[t.faceComponent[f]];
  long long sum = 0;
  for (int c = 0; c < C; ++c)
    sum += std::max(1LL, interior[c] + (boundary[c] + 1) / 2 - chi[c]);
  return int(sum);
}

namespace {

// The first point of `line` (from its start) that differs from line[0], minus line[0]; zero when there is none.
OpenMesh::Vec3d leaving(const std::vector<OpenMesh::Vec3d>& line, bool fromEnd) {
  const size_t n = line.size();
  const OpenMesh::Vec3d& p0 = fromEnd ? line[n - 1] : line[0];
  for (size_t i = 1; i < n; ++i) {
    const OpenMesh::Vec3d d = (fromEnd ? line[n - 1 - i] : line[i]) - p0;
    if (d.sqrnorm() > 0) return d;
  }
  return OpenMesh::Vec3d(0, 0, 0);
}

double polylineLength(const std::vector<OpenMesh::Vec3d>& line) {
  double s = 0;
  for (size_t i = 1; i < line.size(); ++i)
    s += (line[i] - line[i - 1]).norm();
  return s;
}

double ratio(double a, double b) {
  return std::max(a, b) / std::min(a, b);
}

} // namespace

QuadShape measureQuad(const std::array<std::vector<OpenMesh::Vec3d>, 4>& sides) {
  QuadShape q;
  std::array<double, 4> len{};
  for (int k = 0; k < 4; ++k) {
    if (sides[k].size() < 2) return q;
    len[k] = polylineLength(sides[k]);
    if (!(len[k] > 0)) return q;
  }
  for (int k = 0; k < 4; ++k) {
    const OpenMesh::Vec3d a = leaving(sides[k], false), b = leaving(sides[(k + 3) % 4], true);
    const double cross = OpenMesh::cross(a, b).norm(), dot = OpenMesh::dot(a, b);
    const double angle = std::atan2(cross, dot) * 180.0 / M_PI;
    q.angleDeviation[k] = std::fabs(angle - 90.0);
  }
  q.sideRatio = std::max(ratio(len[0], len[2]), ratio(len[1], len[3]));
  q.measured = true;
  return q;
}

void ShapeStats::add(const QuadShape& q) {
  if (!q.measured) {
    ++unmeasured;
    return;
  }
  ++measured;
  for (double d : q.angleDeviation) {
    angleSum_ += d;
    angleWorst = std::max(angleWorst, d);
  }
  ratioSum_ += q.sideRatio;
  ratioWorst = std::max(ratioWorst, q.sideRatio);
}

void ShapeStats::finish() {
  angleMean = measured ? angleSum_ / (4.0 * measured) : 0;
  ratioMean = measured ? ratioSum_ / measured : 1;
}

ShapeStats layoutShape(const LayoutCheck& layout) {
  ShapeStats s;
  for (const LayoutPatch& p : layout.patches) {
    if (!p.quad || p.arcs.size() != 4) {
      ++s.unmeasured;
      continue;
    }
    std::array<std::vector<OpenMesh::Vec3d>, 4> sides;
    for (int k = 0; k < 4; ++k) {
      const LayoutArc& arc = layout.arcs[p.arcs[k]];
      QL_ASSERT(!arc.points.empty(), "arc geometry was not computed");
      sides[k] = arc.points;
      if (!p.forward[k]) std::reverse(sides[k].begin(), sides[k].end());
    }
    s.add(measureQuad(sides));
  }
  s.finish();
  return s;
}

std::vector<int> motorcycleSideVertices(const QuadTopology& t, const MotorcyclePatch& p, int k) {
  QL_ASSERT(p.quad, "side of a patch that is no quad");
  const std::vector<int>& loop = p.loops[0];
  const int n = int(loop.size());
  const int begin = p.cornerAt[k], end = p.cornerAt[(k + 1) % 4];
  std::vector<int> out;
  for (int i = begin; i != end; i = (i + 1) % n)
    out.push_back(t.from(loop[i]));
  out.push_back(t.from(loop[end]));
  return out;
}

ShapeStats motorcycleShape(const Mesh& mesh, const QuadTopology& t, const MotorcycleLayout& layout) {
  ShapeStats s;
  for (const MotorcyclePatch& p : layout.patches) {
    if (!p.quad) {
      ++s.unmeasured;
      continue;
    }
    std::array<std::vector<OpenMesh::Vec3d>, 4> sides;
    for (int k = 0; k < 4; ++k)
      for (int v : motorcycleSideVertices(t, p, k))
        sides[k].push_back(mesh.point(Mesh::VertexHandle(v)));
    s.add(measureQuad(sides));
  }
  s.finish();
  return s;
}

} // namespace ql
