// --threads of solve, table, render and view: bad values are one-line usage errors, and the reports, output files
// and tables are the same for every thread count.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "algo/mesh/generators.h"
#include "cli_run.h"
#include "test_helpers.h"

namespace fs = std::filesystem;
using namespace qltest;

namespace {

// gen:zigzag:4 as an OBJ file (solve and table read files): a mesh with 8 equal-energy layouts.
fs::path writeZigzag(const TempDir& tmp) {
  ql::ZigzagOptions o;
  o.steps = 4;
  const fs::path p = tmp.path / "zigzag4.obj";
  writeSideBySide(p, {ql::makeZigzag(o)});
  return p;
}

bool hasRenderer(const TempDir& tmp) {
  return run("render --help", tmp).exitCode == 0;
}

} // namespace

TEST(CliThreads, HelpOfEveryCommandNamesTheOption) {
  TempDir tmp;
  std::vector<std::string> commands = {"solve", "table"};
  if (hasRenderer(tmp)) commands.insert(commands.end(), {"render", "view"});
  for (const std::string& c : commands) {
    RunResult r = run(c + " --help", tmp);
    EXPECT_EQ(r.exitCode, 0) << c;
    EXPECT_NE(r.out.find("--threads N"), std::string::npos) << c << ": " << r.out;
  }
  EXPECT_NE(run("--help", tmp).out.find("--threads"), std::string::npos);
}

TEST(CliThreads, BadValuesExitTwoWithOneLineNamingTheOption) {
  TempDir tmp;
  // `view` and the plain command take the option out before the viewer starts, so no window opens here.
  std::vector<std::string> commands = {"solve default", "table default", "view default", ""};
  if (hasRenderer(tmp)) commands.push_back("render default --stage layout --out " + (tmp.path / "x.png").string());
  for (const std::string& c : commands)
    for (const char* bad : {"0", "-1", "x", "2.5", "1025", "99999999999999999999", "''"}) {
      const std::string args = c + " --threads " + bad;
      RunResult r = run(args, tmp);
      EXPECT_EQ(r.exitCode, 2) << args;
      EXPECT_EQ(countLines(r.err), 1) << args << ": " << r.err;
      EXPECT_NE(r.err.find("--threads"), std::string::npos) << args << ": " << r.err;
      EXPECT_TRUE(r.out.empty()) << args;
    }
  for (const char* args : {"solve default --threads", "solve default --threads 2 --threads 2", "view --threads",
                           "solve default --layout motorcycle --threads 2"}) {
    RunResult r = run(args, tmp);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_EQ(countLines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--threads"), std::string::npos) << args << ": " << r.err;
  }
  // The bounds themselves are accepted (no solve runs with --stages-only).
  for (const char* args : {"solve default --stages-only --threads 1", "solve default --stages-only --threads=1024"})
    EXPECT_EQ(run(args, tmp).exitCode, 0) << args;
}

// A node-limited solve of a mesh with ties: the same report and the same files for 1, 3 and the default threads.
TEST(CliThreads, SolveReportsAndFilesAreTheSameForEveryThreadCount) {
  TempDir tmp;
  const std::string common = "solve " + writeZigzag(tmp).string() + " --node-limit 2000 --no-timings";
  RunResult one = run(common + " --threads 1 --out " + (tmp.path / "one").string(), tmp);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  EXPECT_EQ(one.out.find("thread"), std::string::npos) << "the report does not name the thread count";
  int k = 0;
  for (const char* threads : {" --threads 3", " --threads=2", ""}) {
    const fs::path dir = tmp.path / ("run" + std::to_string(k++));
    RunResult r = run(common + threads + " --out " + dir.string(), tmp);
    ASSERT_EQ(r.exitCode, 0) << threads << ": " << r.err;
    EXPECT_EQ(r.out, one.out) << "threads:" << threads;
    for (const auto& e : fs::recursive_directory_iterator(tmp.path / "one")) {
      if (!e.is_regular_file()) continue;
      const fs::path rel = fs::relative(e.path(), tmp.path / "one");
      EXPECT_EQ(readFile(dir / rel), readFile(e.path())) << rel << " with threads:" << threads;
    }
  }
}

// The table of two meshes (the zigzag and a real mesh, or the default mesh without the real-mesh folder) is the
// same for 1 and 3 threads, with one job and with two.
TEST(CliThreads, TablesAreTheSameForEveryThreadCount) {
  TempDir tmp;
  std::string meshes = writeZigzag(tmp).string();
  const fs::path bunny = fs::path(QL_MESH_DIR) / "bunny_qf_1k.obj";
  meshes += fs::exists(bunny) ? " " + bunny.string() : std::string(" default");
  const std::string common = "table " + meshes + " --node-limit 300 --no-timings";
  RunResult one = run(common + " --threads 1", tmp);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  EXPECT_EQ(countLines(one.out), 4) << one.out;
  for (const char* extra : {" --threads 3", " --threads 3 --jobs 2", " --jobs 2", ""}) {
    RunResult r = run(common + extra, tmp);
    ASSERT_EQ(r.exitCode, 0) << extra << ": " << r.err;
    EXPECT_EQ(r.out, one.out) << extra;
  }
}

// --batch-nodes: bad values are one-line usage errors; the report records the batch size; a batch size gives one
// report for every thread count, and batches of one node are a search of their own.
TEST(CliThreads, BatchNodesIsRecordedAndGivesOneReportPerBatchSize) {
  TempDir tmp;
  for (const char* bad : {"0", "-3", "x", "4097"}) {
    const std::string args = std::string("solve default --batch-nodes ") + bad;
    RunResult r = run(args, tmp);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_EQ(countLines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--batch-nodes"), std::string::npos) << args << ": " << r.err;
  }
  RunResult motorcycle = run("solve default --layout motorcycle --batch-nodes 4", tmp);
  EXPECT_EQ(motorcycle.exitCode, 2);
  const std::string common = "solve " + writeZigzag(tmp).string() + " --node-limit 2000 --no-timings";
  RunResult byDefault = run(common, tmp);
  ASSERT_EQ(byDefault.exitCode, 0) << byDefault.err;
  EXPECT_NE(byDefault.out.find("\"batch_nodes\": 16"), std::string::npos) << byDefault.out;
  for (const char* batch : {"1", "5"}) {
    RunResult one = run(common + " --batch-nodes " + batch + " --threads 1", tmp);
    RunResult three = run(common + " --batch-nodes " + batch + " --threads 3", tmp);
    ASSERT_EQ(one.exitCode, 0) << one.err;
    EXPECT_NE(one.out.find(std::string("\"batch_nodes\": ") + batch), std::string::npos) << one.out;
    EXPECT_EQ(one.out, three.out) << "batch " << batch;
  }
}
