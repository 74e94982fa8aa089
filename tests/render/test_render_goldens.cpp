// Every stage of three procedural meshes rendered headlessly at 160 x 120 and compared with golden PNGs
// (per-channel tolerance plus a cap on the fraction of differing pixels), and comparisons that must fail.
#include <gtest/gtest.h>

#include <tuple>

#include "tests/render/render_fixture.h"

namespace {

using qlrender::checkGolden;
using qlrender::compareWithGolden;

struct GoldenCase {
  std::string mesh;
  ql::Stage stage;
};

std::string caseName(const GoldenCase& c) {
  return c.mesh + "_" + ql::stageName(c.stage);
}

class StageGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(StageGolden, MatchesGoldenImage) {
  QL_REQUIRE_RENDERER();
  const GoldenCase& c = GetParam();
  ql::StageView view;
  view.stage = c.stage;
  view.port = 0;
  view.step = 0; // the root relaxation: the last step depends on the search order, the first much less
  view.tie = c.mesh == "zigzag" ? 1 : 0; // the zigzag's second layout (it has four)
  ql::Image img = qlrender::renderStage(qlrender::testMesh(c.mesh), view);
  ASSERT_EQ(img.width, 160);
  ASSERT_EQ(img.height, 120);
  auto r = checkGolden(caseName(c), img);
  EXPECT_TRUE(r.match) << caseName(c) << ": " << r.message;
  if (r.regenerated) std::printf("%s\n", r.message.c_str());
}

std::vector<GoldenCase> allCases() {
  std::vector<GoldenCase> cases;
  for (const char* mesh : {"cube3", "torus", "zigzag"})
    for (int s = 0; s < ql::kStageCount; ++s)
      cases.push_back({mesh, ql::Stage(s)});
  return cases;
}

INSTANTIATE_TEST_SUITE_P(AllStages, StageGolden, ::testing::ValuesIn(allCases()),
                         [](const ::testing::TestParamInfo<GoldenCase>& info) { return caseName(info.param); });

// The comparison must notice a different picture: the ports stage is not the mesh stage.
TEST(GoldenComparison, DifferentStageIsDetected) {
  QL_REQUIRE_RENDERER();
  ql::StageView meshView, portsView;
  portsView.stage = ql::Stage::Ports;
  auto& cube = qlrender::testMesh("cube3");
  ql::Image a = qlrender::renderStage(cube, meshView), b = qlrender::renderStage(cube, portsView);
  auto r = compareWithGolden(b, a);
  EXPECT_FALSE(r.match) << r.message;
  EXPECT_GT(r.comparison.differingPixels, 0);
}

// A small blemish (a 12 x 12 block) must exceed the cap; an identical image must match.
TEST(GoldenComparison, SmallBlockChangeIsDetectedAndIdenticalMatches) {
  QL_REQUIRE_RENDERER();
  ql::Image a = qlrender::renderStage(qlrender::testMesh("cube3"), ql::StageView());
  ql::Image b = a;
  for (int y = 50; y < 62; ++y)
    for (int x = 70; x < 82; ++x) {
      uint8_t* p = b.pixel(x, y);
      p[0] = uint8_t(255 - p[0]);
      p[1] = uint8_t(p[1] / 3);
    }
  auto changed = compareWithGolden(b, a);
  EXPECT_FALSE(changed.match) << changed.message;
  EXPECT_EQ(changed.comparison.differingPixels, 144) << changed.message;
  EXPECT_TRUE(compareWithGolden(a, a).match);
  EXPECT_EQ(compareWithGolden(a, a).comparison.maxChannelDifference, 0);
}

// A size mismatch is a failure, not a crash.
TEST(GoldenComparison, SizeMismatchFails) {
  ql::Image a, b;
  a.width = 4, a.height = 4, a.rgba.assign(64, 0);
  b.width = 4, b.height = 5, b.rgba.assign(80, 0);
  auto r = compareWithGolden(a, b);
  EXPECT_FALSE(r.match);
  EXPECT_FALSE(r.comparison.sameSize);
}

// Rendering is deterministic: the same stage twice gives the same pixels.
TEST(GoldenComparison, RenderingIsDeterministic) {
  QL_REQUIRE_RENDERER();
  ql::StageView v;
  v.stage = ql::Stage::Initial;
  auto& torus = qlrender::testMesh("torus");
  ql::Image a = qlrender::renderStage(torus, v), b = qlrender::renderStage(torus, v);
  EXPECT_EQ(a.rgba, b.rgba);
}

} // namespace
