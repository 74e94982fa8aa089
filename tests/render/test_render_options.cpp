// The parsed options of `quadlayout render`: the solver's limits and the checks done before any computation.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/cli/cli_args.h"
#include "app/cli/render_options.h"

namespace {

ql::RenderOptions parse(std::vector<std::string> extra) {
  std::vector<std::string> args{"default", "--stage", "layout", "--out", "figure.png"};
  args.insert(args.end(), extra.begin(), extra.end());
  return ql::parseRenderOptions(args);
}

// Without --time-limit a render's solve stops where `solve`'s does (60 s); 0 means no limit, as for `solve`.
TEST(RenderOptions, TimeLimitDefaultsToSolvesSixtySeconds) {
  EXPECT_EQ(ql::kDefaultTimeLimitSeconds, 60.0);
  EXPECT_EQ(parse({}).solver.timeLimitSeconds, 60.0);
  EXPECT_EQ(parse({"--time-limit", "2.5"}).solver.timeLimitSeconds, 2.5);
  EXPECT_LT(parse({"--time-limit", "0"}).solver.timeLimitSeconds, 0) << "0: no limit";
  EXPECT_THROW(parse({"--time-limit", "-1"}), ql::UsageError);
  EXPECT_THROW(parse({"--time-limit", "soon"}), ql::UsageError);
  EXPECT_EQ(parse({"--node-limit", "7"}).solver.nodeLimit, 7);
}

// --threads sets the solver's threads; without it every core.
TEST(RenderOptions, ThreadsDefaultToEveryCore) {
  EXPECT_EQ(parse({}).solver.threads, ql::defaultThreads());
  EXPECT_GE(ql::defaultThreads(), 1);
  EXPECT_EQ(parse({"--threads", "3"}).solver.threads, 3);
  for (const char* bad : {"0", "-2", "many", "1025"})
    EXPECT_THROW(parse({"--threads", bad}), ql::UsageError) << bad;
}

TEST(RenderOptions, StageCameraAndSizeAreParsed) {
  const ql::RenderOptions o = parse({"--width", "64", "--height", "48", "--up", "z", "--ortho", "--view", "cam.json"});
  EXPECT_EQ(o.mesh, "default");
  EXPECT_EQ(o.out, "figure.png");
  EXPECT_EQ(o.view.stage, ql::Stage::Layout);
  EXPECT_EQ(o.shot.width, 64);
  EXPECT_EQ(o.shot.height, 48);
  EXPECT_EQ(o.upAxis, 2);
  EXPECT_TRUE(o.orthographic);
  EXPECT_EQ(o.viewFile, "cam.json");
  EXPECT_TRUE(o.saveViewFile.empty());
  EXPECT_TRUE(ql::parseRenderOptions({"--help"}).help);
  EXPECT_THROW(ql::parseRenderOptions({"default", "--out", "figure.png"}), ql::UsageError) << "missing --stage";
  EXPECT_THROW(parse({"--view", ""}), ql::UsageError);
}

} // namespace
