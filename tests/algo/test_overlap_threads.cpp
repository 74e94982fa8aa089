// The overlap pairs (findOverlapPairs) listed on several threads are those of one thread. Also run under
// ThreadSanitizer (test_tsan).
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "algo/arrangement/arrangement_overlaps.h"
#include "algo/candidates/candidates.h"
#include "algo/mesh/mesh_io.h"
#include "algo/mesh/quad_topology.h"
#include "family_helpers.h"
#include "test_helpers.h"

using namespace ql;

TEST(OverlapPairs, DoNotDependOnTheThreads) {
  // The generated meshes always, the real ones when present.
  const auto meshes = qltest::closedTestMeshesAnd({"spot_qf_1k.obj", "penguin_catmullclark_L2.obj"});
  size_t pairs = 0;
  for (const auto& [name, mesh] : meshes) {
    SCOPED_TRACE(name);
    const QuadTopology t = buildQuadTopology(mesh);
    for (CandidateFamily family : {CandidateFamily::Paper, CandidateFamily::Zigzag}) {
      const CandidateSet set = findCandidates(t, qltest::familyOptions(family));
      const std::vector<std::pair<int, int>> one = findOverlapPairs(t, set);
      pairs += one.size();
      for (int threads : {2, 3, 64}) EXPECT_EQ(findOverlapPairs(t, set, threads), one) << threads << " threads";
    }
  }
  EXPECT_GT(pairs, 0u);
}
