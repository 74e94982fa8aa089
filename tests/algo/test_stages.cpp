// Topology, initial separatrices, base complex (N1) and the STA sweep: hand-derived answers and real meshes.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <string>
#include <tuple>

#include "algo/candidates/candidates.h"
#include "algo/candidates/separatrices.h"
#include "algo/core/error.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "test_helpers.h"

using namespace ql;

namespace {

// N1 by a flood fill written against OpenMesh's own API (independent of QuadTopology and the tracer).
int floodFillPatches(const Mesh& m) {
  auto irregular = [&](Mesh::VertexHandle v) { return m.valence(v) != 4; };
  std::vector<char> cut(m.n_edges(), 0);
  for (auto v : m.vertices()) {
    if (!irregular(v)) continue;
    for (auto h : m.voh_range(v)) {
      auto g = h;
      for (;;) {
        cut[m.edge_handle(g).idx()] = 1;
        auto w = m.to_vertex_handle(g);
        if (irregular(w)) break;
        g = m.next_halfedge_handle(m.opposite_halfedge_handle(m.next_halfedge_handle(g)));
      }
    }
  }
  std::vector<int> label(m.n_faces(), -1);
  int count = 0;
  for (auto f : m.faces()) {
    if (label[f.idx()] >= 0) continue;
    std::vector<Mesh::FaceHandle> stack{f};
    label[f.idx()] = count;
    while (!stack.empty()) {
      auto g = stack.back();
      stack.pop_back();
      for (auto h : m.fh_range(g)) {
        if (cut[m.edge_handle(h).idx()]) continue;
        auto n = m.opposite_face_handle(h);
        if (n.is_valid() && label[n.idx()] < 0) {
          label[n.idx()] = count;
          stack.push_back(n);
        }
      }
    }
    ++count;
  }
  return count;
}

using FindKey = std::tuple<int, int, int, int, int>; // min port, max port, side (0 for Y = 0), X, Y

std::map<FindKey, int> countFinds(const QuadTopology& t, int maxWid = -1) {
  std::map<FindKey, int> count;
  for (int p = 0; p < int(t.ports.size()); ++p)
    for (StaSide s : {StaSide::Left, StaSide::Right})
      for (const StaFind& f : sweepPort(t, p, s, maxWid)) {
        if (f.port0 == f.port1) continue;
        ++count[FindKey(std::min(f.port0, f.port1), std::max(f.port0, f.port1), f.Y == 0 ? 0 : int(f.side), f.X,
                        f.Y)];
      }
  return count;
}

// The STAs of the definition (ALGORITHM.md 4) with X <= maxX and Y <= maxY, by brute force per rectangle.
std::set<FindKey> bruteForceStas(const QuadTopology& t, int maxX, int maxY) {
  std::set<FindKey> out;
  for (int p = 0; p < int(t.ports.size()); ++p) {
    for (StaSide s : {StaSide::Left, StaSide::Right}) {
      const bool left = s == StaSide::Left;
      // Chart grid: vertex and x-direction at (i, j), walked without any stopping rule except irregularity.
      const int W = maxX + 1, H = maxY + 1;
      std::vector<int> vert(W * H, -1), hx(W * H, -1), arrive(W * H, -1);
      int e0 = t.ports[p];
      // Row 0 and column 1 up.
      for (int j = 0; j < H; ++j) {
        int h;
        if (j == 0) {
          h = e0;
        } else {
          int below = hx[1 + (j - 1) * W];
          if (below < 0) break;
          h = left ? t.left(below) : t.right(below);
          // h arrives at (1, j) from (1, j-1); the x-direction there:
        }
        int v = t.to[h];
        vert[1 + j * W] = v;
        if (t.irregular(v)) break;
        int x = (j == 0) ? t.straight(e0) : (left ? t.upLeft(hx[1 + (j - 1) * W]) : t.upRight(hx[1 + (j - 1) * W]));
        hx[1 + j * W] = x;
        for (int i = 2; i < W; ++i) {
          int prev = hx[(i - 1) + j * W];
          int w = t.to[prev];
          vert[i + j * W] = w;
          arrive[i + j * W] = prev;
          if (t.irregular(w)) break;
          hx[i + j * W] = t.straight(prev);
        }
      }
      for (int Y = 0; Y <= maxY; ++Y) {
        for (int X = (Y == 0 ? 1 : 2); X <= maxX; ++X) {
          int corner = vert[X + Y * W];
          if (corner < 0 || !t.irregular(corner)) continue;
          bool ok = true;
          std::set<int> seen;
          for (int j = 0; j <= Y && ok; ++j)
            for (int i = 1; i <= X - 1 && ok; ++i) {
              int v = vert[i + j * W];
              if (v < 0 || t.irregular(v)) ok = false;
              else if (Y >= 1 && !seen.insert(v).second) ok = false;
            }
          if (!ok) continue;
          int e1 = (X == 1) ? (e0 ^ 1) : (arrive[X + Y * W] ^ 1);
          if (X == 1 && Y == 0) e1 = e0 ^ 1;
          int p1 = t.portOfHalfedge[e1];
          if (p1 < 0 || p1 == p) continue;
          out.insert(FindKey(std::min(p, p1), std::max(p, p1), Y == 0 ? 0 : int(s), X, Y));
        }
      }
    }
  }
  return out;
}

} // namespace

