// The exact arrangement and the quad-layout test (ALGORITHM.md 6, 7.1): hand-built boxes of unit quads with
// hand-built polylines and written-down answers.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "algo/arrangement/arrangement.h"
#include "algo/arrangement/arrangement_overlaps.h"
#include "algo/candidates/candidates.h"
#include "algo/candidates/separatrices.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "algo/solve/matching.h"
#include "test_helpers.h"

using namespace ql;

namespace {

// An exact 3D point.
struct P3 {
  Rat c[3];
};
P3 pt(Rat x, Rat y, Rat z) {
  return P3{{x, y, z}};
}

// The surface of an a x b x c box of unit cubes: unit quads at integer coordinates, counter-clockwise seen from
// outside, so every face frame is an integer rigid map of the plane it lies in.
struct Box {
  Mesh mesh;
  QuadTopology topo;
  std::map<std::array<int, 3>, int> vertexAt;
  int dims[3] = {0, 0, 0};

  int vertex(int x, int y, int z) const { return vertexAt.at({x, y, z}); }
  std::array<int, 3> corner(int f, int k) const {
    auto p = mesh.point(Mesh::VertexHandle(topo.from(topo.faceCorner(f, k))));
    return {int(p[0]), int(p[1]), int(p[2])};
  }
};

Box makeBox(int a, int b, int c) {
  Box box;
  box.dims[0] = a;
  box.dims[1] = b;
  box.dims[2] = c;
  auto vid = [&](std::array<int, 3> p) {
    auto it = box.vertexAt.find(p);
    if (it != box.vertexAt.end()) return it->second;
    int id = box.mesh.add_vertex(Mesh::Point(p[0], p[1], p[2])).idx();
    box.vertexAt[p] = id;
    return id;
  };
  for (int k = 0; k < 3; ++k)
    for (int s = 0; s < 2; ++s) {
      // In-plane axes (i, j) with e_i x e_j = the outward normal.
      int i = (k + 1) % 3, j = (k + 2) % 3;
      if (s == 0) std::swap(i, j);
      for (int ci = 0; ci < box.dims[i]; ++ci)
        for (int cj = 0; cj < box.dims[j]; ++cj) {
          std::array<int, 3> p0{};
          p0[k] = s ? box.dims[k] : 0;
          p0[i] = ci;
          p0[j] = cj;
          std::array<int, 3> p1 = p0, p2 = p0, p3 = p0;
          p1[i] += 1;
          p2[i] += 1;
          p2[j] += 1;
          p3[j] += 1;
          std::vector<Mesh::VertexHandle> vs{Mesh::VertexHandle(vid(p0)), Mesh::VertexHandle(vid(p1)),
                                             Mesh::VertexHandle(vid(p2)), Mesh::VertexHandle(vid(p3))};
          box.mesh.add_face(vs);
        }
    }
  box.topo = buildQuadTopology(box.mesh);
  return box;
}

// The face whose closed unit square holds the point (searched over all faces: the boxes are small).
int faceHolding(const Box& box, const P3& m) {
  for (int f = 0; f < box.topo.numFaces; ++f) {
    bool inside = true;
    for (int ax = 0; ax < 3 && inside; ++ax) {
      int lo = box.corner(f, 0)[ax], hi = lo;
      for (int k = 1; k < 4; ++k) {
        lo = std::min(lo, box.corner(f, k)[ax]);
        hi = std::max(hi, box.corner(f, k)[ax]);
      }
      inside = m.c[ax] >= Rat(lo) && m.c[ax] <= Rat(hi);
    }
    if (inside) return f;
  }
  ADD_FAILURE() << "no face holds the point";
  return -1;
}

// Face-frame coordinates of a 3D point of face f: u along corner 0 -> 1, v along corner 0 -> 3.
FacePoint frameOf(const Box& box, int f, const P3& p) {
  auto c0 = box.corner(f, 0), c1 = box.corner(f, 1), c3 = box.corner(f, 3);
  Rat u(0), v(0);
  for (int ax = 0; ax < 3; ++ax) {
    u = u + (p.c[ax] - Rat(c0[ax])) * Rat(c1[ax] - c0[ax]);
    v = v + (p.c[ax] - Rat(c0[ax])) * Rat(c3[ax] - c0[ax]);
  }
  return {u, v};
}

int halfedgeBetween(const Box& box, int v, int w) {
  for (int h : box.topo.outgoing(v))
    if (box.topo.to[h] == w) return h;
  ADD_FAILURE() << "no edge between vertices " << v << " and " << w;
  return -1;
}

int floorOf(const Rat& r) {
  return int(r.n >= 0 ? r.n / r.d : -((-r.n + r.d - 1) / r.d));
}

// Pieces of the straight segments between consecutive points: axis-parallel segments between lattice points become
// edge pieces, other segments (inside one side of the box) face pieces split where a coordinate is an integer.
std::vector<PolylinePiece> polylinePieces(const Box& box, const std::vector<P3>& pts) {
  std::vector<PolylinePiece> out;
  for (size_t s = 0; s + 1 < pts.size(); ++s) {
    const P3 &A = pts[s], &B = pts[s + 1];
    int varying = 0, axis = -1;
    for (int ax = 0; ax < 3; ++ax)
      if (A.c[ax] != B.c[ax]) {
        ++varying;
        axis = ax;
      }
    if (varying == 1) {
      std::array<int, 3> p{floorOf(A.c[0]), floorOf(A.c[1]), floorOf(A.c[2])};
      const int target = floorOf(B.c[axis]), step = target > p[axis] ? 1 : -1;
      while (p[axis] != target) {
        std::array<int, 3> q = p;
        q[axis] += step;
        PolylinePiece pc;
        pc.halfedge = halfedgeBetween(box, box.vertexAt.at(p), box.vertexAt.at(q));
        out.push_back(pc);
        p = q;
      }
      continue;
    }
    std::vector<Rat> ts{Rat(0), Rat(1)};
    for (int ax = 0; ax < 3; ++ax) {
      if (A.c[ax] == B.c[ax]) continue;
      Rat lo = A.c[ax] < B.c[ax] ? A.c[ax] : B.c[ax], hi = A.c[ax] < B.c[ax] ? B.c[ax] : A.c[ax];
      for (int m = floorOf(lo) + 1; Rat(m) < hi; ++m)
        ts.push_back((Rat(m) - A.c[ax]) / (B.c[ax] - A.c[ax]));
    }
    std::sort(ts.begin(), ts.end());
    ts.erase(std::unique(ts.begin(), ts.end()), ts.end());
    auto at = [&](const Rat& t) {
      P3 p;
      for (int ax = 0; ax < 3; ++ax)
        p.c[ax] = A.c[ax] + t * (B.c[ax] - A.c[ax]);
      return p;
    };
    for (size_t k = 0; k + 1 < ts.size(); ++k) {
      PolylinePiece pc;
      pc.face = faceHolding(box, at((ts[k] + ts[k + 1]) * Rat(1, 2)));
      pc.a = frameOf(box, pc.face, at(ts[k]));
      pc.b = frameOf(box, pc.face, at(ts[k + 1]));
      out.push_back(pc);
    }
  }
  return out;
}

// Adds a candidate with the polyline through the given points (first and last segments along port edges).
int addCandidate(CandidateSet& set, const Box& box, const std::vector<P3>& pts) {
  Candidate c;
  c.id = int(set.candidates.size());
  c.explicitPieces = polylinePieces(box, pts);
  const QuadTopology& t = box.topo;
  c.halfedge0 = c.explicitPieces.front().halfedge;
  c.halfedge1 = c.explicitPieces.back().halfedge ^ 1;
  c.port0 = t.portOfHalfedge[c.halfedge0];
  c.port1 = t.portOfHalfedge[c.halfedge1];
  c.vertex0 = t.from(c.halfedge0);
  c.vertex1 = t.from(c.halfedge1);
  c.X = 2;
  c.Y = 1;
  set.candidates.push_back(c);
  set.ofPort.resize(t.ports.size());
  return c.id;
}

// Integer lattice point shorthand.
P3 L(int x, int y, int z) {
  return pt(x, y, z);
}

int nodeAtVertex(const LayoutCheck& lc, int v) {
  for (size_t i = 0; i < lc.nodes.size(); ++i)
    if (lc.nodes[i].vertex == v) return int(i);
  return -1;
}

std::vector<int> crossingNodes(const LayoutCheck& lc) {
  std::vector<int> out;
  for (size_t i = 0; i < lc.nodes.size(); ++i)
    if (!lc.nodes[i].irregular) out.push_back(int(i));
  return out;
}

void expectPosition(const OpenMesh::Vec3d& p, double x, double y, double z) {
  EXPECT_NEAR(p[0], x, 1e-12);
  EXPECT_NEAR(p[1], y, 1e-12);
  EXPECT_NEAR(p[2], z, 1e-12);
}

// The mesh face whose centroid is the given point (a face of the box).
int faceAt(const Box& box, double x, double y, double z) {
  for (int f = 0; f < box.topo.numFaces; ++f) {
    OpenMesh::Vec3d c(0, 0, 0);
    for (int k = 0; k < 4; ++k) {
      auto q = box.corner(f, k);
      c += OpenMesh::Vec3d(q[0], q[1], q[2]) * 0.25;
    }
    if ((c - OpenMesh::Vec3d(x, y, z)).norm() < 1e-9) return f;
  }
  ADD_FAILURE() << "no face centred at " << x << " " << y << " " << z;
  return -1;
}

std::multiset<size_t> patchSizes(const LayoutCheck& lc) {
  std::multiset<size_t> s;
  for (const LayoutPatch& p : lc.patches)
    s.insert(p.nodes.size());
  return s;
}

// The twelve box edges as candidates (the base complex of a box), named by their end corners.
struct BoxEdges {
  std::map<std::string, int> id;
};
BoxEdges addBoxEdges(CandidateSet& set, const Box& box, const std::set<std::string>& only = {}) {
  const int a = box.dims[0], b = box.dims[1], c = box.dims[2];
  struct E {
    std::string name;
    P3 p, q;
  };
  std::vector<E> edges = {
      {"Tf", L(0, 0, c), L(a, 0, c)}, {"Tr", L(a, 0, c), L(a, b, c)}, {"Tb", L(0, b, c), L(a, b, c)},
      {"Tl", L(0, 0, c), L(0, b, c)}, {"Bf", L(0, 0, 0), L(a, 0, 0)}, {"Br", L(a, 0, 0), L(a, b, 0)},
      {"Bb", L(0, b, 0), L(a, b, 0)}, {"Bl", L(0, 0, 0), L(0, b, 0)}, {"V0", L(0, 0, c), L(0, 0, 0)},
      {"V1", L(a, 0, c), L(a, 0, 0)}, {"V2", L(a, b, c), L(a, b, 0)}, {"V3", L(0, b, c), L(0, b, 0)}};
  BoxEdges out;
  for (const E& e : edges)
    if (only.empty() || only.count(e.name)) out.id[e.name] = addCandidate(set, box, {e.p, e.q});
  return out;
}

std::vector<int> allIds(const CandidateSet& set) {
  std::vector<int> ids;
  for (const Candidate& c : set.candidates)
    ids.push_back(c.id);
  return ids;
}

std::vector<int> sorted(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v;
}

// ---------------------------------------------------------------------------------------------------------------

TEST(Arrangement, BoxBaseComplexIsSixQuadPatchesOrientedOutward) {
  Box box = makeBox(3, 3, 3);
  CandidateSet set;
  addBoxEdges(set, box);
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, allIds(set));
  EXPECT_TRUE(lc.valid);
  EXPECT_TRUE(lc.allDisks);
  EXPECT_EQ(lc.euler, 2);
  EXPECT_EQ(lc.nodes.size(), 8u);
  EXPECT_EQ(lc.numCrossings(), 0);
  EXPECT_EQ(lc.arcs.size(), 12u);
  ASSERT_EQ(lc.patches.size(), 6u);
  EXPECT_TRUE(lc.defects.empty());
  for (const LayoutNode& n : lc.nodes)
    EXPECT_EQ(n.valence, 3);
  for (const LayoutPatch& p : lc.patches) {
    ASSERT_TRUE(p.quad);
    // Counter-clockwise seen from outside: the polygon's normal points away from the box centre.
    OpenMesh::Vec3d normal(0, 0, 0), centre(0, 0, 0);
    for (int k = 0; k < 4; ++k) {
      const auto& a = lc.nodes[p.nodes[k]].position;
      const auto& b = lc.nodes[p.nodes[(k + 1) % 4]].position;
      normal += OpenMesh::cross(a, b);
      centre += a * 0.25;
    }
    EXPECT_GT(OpenMesh::dot(normal, centre - OpenMesh::Vec3d(1.5, 1.5, 1.5)), 0.0);
  }
  // Labels: the faces of one box side share a patch, and the six sides are six patches.
  ASSERT_EQ(lc.patchOfFace.size(), size_t(box.topo.numFaces));
  std::map<std::pair<int, int>, std::set<int>> labelsOfSide; // (axis, 0 or max) -> labels
  for (int f = 0; f < box.topo.numFaces; ++f)
    for (int ax = 0; ax < 3; ++ax) {
      int c0 = box.corner(f, 0)[ax];
      bool flat = true;
      for (int k = 1; k < 4; ++k)
        flat = flat && box.corner(f, k)[ax] == c0;
      if (flat) labelsOfSide[{ax, c0}].insert(lc.patchOfFace[f]);
    }
  std::set<int> all;
  for (const auto& kv : labelsOfSide) {
    EXPECT_EQ(kv.second.size(), 1u);
    all.insert(*kv.second.begin());
  }
  EXPECT_EQ(all.size(), 6u);
}

