// `quadlayout render` as a user runs it: exit codes, one-line errors, no half-written PNG, saved views.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/image.h"
#include "tests/render/render_fixture.h"

namespace {

namespace fs = std::filesystem;

struct CliRun {
  int code = -1;
  std::string err;
};

fs::path workDir() {
  fs::path p = fs::path(qlrender::outputDir()) / "cli";
  fs::create_directories(p);
  return p;
}

CliRun render(const std::string& args) {
  // One file per test process: ctest runs the tests of this file in parallel processes.
  fs::path errFile = workDir() / ("stderr_" + std::to_string(::getpid()) + ".txt");
  std::string cmd = std::string("\"") + QL_BINARY + "\" render " + args + " >/dev/null 2>\"" + errFile.string() + "\"";
  int status = std::system(cmd.c_str());
  CliRun r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(errFile);
  std::stringstream ss;
  ss << in.rdbuf();
  r.err = ss.str();
  in.close();
  fs::remove(errFile);
  return r;
}

int lines(const std::string& s) {
  int n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

#define QL_REQUIRE_BINARY()                                                                                            \
  QL_REQUIRE_RENDERER();                                                                                               \
  if (!fs::exists(QL_BINARY)) GTEST_FAIL() << "quadlayout binary " << QL_BINARY << " was not built"

TEST(RenderCommand, WritesPngOfRequestedSize) {
  QL_REQUIRE_BINARY();
  fs::path out = workDir() / "default_mesh.png";
  fs::remove(out);
  CliRun r = render("default --stage mesh --width 64 --height 48 --supersample 1 --out \"" + out.string() + "\"");
  ASSERT_EQ(r.code, 0) << r.err;
  ql::Image img = ql::readPng(out.string());
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
}

TEST(RenderCommand, UnknownStageIsUsageErrorWithoutOutput) {
  QL_REQUIRE_BINARY();
  fs::path out = workDir() / "bad_stage.png";
  fs::remove(out);
  CliRun r = render("default --stage nonsense --out \"" + out.string() + "\"");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(lines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("nonsense"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCommand, BadArgumentsExitTwo) {
  QL_REQUIRE_BINARY();
  fs::path out = workDir() / "bad.png";
  const std::string o = " --out \"" + out.string() + "\"";
  fs::remove(out);
  EXPECT_EQ(render("default --stage mesh --width 9000" + o).code, 2);
  EXPECT_EQ(render("default --stage mesh --supersample 0" + o).code, 2);
  EXPECT_EQ(render("default --stage mesh --up w" + o).code, 2);
  EXPECT_EQ(render("default --stage mesh --alpha 0.5" + o).code, 2);
  EXPECT_EQ(render("default --stage mesh --out \"" + (workDir() / "no_such_dir" / "x.png").string() + "\"").code, 2);
  EXPECT_EQ(render("\"" + (workDir() / "no_such_mesh.obj").string() + "\" --stage mesh" + o).code, 2);
  EXPECT_EQ(render("default" + o).code, 2) << "missing --stage";
  CliRun port = render("default --stage sta --port 100000" + o);
  EXPECT_EQ(port.code, 2);
  EXPECT_EQ(lines(port.err), 1) << port.err;
  EXPECT_NE(port.err.find("port 100000"), std::string::npos) << port.err;
  EXPECT_FALSE(fs::exists(out));
}

// The help states render's time limit with the same default as solve's.
TEST(RenderCommand, HelpStatesSolvesDefaultTimeLimit) {
  if (!fs::exists(QL_BINARY)) GTEST_FAIL() << "quadlayout binary " << QL_BINARY << " was not built";
  auto timeLimitLine = [](const std::string& command) {
    const fs::path out = workDir() / "help.txt";
    const std::string cmd = std::string("\"") + QL_BINARY + "\" " + command + " --help >\"" + out.string() + "\"";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << command;
    std::ifstream in(out);
    for (std::string line; std::getline(in, line);)
      if (line.find("--time-limit") != std::string::npos) return line.substr(line.find('('));
    return std::string("no --time-limit line");
  };
  const std::string render = timeLimitLine("render");
  EXPECT_NE(render.find("default 60"), std::string::npos) << render;
  EXPECT_NE(render.find("0: none"), std::string::npos) << render;
  EXPECT_EQ(render, timeLimitLine("solve"));
}

TEST(RenderCommand, MalformedViewFileIsInputError) {
  QL_REQUIRE_BINARY();
  fs::path view = workDir() / "broken_view.json";
  std::ofstream(view) << "{\"distance\": -3}";
  fs::path out = workDir() / "broken_view.png";
  fs::remove(out);
  CliRun r = render("default --stage mesh --view \"" + view.string() + "\" --out \"" + out.string() + "\"");
  EXPECT_EQ(r.code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

TEST(RenderCommand, SavedViewReproducesTheFigure) {
  QL_REQUIRE_BINARY();
  fs::path view = workDir() / "view.json", a = workDir() / "view_a.png", b = workDir() / "view_b.png";
  const std::string common = "default --stage initial --width 96 --height 72 --supersample 1 ";
  ASSERT_EQ(render(common + "--up z --save-view \"" + view.string() + "\" --out \"" + a.string() + "\"").code, 0);
  ASSERT_TRUE(fs::exists(view));
  // The saved view has up = z; without it the default (y up) picture differs, with it the picture is the same.
  ASSERT_EQ(render(common + "--view \"" + view.string() + "\" --out \"" + b.string() + "\"").code, 0);
  EXPECT_EQ(ql::readPng(a.string()).rgba, ql::readPng(b.string()).rgba);
  ASSERT_EQ(render(common + "--out \"" + b.string() + "\"").code, 0);
  EXPECT_NE(ql::readPng(a.string()).rgba, ql::readPng(b.string()).rgba);
}

TEST(RenderCommand, TransparentOptionGivesAlpha) {
  QL_REQUIRE_BINARY();
  fs::path out = workDir() / "transparent.png";
  ASSERT_EQ(render("default --stage layout --width 80 --height 60 --transparent --out \"" + out.string() + "\"").code,
            0);
  ql::Image img = ql::readPng(out.string());
  EXPECT_EQ(img.pixel(0, 0)[3], 0);
  EXPECT_EQ(img.pixel(40, 30)[3], 255);
}

} // namespace
