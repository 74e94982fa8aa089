// The STA types of the paper's Figure 3 and the left/right distinction of Figure 4, on a box whose three edge
// lengths differ, so that every (X, Y) tells which face and which side a sweep went to.
#include <gtest/gtest.h>

#include <map>
#include <tuple>

#include "algo/candidates/candidates.h"
#include "algo/mesh/quad_topology.h"

using namespace ql;

namespace {

// A closed box of A x B x C quads (faces counter-clockwise seen from outside); `index` maps lattice points.
struct Box {
  Mesh mesh;
  std::map<std::tuple<int, int, int>, int> index;
};

Box makeBox(int A, int B, int C) {
  Box box;
  const int dims[3] = {A, B, C};
  auto vertex = [&](int x, int y, int z) -> Mesh::VertexHandle {
    auto key = std::make_tuple(x, y, z);
    auto it = box.index.find(key);
    if (it != box.index.end()) return Mesh::VertexHandle(it->second);
    auto v = box.mesh.add_vertex(Mesh::Point(x, y, z));
    box.index[key] = v.idx();
    return v;
  };
  for (int d = 0; d < 3; ++d) {
    const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
    for (int side = 0; side < 2; ++side) {
      for (int u = 0; u < dims[e1]; ++u)
        for (int v = 0; v < dims[e2]; ++v) {
          Mesh::VertexHandle q[4];
          const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
          for (int k = 0; k < 4; ++k) {
            int p[3];
            p[d] = side ? dims[d] : 0;
            p[e1] = u + du[k];
            p[e2] = v + dv[k];
            q[k] = vertex(p[0], p[1], p[2]);
          }
          if (side) box.mesh.add_face(q[0], q[1], q[2], q[3]);
          else box.mesh.add_face(q[0], q[3], q[2], q[1]);
        }
    }
  }
  return box;
}

std::vector<std::pair<int, int>> sweepXY(const QuadTopology& t, int port, StaSide s) {
  std::vector<std::pair<int, int>> out;
  for (const StaFind& f : sweepPort(t, port, s)) out.push_back({f.X, f.Y});
  return out;
}

} // namespace

// From the corner O = (0,0,0) of a 3 x 4 x 5 box. A port's chart on one side is the ring of four faces around
// its edge's axis: rows end at the far corners of the ring's faces, so Y runs through the widths of the faces
// met in turn; on the other side the ring is met in the other order.
// Port +x: left is the y = 0 face (rows along +z, width C = 5), then z = C (B = 4), then y = B (5), then z = 0.
// Port +y: left is the z = 0 face (rows along +x, width A = 3), then x = A (C = 5), ...
// Port +z: left is the x = 0 face (rows along +y, width B = 4), then y = B (A = 3), ...
TEST(StaTypes, BoxCornerPortsLeftAndRight) {
  const int A = 3, B = 4, C = 5;
  Box box = makeBox(A, B, C);
  QuadTopology t = buildQuadTopology(box.mesh);
  ASSERT_EQ(t.euler, 2);
  ASSERT_EQ(t.ports.size(), 24u);
  const int O = box.index.at({0, 0, 0});
  auto portTo = [&](int x, int y, int z) {
    const int w = box.index.at({x, y, z});
    for (int h : t.outgoing(O))
      if (t.to[h] == w) return t.portOfHalfedge[h];
    return -1;
  };
  const int px = portTo(1, 0, 0), py = portTo(0, 1, 0), pz = portTo(0, 0, 1);
  ASSERT_GE(px, 0);
  ASSERT_GE(py, 0);
  ASSERT_GE(pz, 0);
  using V = std::vector<std::pair<int, int>>;
  EXPECT_EQ(sweepXY(t, px, StaSide::Left), (V{{A, 0}, {A, C}, {A, C + B}, {A, 2 * C + B}}));
  EXPECT_EQ(sweepXY(t, px, StaSide::Right), (V{{A, 0}, {A, B}, {A, B + C}, {A, 2 * B + C}}));
  EXPECT_EQ(sweepXY(t, py, StaSide::Left), (V{{B, 0}, {B, A}, {B, A + C}, {B, 2 * A + C}}));
  EXPECT_EQ(sweepXY(t, py, StaSide::Right), (V{{B, 0}, {B, C}, {B, C + A}, {B, 2 * C + A}}));
  EXPECT_EQ(sweepXY(t, pz, StaSide::Left), (V{{C, 0}, {C, B}, {C, B + A}, {C, 2 * B + A}}));
  EXPECT_EQ(sweepXY(t, pz, StaSide::Right), (V{{C, 0}, {C, A}, {C, A + B}, {C, 2 * A + B}}));
}

// Figure 3's four types on one face: the y = 0 face (x in [0, A], z in [0, C]) with corners O, P = (A,0,0),
// Q = (A,0,C), R = (0,0,C). Diagonal O-Q: from O along +x the face is on the left (X = A, Y = C); from O along
// +z it is on the right (X = C, Y = A). Diagonal P-R: from P along -x the face is on the right, from P along +z
// on the left. Each STA is found from both diagonal ports, with the far port pointing back along the same axis.
TEST(StaTypes, FourTypesOnOneFace) {
  const int A = 3, B = 4, C = 5;
  Box box = makeBox(A, B, C);
  QuadTopology t = buildQuadTopology(box.mesh);
  auto port = [&](std::tuple<int, int, int> from, std::tuple<int, int, int> to) {
    const int v = box.index.at(from), w = box.index.at(to);
    for (int h : t.outgoing(v))
      if (t.to[h] == w) return t.portOfHalfedge[h];
    return -1;
  };
  struct Expect {
    int e0, e1;
    StaSide side;
    int X, Y;
  };
  const Expect cases[] = {
      {port({0, 0, 0}, {1, 0, 0}), port({A, 0, C}, {A - 1, 0, C}), StaSide::Left, A, C},  // O-Q, x along +x
      {port({0, 0, 0}, {0, 0, 1}), port({A, 0, C}, {A, 0, C - 1}), StaSide::Right, C, A}, // O-Q, x along +z
      {port({A, 0, 0}, {A - 1, 0, 0}), port({0, 0, C}, {1, 0, C}), StaSide::Right, A, C}, // P-R, x along -x
      {port({A, 0, 0}, {A, 0, 1}), port({0, 0, C}, {0, 0, C - 1}), StaSide::Left, C, A},  // P-R, x along +z
  };
  CandidateSet cs = findCandidates(t);
  for (const Expect& e : cases) {
    ASSERT_GE(e.e0, 0);
    ASSERT_GE(e.e1, 0);
    for (int from : {e.e0, e.e1}) {
      const int to = from == e.e0 ? e.e1 : e.e0;
      bool found = false;
      for (const StaFind& f : sweepPort(t, from, e.side))
        if (f.port1 == to && f.X == e.X && f.Y == e.Y) found = true;
      EXPECT_TRUE(found) << "port " << from << " -> " << to;
    }
    int kept = 0;
    for (const Candidate& c : cs.candidates)
      if (std::min(c.port0, c.port1) == std::min(e.e0, e.e1) && std::max(c.port0, c.port1) == std::max(e.e0, e.e1) &&
          c.side == e.side && c.X == e.X && c.Y == e.Y)
        ++kept;
    EXPECT_EQ(kept, 1);
  }
}