TEST(Arrangement, TwoPolylinesCrossInsideAFace) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  int A = addCandidate(set, box, {L(0, 0, 1), L(1, 0, 1), L(5, 6, 1), L(6, 6, 1)});
  int B = addCandidate(set, box, {L(6, 0, 1), L(5, 0, 1), L(0, 5, 1), L(0, 6, 1)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {A, B});
  auto xs = crossingNodes(lc);
  ASSERT_EQ(xs.size(), 1u);
  const LayoutNode& x = lc.nodes[xs[0]];
  EXPECT_EQ(x.location.kind, SurfaceLocation::Face);
  EXPECT_EQ(x.vertex, -1);
  EXPECT_EQ(x.valence, 4);
  // A = (1,0) + s (4,6) meets x + y = 5 at s = 2/5: (13/5, 12/5) in face [2,3] x [2,3].
  expectPosition(x.position, 2.6, 2.4, 1.0);
  EXPECT_EQ(x.location.id, faceAt(box, 2.5, 2.5, 1));
  ASSERT_EQ(lc.arcs.size(), 4u);
  int c0 = nodeAtVertex(lc, box.vertex(0, 0, 1)), c2 = nodeAtVertex(lc, box.vertex(6, 6, 1));
  EXPECT_EQ(lc.arcs[0].candidate, A);
  EXPECT_EQ(lc.arcs[0].node0, c0);
  EXPECT_EQ(lc.arcs[0].node1, xs[0]);
  EXPECT_EQ(lc.arcs[1].node0, xs[0]);
  EXPECT_EQ(lc.arcs[1].node1, c2);
  EXPECT_FALSE(lc.valid);
}