TEST(Stages, CubePortsSeparatricesAndN1) {
  for (int n : {1, 2, 3, 5, 8}) {
    Mesh m = makeSubdividedCube(n);
    QuadTopology t = buildQuadTopology(m);
    EXPECT_EQ(t.euler, 2);
    EXPECT_EQ(t.genus, 0);
    EXPECT_EQ(t.irregularVertices.size(), 8u) << "n = " << n;
    EXPECT_EQ(t.ports.size(), 24u) << "n = " << n;
    InitialLayout in = traceInitialSeparatrices(t);
    EXPECT_EQ(in.separatrices.size(), 12u) << "n = " << n;
    EXPECT_EQ(in.numPatches, 6) << "n = " << n;
    EXPECT_EQ(in.energy, 12 * n) << "n = " << n;
  }
}

TEST(Stages, PortsAreCounterClockwiseAtEachVertex) {
  Mesh m = makeSubdividedCube(3);
  QuadTopology t = buildQuadTopology(m);
  for (int p = 0; p + 1 < int(t.ports.size()); ++p) {
    int v = t.from(t.ports[p]);
    if (t.from(t.ports[p + 1]) != v) continue;
    EXPECT_EQ(t.ports[p + 1], t.left(t.ports[p])) << "port " << p;
  }
}

// Hand derivation for the n x n cube (n >= 2): from a port along a cube edge, each side's chart is the ring of
// four faces around that edge's axis. Row 0 ends at the next corner (X = n); rows n, 2n, 3n end at the far corners
// of the ring's faces at column n; at row 4n column 1 meets row 0 again, which stops the sweep. So each port and
// side finds (n,0), (n,n), (n,2n), (n,3n): 12 initial separatrices and 24 * 2 * 3 / 2 = 72 STAs with Y >= 1.
TEST(Stages, CubeStasHandDerived) {
  for (int n : {2, 3, 4, 6}) {
    Mesh m = makeSubdividedCube(n);
    QuadTopology t = buildQuadTopology(m);
    for (int p = 0; p < int(t.ports.size()); ++p)
      for (StaSide s : {StaSide::Left, StaSide::Right}) {
        std::vector<StaFind> f = sweepPort(t, p, s);
        ASSERT_EQ(f.size(), 4u) << "n " << n << " port " << p;
        for (int k = 0; k < 4; ++k) {
          EXPECT_EQ(f[k].X, n);
          EXPECT_EQ(f[k].Y, k * n);
        }
      }
    CandidateSet cs = findCandidates(t);
    EXPECT_EQ(cs.stats.count, 84) << "n = " << n;
    EXPECT_EQ(cs.stats.wid0, 12);
    EXPECT_EQ(cs.stats.staLeft, 36);
    EXPECT_EQ(cs.stats.staRight, 36);
    for (const Candidate& c : cs.candidates) EXPECT_EQ(candidateEnergy(c, 1000), 1000 * n + 1000 * c.Y);
  }
}

