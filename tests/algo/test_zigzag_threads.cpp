// The zig-zag search on several threads (CandidateOptions::threads): the ports' searches run side by side, and the
// candidates, their pieces and the counts are those of one thread. Also run under ThreadSanitizer (test_tsan).
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "algo/candidates/candidates.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "family_helpers.h"
#include "test_helpers.h"

using namespace ql;

namespace {

void expectSameCandidates(const CandidateSet& a, const CandidateSet& b) {
  ASSERT_EQ(a.candidates.size(), b.candidates.size());
  EXPECT_EQ(a.stats.zigzag, b.stats.zigzag);
  EXPECT_EQ(a.stats.zigzagDominated, b.stats.zigzagDominated);
  EXPECT_EQ(a.stats.zigzagSelfOverlap, b.stats.zigzagSelfOverlap);
  EXPECT_EQ(a.stats.zigzagBudgetStops, b.stats.zigzagBudgetStops);
  for (size_t i = 0; i < a.candidates.size(); ++i) {
    const Candidate &x = a.candidates[i], &y = b.candidates[i];
    EXPECT_EQ(std::tie(x.port0, x.port1, x.X, x.Y, x.zigzag, x.immersed),
              std::tie(y.port0, y.port1, y.X, y.Y, y.zigzag, y.immersed)) << "candidate " << i;
    ASSERT_EQ(x.explicitPieces.size(), y.explicitPieces.size()) << "candidate " << i;
    for (size_t k = 0; k < x.explicitPieces.size(); ++k) {
      const PolylinePiece &p = x.explicitPieces[k], &q = y.explicitPieces[k];
      EXPECT_TRUE(p.halfedge == q.halfedge && p.face == q.face && p.a.u == q.a.u && p.a.v == q.a.v &&
                  p.b.u == q.b.u && p.b.v == q.b.v)
          << "candidate " << i << " piece " << k;
    }
  }
}

} // namespace

TEST(ZigzagThreads, TheCandidatesDoNotDependOnTheThreads) {
  // The generated meshes always, the real ones when present.
  const auto meshes = qltest::closedTestMeshesAnd({"spot_qf_1k.obj", "fandisk_bommes_quad.obj"});
  int zigzags = 0;
  for (const auto& [name, mesh] : meshes) {
    SCOPED_TRACE(name);
    const QuadTopology t = buildQuadTopology(mesh);
    CandidateOptions o;
    o.family = CandidateFamily::Zigzag;
    const CandidateSet one = findCandidates(t, o);
    zigzags += one.stats.zigzag;
    for (int threads : {2, 3, 64}) {
      SCOPED_TRACE(threads);
      o.threads = threads;
      expectSameCandidates(one, findCandidates(t, o));
    }
  }
  EXPECT_GT(zigzags, 0);
}