TEST(Arrangement, TwoPolylinesCrossExactlyOnAnEdge) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  int A = addCandidate(set, box, {L(0, 0, 1), L(1, 0, 1), L(5, 6, 1), L(6, 6, 1)});
  int B = addCandidate(set, box, {L(6, 0, 1), L(5, 0, 1), L(3, 6, 1), L(0, 6, 1)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {A, B});
  auto xs = crossingNodes(lc);
  ASSERT_EQ(xs.size(), 1u); // seen from two faces, one node
  const LayoutNode& x = lc.nodes[xs[0]];
  EXPECT_EQ(x.location.kind, SurfaceLocation::Edge);
  EXPECT_EQ(x.valence, 4);
  expectPosition(x.position, 11.0 / 3.0, 4.0, 1.0); // on the edge (3,4)-(4,4)
  int e = halfedgeBetween(box, box.vertex(3, 4, 1), box.vertex(4, 4, 1)) / 2;
  EXPECT_EQ(x.location.id, e);
  EXPECT_EQ(lc.arcs.size(), 4u);
}

TEST(Arrangement, TwoPolylinesCrossExactlyAtAVertex) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  int A = addCandidate(set, box, {L(0, 0, 1), L(1, 0, 1), L(5, 6, 1), L(6, 6, 1)});
  int B = addCandidate(set, box, {L(6, 0, 1), L(5, 0, 1), L(1, 6, 1), L(0, 6, 1)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {A, B});
  auto xs = crossingNodes(lc);
  ASSERT_EQ(xs.size(), 1u); // seen from four faces, one node
  const LayoutNode& x = lc.nodes[xs[0]];
  EXPECT_EQ(x.location.kind, SurfaceLocation::Vertex);
  EXPECT_EQ(x.vertex, box.vertex(3, 3, 1));
  EXPECT_EQ(x.valence, 4);
  expectPosition(x.position, 3, 3, 1);
}