TEST(Stages, CubeOfOneQuadPerFaceHasOnlyInitialSeparatrices) {
  Mesh m = makeSubdividedCube(1);
  QuadTopology t = buildQuadTopology(m);
  CandidateSet cs = findCandidates(t);
  EXPECT_EQ(cs.stats.count, 12);
  EXPECT_EQ(cs.stats.widPositive, 0);
}

TEST(Stages, MaxWidLimitsTheSweep) {
  Mesh m = makeSubdividedCube(3);
  QuadTopology t = buildQuadTopology(m);
  CandidateOptions o;
  o.maxWid = 3;
  CandidateSet cs = findCandidates(t, o);
  EXPECT_EQ(cs.stats.count, 12 + 24); // Y in {0, 3}
  for (const Candidate& c : cs.candidates) EXPECT_LE(c.Y, 3);
}

TEST(Stages, GeodesicPiecesAreConnected) {
  Mesh m = makeSubdividedCube(5);
  QuadTopology t = buildQuadTopology(m);
  CandidateSet cs = findCandidates(t);
  for (const Candidate& c : cs.candidates) {
    const std::vector<PolylinePiece> pieces = candidatePieces(t, c);
    ASSERT_FALSE(pieces.empty());
    ASSERT_TRUE(pieces.front().isEdge());
    EXPECT_EQ(pieces.front().halfedge, c.halfedge0);
    ASSERT_TRUE(pieces.back().isEdge());
    EXPECT_EQ(pieces.back().halfedge, c.halfedge1 ^ 1);
    auto pts = candidatePolyline3d(m, t, c, 1);
    for (size_t i = 0; i + 1 < pts.size(); ++i) EXPECT_LT((pts[i + 1] - pts[i]).norm(), 1.0) << "candidate " << c.id;
    EXPECT_EQ(pts.back(), m.point(Mesh::VertexHandle(c.vertex1)));
  }
}

TEST(Stages, RealMeshesInitialSeparatricesPairPortsAndN1MatchesFloodFill) {
  QL_SKIP_WITHOUT_MESHES();
  for (const std::string& file : qltest::realMeshes(4u << 20)) {
    SCOPED_TRACE(file);
    Mesh m = loadQuadMesh(file);
    QuadTopology t = buildQuadTopology(m);
    InitialLayout in = traceInitialSeparatrices(t);
    std::vector<int> uses(t.ports.size(), 0);
    for (const auto& s : in.separatrices) {
      ++uses[s.port0];
      ++uses[s.port1];
      EXPECT_EQ(t.portOfHalfedge[s.halfedges.back() ^ 1], s.port1);
    }
    for (size_t p = 0; p < uses.size(); ++p) EXPECT_EQ(uses[p], 1) << "port " << p;
    EXPECT_EQ(in.separatrices.size() * 2, t.ports.size());
    EXPECT_EQ(in.numPatches, floodFillPatches(m));
  }
}

TEST(Stages, KnownBaseComplexSizes) {
  QL_SKIP_WITHOUT_MESHES();
  const std::pair<const char*, int> known[] = {
      {"fandisk_quad.obj", 330}, {"bunny_quad.obj", 1843}, {"botijo_miq_quad.obj", 485}};
  for (auto& k : known) {
    std::string path = qltest::meshDir() + "/" + k.first;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " is absent";
    Mesh m = loadQuadMesh(path);
    QuadTopology t = buildQuadTopology(m);
    EXPECT_EQ(traceInitialSeparatrices(t).numPatches, k.second) << k.first;
  }
}

TEST(Stages, RealMeshesEverySTAFoundFromBothDiagonalPorts) {
  QL_SKIP_WITHOUT_MESHES();
  for (const std::string& file : qltest::realMeshes(2u << 20)) {
    SCOPED_TRACE(file);
    Mesh m = loadQuadMesh(file);
    QuadTopology t = buildQuadTopology(m);
    auto count = countFinds(t);
    int bad = 0;
    for (auto& kv : count) {
      int want = std::get<4>(kv.first) == 0 ? 4 : 2;
      if (kv.second != want && ++bad <= 5)
        ADD_FAILURE() << "STA ports " << std::get<0>(kv.first) << "," << std::get<1>(kv.first) << " side "
                      << std::get<2>(kv.first) << " (" << std::get<3>(kv.first) << "," << std::get<4>(kv.first)
                      << ") found " << kv.second << " times, expected " << want;
    }
    EXPECT_EQ(bad, 0);
  }
}