TEST(Arrangement, TwoEdgePolylinesCrossAtAVertex) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  int P = addCandidate(set, box, {L(0, 0, 1), L(1, 0, 1), L(1, 6, 1), L(0, 6, 1)});
  int Q = addCandidate(set, box, {L(0, 0, 1), L(0, 1, 1), L(6, 1, 1), L(6, 0, 1)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {P, Q});
  auto xs = crossingNodes(lc);
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_EQ(lc.nodes[xs[0]].vertex, box.vertex(1, 1, 1));
  EXPECT_EQ(lc.nodes[xs[0]].valence, 4);
  // P and Q both start at corner (0,0,1) in different ports: that node has valence 2 here.
  EXPECT_EQ(lc.nodes[nodeAtVertex(lc, box.vertex(0, 0, 1))].valence, 2);
  EXPECT_EQ(lc.arcs.size(), 4u);
}

TEST(Arrangement, PolylinesThatTouchWithoutCrossingMakeNoNode) {
  Box box = makeBox(6, 6, 6);
  CandidateSet set;
  // B runs up the front face column x = 1 and on over the top face; A turns at (1,0,6) and stays on B's side.
  int B = addCandidate(set, box, {L(0, 0, 0), L(1, 0, 0), L(1, 0, 6), L(1, 6, 6), L(0, 6, 6)});
  int A = addCandidate(set, box, {L(0, 0, 6), L(1, 0, 6), L(0, 1, 6), L(0, 6, 6)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {A, B});
  EXPECT_EQ(lc.numCrossings(), 0);
  EXPECT_EQ(lc.arcs.size(), 2u);
  // Without a node the two arcs form a tree: one traced face, and one region (the touching point is a gap).
  EXPECT_EQ(lc.patches.size(), 1u);
  EXPECT_EQ(std::set<int>(lc.patchOfFace.begin(), lc.patchOfFace.end()), std::set<int>{0});
  // The same turn towards the other side crosses B there.
  int A2 = addCandidate(set, box, {L(0, 0, 6), L(1, 0, 6), L(5, 6, 6), L(6, 6, 6)});
  LayoutCheck lc2 = checkLayout(box.mesh, box.topo, set, {A2, B});
  auto xs = crossingNodes(lc2);
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_EQ(lc2.nodes[xs[0]].vertex, box.vertex(1, 0, 6));
  EXPECT_EQ(lc2.nodes[xs[0]].valence, 4);
  EXPECT_EQ(lc2.arcs.size(), 4u);
}

TEST(Arrangement, PolylinesSharingEdgesOverlap) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  int P = addCandidate(set, box, {L(0, 0, 1), L(1, 0, 1), L(1, 6, 1), L(0, 6, 1)});
  int Q = addCandidate(set, box, {L(6, 0, 1), L(5, 0, 1), L(1, 2, 1), L(1, 6, 1), L(0, 6, 1)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {P, Q});
  EXPECT_FALSE(lc.valid);
  ASSERT_EQ(lc.defects.size(), 1u);
  EXPECT_EQ(lc.defects[0].kind, LayoutDefect::Overlap);
  EXPECT_EQ(lc.defects[0].cut.S, (std::vector<int>{P, Q}));
  EXPECT_TRUE(lc.defects[0].cut.C.empty());
  // P and Q end at one port: the matching keeps them apart, so they are no overlap pair.
  ASSERT_EQ(set.candidates[P].port1, set.candidates[Q].port1);
  EXPECT_TRUE(findOverlapPairs(box.topo, set).empty());
  EXPECT_EQ(lc.arcs.size(), 2u); // for display: the whole polylines
  EXPECT_TRUE(lc.patches.empty());
  // R runs along x = 1 from y = 2 to y = 4 too, and has no port in common with either.
  int R = addCandidate(set, box, {L(6, 6, 1), L(5, 6, 1), L(1, 4, 1), L(1, 2, 1), L(6, 1, 1), L(6, 0, 1)});
  EXPECT_FALSE(checkLayout(box.mesh, box.topo, set, {P, R}).valid);
  EXPECT_EQ(findOverlapPairs(box.topo, set), (std::vector<std::pair<int, int>>{{P, R}, {Q, R}}));
}

TEST(Arrangement, PolylineCrossingItselfMakesOneNodeAndALoopArc) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  // Up, right through (1,1,1), up, left, down through (1,1,1) again, then over the front to the bottom corner.
  int P = addCandidate(
      set, box, {L(0, 0, 1), L(0, 1, 1), L(3, 1, 1), L(3, 3, 1), L(1, 3, 1), L(1, 0, 1), L(1, 0, 0), L(0, 0, 0)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {P});
  auto xs = crossingNodes(lc);
  ASSERT_EQ(xs.size(), 1u);
  EXPECT_EQ(lc.nodes[xs[0]].vertex, box.vertex(1, 1, 1));
  EXPECT_EQ(lc.nodes[xs[0]].valence, 4);
  ASSERT_EQ(lc.arcs.size(), 3u);
  EXPECT_EQ(lc.arcs[1].node0, xs[0]);
  EXPECT_EQ(lc.arcs[1].node1, xs[0]);
  for (const LayoutArc& a : lc.arcs)
    EXPECT_EQ(a.candidate, P);
}

TEST(Arrangement, PolylinesSharingAChordOverlap) {
  Box box = makeBox(6, 6, 6);
  CandidateSet set;
  int A = addCandidate(set, box, {L(0, 0, 6), L(1, 0, 6), L(5, 6, 6), L(6, 6, 6)});
  int D = addCandidate(set, box, {L(0, 0, 0), L(1, 0, 0), L(1, 0, 6), L(5, 6, 6), L(5, 6, 0), L(6, 6, 0)});
  int E = addCandidate(set, box, {L(6, 0, 6), L(5, 0, 6), L(1, 6, 6), L(0, 6, 6)}); // crosses both, shares nothing
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {A, D});
  EXPECT_FALSE(lc.valid);
  ASSERT_EQ(lc.defects.size(), 1u);
  EXPECT_EQ(lc.defects[0].kind, LayoutDefect::Overlap);
  EXPECT_EQ(lc.defects[0].cut.S, (std::vector<int>{A, D}));
  EXPECT_EQ(findOverlapPairs(box.topo, set), (std::vector<std::pair<int, int>>{{A, D}}));
  (void)E;
}

TEST(Arrangement, PolylineRetracingItsEdgeOverlapsItself) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  int P = addCandidate(set, box, {L(0, 0, 1), L(2, 0, 1), L(1, 0, 1), L(1, 1, 1), L(0, 1, 1), L(0, 0, 1)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, {P});
  EXPECT_FALSE(lc.valid);
  ASSERT_EQ(lc.defects.size(), 1u);
  EXPECT_EQ(lc.defects[0].kind, LayoutDefect::Overlap);
  EXPECT_EQ(lc.defects[0].cut.S, (std::vector<int>{P}));
  EXPECT_TRUE(findOverlapPairs(box.topo, set).empty()); // pairs of distinct candidates only
}

// Top and bottom of a 6 x 6 x 1 box each crossed by two diagonals: four triangles, two hexagons, two quads.
TEST(Arrangement, PatchesWithThreeAndSixCornersAreBadDiskPatches) {
  Box box = makeBox(6, 6, 1);
  CandidateSet set;
  BoxEdges e = addBoxEdges(set, box, {"Tl", "Tr", "Bl", "Br", "V0", "V1", "V2", "V3"});
  int A = addCandidate(set, box, {L(0, 0, 1), L(1, 0, 1), L(5, 6, 1), L(6, 6, 1)});
  int B = addCandidate(set, box, {L(6, 0, 1), L(5, 0, 1), L(1, 6, 1), L(0, 6, 1)});
  int A2 = addCandidate(set, box, {L(0, 0, 0), L(1, 0, 0), L(5, 6, 0), L(6, 6, 0)});
  int B2 = addCandidate(set, box, {L(6, 0, 0), L(5, 0, 0), L(1, 6, 0), L(0, 6, 0)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, allIds(set));
  EXPECT_FALSE(lc.valid);
  EXPECT_TRUE(lc.allDisks);
  EXPECT_EQ(lc.euler, 2);
  EXPECT_EQ(lc.nodes.size(), 10u);
  EXPECT_EQ(lc.arcs.size(), 16u);
  EXPECT_EQ(patchSizes(lc), (std::multiset<size_t>{3, 3, 3, 3, 4, 4, 6, 6}));
  std::set<std::vector<int>> cuts;
  for (const LayoutDefect& d : lc.defects) {
    EXPECT_EQ(d.kind, LayoutDefect::BadDiskPatch);
    EXPECT_TRUE(d.cut.C.empty());
    EXPECT_NE(lc.patches[d.patch].nodes.size(), 4u);
    cuts.insert(d.cut.S.toVector());
  }
  auto& id = e.id;
  std::set<std::vector<int>> expected = {sorted({A, B, id["Tl"]}),
                                         sorted({A, B, id["Tr"]}),
                                         sorted({A2, B2, id["Bl"]}),
                                         sorted({A2, B2, id["Br"]}),
                                         sorted({A, B, A2, B2, id["V0"], id["V1"]}),
                                         sorted({A, B, A2, B2, id["V2"], id["V3"]})};
  EXPECT_EQ(cuts, expected);
  // Labels: the front hexagon holds the top, front and bottom faces near the front edge.
  const auto& lab = lc.patchOfFace;
  int front = lab[faceAt(box, 2.5, 0, 0.5)];
  EXPECT_EQ(lab[faceAt(box, 2.5, 0.5, 1)], front);
  EXPECT_EQ(lab[faceAt(box, 3.5, 0.5, 0)], front);
  EXPECT_EQ(lc.patches[front].nodes.size(), 6u);
  int topLeft = lab[faceAt(box, 0.5, 2.5, 1)];
  EXPECT_EQ(lc.patches[topLeft].nodes.size(), 3u);
  std::set<int> corners(lc.patches[topLeft].nodes.begin(), lc.patches[topLeft].nodes.end());
  EXPECT_TRUE(corners.count(nodeAtVertex(lc, box.vertex(0, 0, 1))));
  EXPECT_TRUE(corners.count(nodeAtVertex(lc, box.vertex(0, 6, 1))));
  EXPECT_TRUE(corners.count(nodeAtVertex(lc, box.vertex(3, 3, 1))));
  EXPECT_NE(lab[faceAt(box, 0, 2.5, 0.5)], front);
  // The fast oracle mode (no labels, no geometry) finds the same cuts.
  LayoutCheck fast = checkLayout(box.mesh, box.topo, set, allIds(set), ArrangementOptions{false, false, true});
  ASSERT_EQ(fast.defects.size(), lc.defects.size());
  for (size_t i = 0; i < fast.defects.size(); ++i)
    EXPECT_EQ(fast.defects[i].cut, lc.defects[i].cut);
  EXPECT_TRUE(fast.patchOfFace.empty());
}

// A 6-cube whose top and bottom are cut off by two loops each: the band between them is an annulus.
TEST(Arrangement, AnnulusPatchIsNotADiskAndGetsACutWithItsFaces) {
  Box box = makeBox(6, 6, 6);
  CandidateSet set;
  BoxEdges e = addBoxEdges(set, box, {"Tf", "Tr", "Tb", "Tl", "Bf", "Br", "Bb", "Bl"});
  int Uft = addCandidate(set, box, {L(0, 0, 6), L(0, 0, 5), L(6, 0, 5), L(6, 0, 6)});
  int Ubt = addCandidate(set, box, {L(0, 6, 6), L(0, 6, 5), L(6, 6, 5), L(6, 6, 6)});
  int Ufb = addCandidate(set, box, {L(0, 0, 0), L(0, 0, 1), L(6, 0, 1), L(6, 0, 0)});
  int Ubb = addCandidate(set, box, {L(0, 6, 0), L(0, 6, 1), L(6, 6, 1), L(6, 6, 0)});
  std::vector<int> selection = allIds(set);
  // Two candidates left out: one along the band's side, one on the top face only.
  int V0 = addCandidate(set, box, {L(0, 0, 6), L(0, 0, 0)});
  int A = addCandidate(set, box, {L(0, 0, 6), L(1, 0, 6), L(5, 6, 6), L(6, 6, 6)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, selection);
  EXPECT_FALSE(lc.valid);
  EXPECT_FALSE(lc.allDisks);
  EXPECT_EQ(lc.euler, 4); // 8 nodes - 12 arcs + 8 traced faces
  EXPECT_EQ(patchSizes(lc), (std::multiset<size_t>{2, 2, 2, 2, 4, 4, 4, 4}));
  auto& id = e.id;
  std::set<std::vector<int>> diskCuts;
  int badPatches = 0;
  for (const LayoutDefect& d : lc.defects) {
    if (d.kind == LayoutDefect::BadDiskPatch) {
      diskCuts.insert(d.cut.S.toVector());
      continue;
    }
    ASSERT_EQ(d.kind, LayoutDefect::BadPatch);
    ++badPatches;
    EXPECT_EQ(d.cut.S, sorted({id["Tl"], id["Tr"], id["Bl"], id["Br"], Uft, Ubt, Ufb, Ubb}));
    EXPECT_TRUE(std::binary_search(d.cut.C.begin(), d.cut.C.end(), V0));
    EXPECT_FALSE(std::binary_search(d.cut.C.begin(), d.cut.C.end(), A)); // A meets no face of the band
    for (int s : selection)
      EXPECT_FALSE(std::binary_search(d.cut.C.begin(), d.cut.C.end(), s));
    // The band's two boundary cycles look like quads: only the region tells.
    EXPECT_TRUE(lc.patches[d.patch].quad);
  }
  EXPECT_EQ(badPatches, 1);
  std::set<std::vector<int>> expected = {sorted({id["Tf"], Uft}), sorted({id["Tb"], Ubt}), sorted({id["Bf"], Ufb}),
                                         sorted({id["Bb"], Ubb})};
  EXPECT_EQ(diskCuts, expected);
  // The band's faces share one label: left side and the middle of the front face.
  EXPECT_EQ(lc.patchOfFace[faceAt(box, 0, 2.5, 0.5)], lc.patchOfFace[faceAt(box, 2.5, 0, 3.5)]);
  EXPECT_NE(lc.patchOfFace[faceAt(box, 2.5, 0, 5.5)], lc.patchOfFace[faceAt(box, 2.5, 0, 3.5)]);
}

// A face centroid on a polyline goes to the side of (1/2 + eps, 1/2 + eps^2) in that face's frame.
TEST(Arrangement, CentroidOnAPolylineFollowsThePerturbationRule) {
  Box box = makeBox(6, 6, 6);
  CandidateSet set;
  BoxEdges e = addBoxEdges(set, box, {"Tl", "Tb"});
  int D = addCandidate(set, box, {L(0, 0, 6), L(1, 0, 6), L(6, 5, 6), L(6, 6, 6)}); // along y = x - 1 on top
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, allIds(set));
  const int above = lc.patchOfFace[faceAt(box, 0.5, 4.5, 6)], below = lc.patchOfFace[faceAt(box, 4.5, 0.5, 6)];
  ASSERT_NE(above, below);
  int checked = 0;
  for (int i = 1; i <= 5; ++i) {
    int f = faceAt(box, i + 0.5, i - 0.5, 6); // centroid on the line
    auto c0 = box.corner(f, 0), c1 = box.corner(f, 1), c3 = box.corner(f, 3);
    // g(x, y) = y - x + 1 is 0 at the centroid; its change along eps e_u + eps^2 e_v decides the side.
    int du = (c1[1] - c0[1]) - (c1[0] - c0[0]), dv = (c3[1] - c0[1]) - (c3[0] - c0[0]);
    int side = du != 0 ? du : dv;
    EXPECT_EQ(lc.patchOfFace[f], side > 0 ? above : below) << "face " << f;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
  (void)e;
  (void)D;
}

// Two polylines crossing inside a top face split the top into four sectors, each joined to one side face across the
// part of the top edge that no polyline runs along. The chords pass through face corners and edge points, run both
// ways round their faces, and meet clean faces, other split faces and edge runs on their sides.
TEST(Arrangement, LabelsOfSplitFacesFollowTheSectorOfTheirCentroids) {
  Box box = makeBox(6, 6, 6);
  CandidateSet set;
  addBoxEdges(set, box, {"Bf", "Br", "Bb", "Bl", "V0", "V1", "V2", "V3"});
  // On the top: A along y = 3/2 (x - 1), B along y = 5 - x/2; they cross at (13/4, 27/8) inside face [3,4] x [3,4].
  addCandidate(set, box, {L(0, 0, 6), L(1, 0, 6), L(5, 6, 6), L(6, 6, 6)});
  addCandidate(set, box, {L(0, 6, 6), L(0, 5, 6), L(6, 2, 6), L(6, 0, 6)});
  LayoutCheck lc = checkLayout(box.mesh, box.topo, set, allIds(set));
  EXPECT_EQ(lc.numCrossings(), 1);
  ASSERT_EQ(lc.patchOfFace.size(), size_t(box.topo.numFaces));
  const auto& lab = lc.patchOfFace;
  const int left = lab[faceAt(box, 0, 2.5, 3.5)], front = lab[faceAt(box, 2.5, 0, 3.5)];
  const int right = lab[faceAt(box, 6, 2.5, 3.5)], back = lab[faceAt(box, 2.5, 6, 3.5)];
  const int bottom = lab[faceAt(box, 2.5, 2.5, 0)];
  EXPECT_EQ(std::set<int>({left, front, right, back, bottom}).size(), 5u);
  for (int x = 0; x < 6; ++x)
    for (int y = 0; y < 6; ++y) {
      // The centroid (x + 1/2, y + 1/2) is on neither line (6x - 4y = 5 and 2x + 4y = 17 have no integer solution).
      const bool rightOfA = 6 * x - 4 * y > 5, aboveB = 2 * x + 4 * y > 17;
      const int expected = aboveB ? (rightOfA ? right : back) : (rightOfA ? front : left);
      EXPECT_EQ(lab[faceAt(box, x + 0.5, y + 0.5, 6)], expected) << "top face at " << x << ", " << y;
    }
}

TEST(Arrangement, BadInputIsRejectedWithTheCandidateNamed) {
  Box box = makeBox(3, 3, 3);
  CandidateSet set;
  addBoxEdges(set, box, {"Tf"});
  EXPECT_THROW(checkLayout(box.mesh, box.topo, set, {0, 0}), InputError);
  EXPECT_THROW(checkLayout(box.mesh, box.topo, set, {5}), InputError);
  Candidate bad = set.candidates[0];
  bad.id = 1;
  std::swap(bad.explicitPieces[0], bad.explicitPieces[1]); // pieces not joined
  set.candidates.push_back(bad);
  try {
    checkLayout(box.mesh, box.topo, set, {1});
    FAIL() << "no error";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("candidate 1"), std::string::npos) << err.what();
  }
}

TEST(Arrangement, OverlapPairsRejectPiecesOfMissingEdgesAndFaces) {
  Box box = makeBox(3, 3, 3);
  CandidateSet set;
  addBoxEdges(set, box, {"Tf", "Tr"});
  auto expectNamed = [&](const std::string& what) {
    try {
      findOverlapPairs(box.topo, set);
      FAIL() << "no error for " << what;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find("candidate 1 piece 1: " + what + " does not exist"), std::string::npos)
          << err.what();
    }
  };
  const PolylinePiece kept = set.candidates[1].explicitPieces[1];
  set.candidates[1].explicitPieces[1].halfedge = box.topo.numHalfedges;
  expectNamed("halfedge " + std::to_string(box.topo.numHalfedges));
  PolylinePiece face;
  face.face = box.topo.numFaces;
  set.candidates[1].explicitPieces[1] = face;
  expectNamed("face " + std::to_string(box.topo.numFaces));
  set.candidates[1].explicitPieces[1] = kept;
  EXPECT_TRUE(findOverlapPairs(box.topo, set).empty());
}

// ---------------------------------------------------------------------------------------------------------------
// Base complexes of generated and real meshes: the Y = 0 candidates.

} // namespace