TEST(Stages, SweepFindsExactlyTheSTAsOfTheDefinition) {
  std::vector<Mesh> meshes;
  meshes.push_back(makeSubdividedCube(4));
  if (!qltest::meshDir().empty())
    for (const char* name : {"bunny_qf_1k.obj", "cup_qf_1k.obj", "fandisk_qf_1k.obj", "duck_miq_8_quad.obj"}) {
      std::string path = qltest::meshDir() + "/" + name;
      if (std::filesystem::exists(path)) meshes.push_back(loadQuadMesh(path));
    }
  const int maxX = 10, maxY = 10;
  for (size_t k = 0; k < meshes.size(); ++k) {
    SCOPED_TRACE("mesh " + std::to_string(k));
    QuadTopology t = buildQuadTopology(meshes[k]);
    std::set<FindKey> brute = bruteForceStas(t, maxX, maxY);
    std::set<FindKey> swept;
    for (auto& kv : countFinds(t, maxY))
      if (std::get<3>(kv.first) <= maxX) swept.insert(kv.first);
    EXPECT_EQ(brute, swept);
    EXPECT_FALSE(brute.empty());
  }
}

// Soundness at every size: each candidate's rectangle, walked directly, has regular, pairwise distinct interior
// positions (columns 1..X-1, rows 0..Y) and its corner is the far port's vertex. Catches charts that wind round
// the surface and meet a vertex three or more times.
TEST(Stages, EveryCandidateSatisfiesTheDefinition) {
  std::vector<Mesh> meshes;
  meshes.push_back(makeSpiralBlob());
  for (const std::string& f : qltest::realMeshes(1u << 20)) meshes.push_back(loadQuadMesh(f));
  for (size_t k = 0; k < meshes.size(); ++k) {
    QuadTopology t = buildQuadTopology(meshes[k]);
    CandidateSet cs = findCandidates(t);
    int bad = 0;
    for (const Candidate& c : cs.candidates) {
      if (c.Y == 0) continue;
      const bool left = c.side == StaSide::Left;
      std::set<int> seen;
      bool ok = true;
      int hx1 = t.straight(c.halfedge0), h = -1;
      for (int j = 0; j <= c.Y && ok; ++j) {
        if (j > 0) hx1 = left ? t.upLeft(hx1) : t.upRight(hx1);
        h = hx1;
        for (int i = 1; i <= c.X - 1 && ok; ++i) {
          int v = t.from(h);
          if (t.irregular(v) || !seen.insert(v).second) ok = false;
          if (i < c.X - 1) h = t.straight(h);
        }
      }
      if (ok && (h ^ 1) != c.halfedge1) ok = false;
      if (!ok && ++bad <= 3) ADD_FAILURE() << "mesh " << k << " candidate " << c.id << " (" << c.X << "," << c.Y << ")";
    }
    EXPECT_EQ(bad, 0) << "mesh " << k;
  }
}

namespace {

// Small meshes whose candidates have face pieces (Y >= 1, X > 2) as well as edge-only ones.
std::vector<std::pair<std::string, Mesh>> smallPieceMeshes() {
  std::vector<std::pair<std::string, Mesh>> out;
  out.emplace_back("cube 5", makeSubdividedCube(5));
  out.emplace_back("torus", makeTorusWithDefects());
  out.emplace_back("spiral blob", makeSpiralBlob());
  if (!qltest::meshDir().empty()) {
    const std::string p = qltest::meshDir() + "/bunny_qf_1k.obj";
    if (std::filesystem::exists(p)) out.emplace_back("bunny_qf_1k", loadQuadMesh(p));
  }
  return out;
}

} // namespace

// The straight segment (1,0)->(X-1,Y) crosses (X-2) + Y - gcd(X-2, Y) chart cells, one face piece each; the edge
// pieces are the two port edges, or the X edges of a straight walk (Y = 0), or the Y + 2 edges of a column (X = 2).
TEST(Stages, GeodesicPieceCountsAreTheCellsTheSegmentCrosses) {
  int withFacePieces = 0;
  for (const auto& [name, mesh] : smallPieceMeshes()) {
    QuadTopology t = buildQuadTopology(mesh);
    CandidateSet cs = findCandidates(t);
    for (const Candidate& c : cs.candidates) {
      int faces = 0, edges = 0;
      for (const PolylinePiece& p : candidatePieces(t, c))
        (p.isEdge() ? edges : faces) += 1;
      int wantFaces = 0, wantEdges = 2;
      if (c.Y == 0) {
        wantEdges = c.X;
      } else if (c.X == 2) {
        wantEdges = c.Y + 2;
      } else {
        wantFaces = (c.X - 2) + c.Y - std::gcd(c.X - 2, c.Y);
      }
      EXPECT_EQ(faces, wantFaces) << name << " candidate " << c.id << " (" << c.X << "," << c.Y << ")";
      EXPECT_EQ(edges, wantEdges) << name << " candidate " << c.id << " (" << c.X << "," << c.Y << ")";
      withFacePieces += faces > 0 ? 1 : 0;
    }
  }
  EXPECT_GT(withFacePieces, 0);
}

// The face index built by findCandidates lists, for each face, exactly the candidates with a face piece in it or an
// edge piece on one of its edges, ascending and once each; built from explicit copies of the pieces it is the same.
TEST(Stages, FaceIndexListsTheFacesOfEachCandidatesPieces) {
  for (const auto& [name, mesh] : smallPieceMeshes()) {
    QuadTopology t = buildQuadTopology(mesh);
    CandidateSet cs = findCandidates(t);
    const int n = int(cs.candidates.size());
    ASSERT_TRUE(cs.index.builtFor(n, t.numFaces)) << name;
    std::vector<std::set<int>> want(t.numFaces);
    for (const Candidate& c : cs.candidates)
      for (const PolylinePiece& p : candidatePieces(t, c)) {
        if (!p.isEdge()) {
          want[p.face].insert(c.id);
          continue;
        }
        for (int h : {p.halfedge, p.halfedge ^ 1})
          if (t.face[h] >= 0) want[t.face[h]].insert(c.id);
      }
    const CandidateIndex& idx = cs.index;
    ASSERT_EQ(idx.faceOffsets.front(), 0) << name;
    ASSERT_EQ(size_t(idx.faceOffsets.back()), idx.faceCandidates.size()) << name;
    for (int f = 0; f < t.numFaces; ++f) {
      std::vector<int> got(idx.faceCandidates.begin() + idx.faceOffsets[f],
                           idx.faceCandidates.begin() + idx.faceOffsets[f + 1]);
      EXPECT_EQ(got, std::vector<int>(want[f].begin(), want[f].end())) << name << " face " << f;
    }
    std::vector<Candidate> copies = cs.candidates;
    for (Candidate& c : copies) c.explicitPieces = candidatePieces(t, c);
    CandidateIndex fromExplicit = buildCandidateIndex(t, copies);
    EXPECT_TRUE(fromExplicit.builtFor(n, t.numFaces)) << name;
    EXPECT_EQ(fromExplicit.faceOffsets, idx.faceOffsets) << name;
    EXPECT_EQ(fromExplicit.faceCandidates, idx.faceCandidates) << name;
  }
}

TEST(Stages, CandidatePiecesUsesExplicitPiecesAndRejectsAnUnusableChart) {
  Mesh m = makeSubdividedCube(3);
  QuadTopology t = buildQuadTopology(m);
  CandidateSet cs = findCandidates(t);
  ASSERT_FALSE(cs.candidates.empty());
  Candidate c = cs.candidates[0];
  PolylinePiece only;
  only.halfedge = c.halfedge0;
  c.explicitPieces = {only};
  std::vector<PolylinePiece> got = candidatePieces(t, c);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].halfedge, c.halfedge0);
  // Appending keeps what is there.
  appendCandidatePieces(t, c, got);
  EXPECT_EQ(got.size(), 2u);
  Candidate handMade;
  handMade.id = 7; // no explicit pieces and no chart
  try {
    candidatePieces(t, handMade);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("candidate 7"), std::string::npos) << e.what();
  }
  Candidate noSide = cs.candidates[0];
  noSide.id = 8;
  noSide.Y = 1;
  noSide.X = 3;
  noSide.side = StaSide::None;
  EXPECT_THROW(candidatePieces(t, noSide), InputError);
}
