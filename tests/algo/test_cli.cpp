// The quadlayout command line, run as a user would: exit codes, one-line errors, reports and output files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>

#include "algo/mesh/generators.h"
#include "cli_run.h"
#include "polyominoes.h"
#include "test_helpers.h"

namespace fs = std::filesystem;
using namespace qltest;

namespace {

// An m x n torus grid: every vertex has valence 4.
void writeTorusGrid(const fs::path& p, int m, int n) {
  std::ofstream o(p);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) {
      const double twoPi = 6.283185307179586;
      double a = twoPi * i / m, b = twoPi * j / n;
      o << "v " << (2 + std::cos(b)) * std::cos(a) << " " << (2 + std::cos(b)) * std::sin(a) << " " << std::sin(b)
        << "\n";
    }
  auto id = [&](int i, int j) { return (i % m) * n + (j % n) + 1; };
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      o << "f " << id(i, j) << " " << id(i + 1, j) << " " << id(i + 1, j + 1) << " " << id(i, j + 1) << "\n";
}

// A mesh of two components: a subdivided cube and a small torus with two defect pairs, side by side.
void writeCubeAndTorus(const fs::path& p) {
  ql::TorusOptions twoPairs;
  twoPairs.defectPairs = 2;
  twoPairs.ringSegments = 16;
  twoPairs.tubeSegments = 10;
  writeSideBySide(p, {ql::makeSubdividedCube(3), ql::makeTorusWithDefects(twoPairs)});
}

// The energy the report gives the layout.
double layoutEnergy(const std::string& report) {
  size_t pos = report.find("\"layout\"");
  if (pos == std::string::npos) return -1;
  pos = report.find("\"energy\": ", pos);
  return pos == std::string::npos ? -1 : std::stod(report.substr(pos + 10));
}

// glpsol's optimum of a bip.lp, in energy units, or -1.
double glpsolEnergy(const fs::path& lp, const TempDir& tmp) {
  const fs::path sol = tmp.path / "glpsol.txt";
  std::string cmd = "glpsol --lp " + lp.string() + " -o " + sol.string() + " >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) return -1;
  std::string text = readFile(sol);
  size_t pos = text.find("Objective:");
  if (pos == std::string::npos) return -1;
  pos = text.find('=', pos);
  return std::stod(text.substr(pos + 1)) / 1000; // bip.lp states energies in thousandths
}

} // namespace

TEST(Cli, HelpListsEveryCommandAndOption) {
  TempDir tmp;
  RunResult r = run("--help", tmp);
  EXPECT_EQ(r.exitCode, 0);
  for (const char* word : {"solve", "table", "view", "render"}) EXPECT_NE(r.out.find(word), std::string::npos) << word;
  r = run("solve --help", tmp);
  EXPECT_EQ(r.exitCode, 0);
  for (const char* opt : {"--alpha", "--max-wid", "--length", "--out", "--solver", "--time-limit", "--node-limit",
                          "--memory-limit", "--ties", "--force-in", "--force-out", "--layout", "--candidates"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  for (const char* command : {"table", "render", "view"}) {
    r = run(std::string(command) + " --help", tmp);
    if (r.exitCode != 0) continue; // render and view: built without the viewer
    EXPECT_NE(r.out.find("--candidates"), std::string::npos) << command;
  }
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
  TempDir tmp;
  const char* bad[] = {"solve",                        "solve default --bogus",   "solve default --alpha",
                       "solve default --alpha 0.5",    "solve default --alpha x", "solve default --alpha 1.0001",
                       "solve default --max-wid -1",   "solve default --ties 0",  "solve default --solver cplex",
                       "solve default --time-limit -3", "solve a b",              "frobnicate",
                       "solve default --force-in 1,x", "solve default --force-in 999999",
                       "solve default --memory-limit -1", "solve default --memory-limit lots",
                       "solve default --length metres", "table default --length",
                       "solve default --layout tjunctions", "solve default --layout"};
  for (const char* args : bad) {
    RunResult r = run(args, tmp);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_EQ(countLines(r.err), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

TEST(Cli, MissingAndBadMeshFilesExitTwo) {
  TempDir tmp;
  RunResult r = run("solve " + (tmp.path / "nope.obj").string(), tmp);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  std::ofstream(tmp.path / "tri.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  r = run("solve " + (tmp.path / "tri.obj").string() + " --out " + (tmp.path / "o").string(), tmp);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_FALSE(fs::exists(tmp.path / "o")) << "no output folder for a rejected mesh";
}

TEST(Cli, MeshWithoutIrregularVertexHasNothingToLayOut) {
  TempDir tmp;
  writeTorusGrid(tmp.path / "torus.obj", 12, 8);
  RunResult r = run("solve " + (tmp.path / "torus.obj").string(), tmp);
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.err.find("nothing to lay out"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"irregular_vertices\": 0"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"euler\": 0"), std::string::npos);
}

TEST(Cli, SolveReportHasTheDocumentedFields) {
  TempDir tmp;
  RunResult r = run("solve default", tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* key : {"\"mesh\"", "\"file\"", "\"vertices\"", "\"faces\"", "\"euler\"", "\"genus\"",
                          "\"irregular_vertices\"", "\"valence_histogram\"", "\"ports\"", "\"initial\"",
                          "\"separatrices\"", "\"patches\"", "\"energy\"", "\"candidates\"", "\"count\"", "\"wid0\"",
                          "\"wid_pos\"", "\"sta_left\"", "\"sta_right\"", "\"timings_ms\"", "\"load\"", "\"topology\"",
                          "\"sta\"", "\"total\"", "\"solver\"", "\"method\"", "\"alpha\"", "\"relaxations\"",
                          "\"nodes\"", "\"validity_checks\"", "\"M\"", "\"incumbent_improvements\"",
                          "\"optimal\"", "\"gap\"", "\"ties\"",
                          "\"status\"", "\"layout\"", "\"crossings\"", "\"valid\"", "\"solve\"", "\"validate\"",
                          "\"lower_bound\"", "\"motorcycle_patches\"", "\"shape\"", "\"angle_deviation_mean\"",
                          "\"angle_deviation_worst\"", "\"side_ratio_mean\"", "\"side_ratio_worst\""})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  EXPECT_EQ(r.out.front(), '{');
  EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n");
}

TEST(Cli, OutputFilesAreWrittenAndByteIdenticalBetweenRuns) {
  TempDir tmp;
  const fs::path a = tmp.path / "a", b = tmp.path / "b";
  RunResult r1 = run("solve default --no-timings --out " + a.string(), tmp);
  ASSERT_EQ(r1.exitCode, 0) << r1.err;
  RunResult r2 = run("solve default --no-timings --out " + b.string(), tmp);
  ASSERT_EQ(r2.exitCode, 0) << r2.err;
  EXPECT_EQ(r1.out, r2.out);
  const char* files[] = {"report.json", "candidates.json", "initial_separatrices.obj", "base_complex.obj",
                         "patches.txt", "separatrices.obj", "bip.lp"};
  for (const char* f : files) {
    ASSERT_TRUE(fs::exists(a / f)) << f;
    EXPECT_GT(fs::file_size(a / f), 0u) << f;
    EXPECT_EQ(readFile(a / f), readFile(b / f)) << f;
  }
  EXPECT_TRUE(fs::exists(a / "tie_1" / "base_complex.obj"));
  for (const auto& e : fs::recursive_directory_iterator(a))
    EXPECT_EQ(e.path().string().find(".partial"), std::string::npos) << "leftover " << e.path();
  // initial_separatrices.obj holds one `l` line per initial separatrix.
  std::string obj = readFile(a / "initial_separatrices.obj");
  int lines = 0;
  std::istringstream in(obj);
  for (std::string line; std::getline(in, line);) lines += line.rfind("l ", 0) == 0;
  std::string report = readFile(a / "report.json");
  size_t pos = report.find("\"separatrices\": ");
  ASSERT_NE(pos, std::string::npos);
  EXPECT_EQ(lines, std::stoi(report.substr(pos + 16)));
}

// The written integer program, with every cut of the solve, has the same optimum when GLPK's own glpsol solves it.
TEST(Cli, GlpsolReadsBipLpAndFindsTheSameEnergy) {
  if (std::system("command -v glpsol >/dev/null 2>&1") != 0) GTEST_SKIP() << "glpsol (glpk-utils) is not installed";
  TempDir tmp;
  const fs::path out = tmp.path / "run";
  RunResult r = run("solve default --no-timings --out " + out.string(), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  size_t pos = r.out.find("\"layout\"");
  ASSERT_NE(pos, std::string::npos);
  pos = r.out.find("\"energy\": ", pos);
  ASSERT_NE(pos, std::string::npos);
  const double energy = std::stod(r.out.substr(pos + 10));
  const fs::path sol = tmp.path / "glpsol.txt";
  std::string cmd = "glpsol --lp " + (out / "bip.lp").string() + " -o " + sol.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::string text = readFile(sol);
  pos = text.find("Objective:");
  ASSERT_NE(pos, std::string::npos) << text.substr(0, 400);
  pos = text.find('=', pos);
  const double objective = std::stod(text.substr(pos + 1));
  // bip.lp states energies in thousandths (exact integers).
  EXPECT_DOUBLE_EQ(objective, energy * 1000) << text.substr(0, 400);
}

// A U of unit cells (6 x 4 without the middle 2 x 2 at the top): an open mesh whose two reflex corners are
// boundary vertices of valence 4. `solve` lays it out, the report names the boundary, the files are written, and
// glpsol reads bip.lp (with the boundary gadget) and finds the same optimum.
TEST(Cli, OpenMeshIsLaidOutAndItsBipLpHasTheSameOptimum) {
  TempDir tmp;
  const fs::path mesh = tmp.path / "u.obj", out = tmp.path / "run";
  {
    std::ofstream o(mesh);
    for (int y = 0; y <= 4; ++y)
      for (int x = 0; x <= 6; ++x)
        o << "v " << x << " " << y << " 0\n";
    auto id = [](int x, int y) { return y * 7 + x + 1; };
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 6; ++x)
        if (!(y >= 2 && x >= 2 && x < 4))
          o << "f " << id(x, y) << " " << id(x + 1, y) << " " << id(x + 1, y + 1) << " " << id(x, y + 1) << "\n";
  }
  // Written as a full grid, the vertices (3, 3) and (3, 4) inside the notch are used by no face: the loader says so.
  RunResult bad = run("solve " + mesh.string(), tmp);
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_NE(bad.err.find("not used by any face"), std::string::npos) << bad.err;
  {
    std::ofstream o(mesh);
    std::vector<std::pair<int, int>> pts;
    auto id = [&](int x, int y) {
      for (size_t i = 0; i < pts.size(); ++i)
        if (pts[i] == std::make_pair(x, y)) return int(i) + 1;
      pts.emplace_back(x, y);
      return int(pts.size());
    };
    std::ostringstream faces;
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 6; ++x)
        if (!(y >= 2 && x >= 2 && x < 4))
          faces << "f " << id(x, y) << " " << id(x + 1, y) << " " << id(x + 1, y + 1) << " " << id(x, y + 1) << "\n";
    for (const auto& p : pts)
      o << "v " << p.first << " " << p.second << " 0\n";
    o << faces.str();
  }
  RunResult r = run("solve " + mesh.string() + " --no-timings --out " + out.string(), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"boundary_loops\": 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"ports\": 4"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"optimal\": true"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"valid\": true"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("\"to_boundary\": 0"), std::string::npos) << r.out;
  for (const char* f : {"base_complex.obj", "patches.txt", "separatrices.obj", "bip.lp"})
    EXPECT_TRUE(fs::exists(out / f)) << f;
  if (std::system("command -v glpsol >/dev/null 2>&1") != 0) GTEST_SKIP() << "glpsol (glpk-utils) is not installed";
  size_t pos = r.out.find("\"energy\": ", r.out.find("\"layout\""));
  ASSERT_NE(pos, std::string::npos);
  const double energy = std::stod(r.out.substr(pos + 10));
  const fs::path sol = tmp.path / "glpsol.txt";
  const std::string glpsol = "glpsol --lp " + (out / "bip.lp").string() + " -o " + sol.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(glpsol.c_str()), 0);
  const std::string text = readFile(sol);
  pos = text.find("Objective:");
  ASSERT_NE(pos, std::string::npos) << text.substr(0, 400);
  EXPECT_DOUBLE_EQ(std::stod(text.substr(text.find('=', pos) + 1)), energy * 1000) << text.substr(0, 400);
}

// The viewer and the renderer take --length too (when the build has them).
TEST(Cli, ViewAndRenderRejectABadLength) {
  TempDir tmp;
  if (run("render --help", tmp).exitCode != 0) GTEST_SKIP() << "built without the viewer and the renderer";
  for (const char* args : {"render default --stage mesh --out x.png --length 2", "view default --length metres"}) {
    RunResult r = run(args, tmp);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_EQ(countLines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--length"), std::string::npos) << r.err;
  }
}

// --length geometric measures the candidates on the surface: the report says so, and on the default mesh (whose
// edges are not all equal) the energies differ from the edge counts' while the layout stays valid.
TEST(Cli, GeometricLengthsAreReportedAndChangeTheEnergies) {
  TempDir tmp;
  RunResult edges = run("solve default --no-timings", tmp);
  RunResult geometric = run("solve default --no-timings --length geometric", tmp);
  ASSERT_EQ(edges.exitCode, 0) << edges.err;
  ASSERT_EQ(geometric.exitCode, 0) << geometric.err;
  EXPECT_NE(edges.out.find("\"length\": \"edges\""), std::string::npos);
  EXPECT_NE(geometric.out.find("\"length\": \"geometric\""), std::string::npos);
  EXPECT_NE(geometric.out.find("\"valid\": true"), std::string::npos) << geometric.out;
  EXPECT_GT(layoutEnergy(edges.out), 0);
  EXPECT_GT(layoutEnergy(geometric.out), 0);
  EXPECT_NE(layoutEnergy(edges.out), layoutEnergy(geometric.out));
}

TEST(Cli, TableHasThePaperColumnsAndOneRowPerMesh) {
  TempDir tmp;
  RunResult r = run("table default default --time-limit 20", tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("| model |"), std::string::npos);
  for (const char* col : {"N1", "N2", "M", "T (s)", "irregular", "ports", "candidates", "energy", "optimal", "| LB |",
                          "| MC |", "N2 / LB", "angle mean", "angle worst", "ratio mean", "ratio worst", "| valid |"})
    EXPECT_NE(r.out.find(col), std::string::npos) << col;
  int rows = 0;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| default", 0) != 0) continue;
    ++rows;
    // The last column says whether the layout passed the exact test: the default mesh's layouts do.
    EXPECT_EQ(line.substr(line.size() - 7), "| yes |") << line;
  }
  EXPECT_EQ(rows, 2);
}

// Several meshes on several threads: the same table as one at a time (rows in input order), with a node limit.
TEST(Cli, TableJobsGiveTheSerialTable) {
  TempDir tmp;
  std::string meshes = "default";
  for (const char* name : {"duck_miq_8_quad.obj", "fandisk_quad.obj", "cup_qf_1k.obj"}) {
    const std::filesystem::path p = std::filesystem::path(QL_MESH_DIR) / name;
    if (std::filesystem::exists(p)) meshes += " " + p.string();
  }
  meshes += " default";
  const std::string common = "table " + meshes + " --node-limit 300 --no-timings";
  RunResult serial = run(common, tmp);
  ASSERT_EQ(serial.exitCode, 0) << serial.err;
  for (const char* jobs : {"2", "3", "8"}) {
    RunResult parallel = run(common + " --jobs " + jobs, tmp);
    ASSERT_EQ(parallel.exitCode, 0) << parallel.err;
    EXPECT_EQ(parallel.out, serial.out) << "--jobs " << jobs;
  }
  EXPECT_NE(serial.out.find("| 0.00 |"), std::string::npos) << "--no-timings writes T as 0";
  // A mesh that cannot be read ends the table at its row, after the rows before it, with exit 2.
  const std::string bad = (tmp.path / "missing.obj").string();
  RunResult stopped = run("table default " + bad + " default --node-limit 300 --no-timings --jobs 2", tmp);
  EXPECT_EQ(stopped.exitCode, 2);
  EXPECT_NE(stopped.err.find("missing.obj"), std::string::npos) << stopped.err;
  int rows = 0;
  std::istringstream in(stopped.out);
  for (std::string line; std::getline(in, line);) rows += line.rfind("| default", 0) == 0;
  EXPECT_EQ(rows, 1);
  EXPECT_EQ(run("table default --jobs 0", tmp).exitCode, 2);
}

TEST(Cli, StagesOnlyReportsTheStagesWithoutSolving) {
  TempDir tmp;
  RunResult r = run("solve default --stages-only", tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("stages only"), std::string::npos);
  EXPECT_NE(r.out.find("\"candidates\""), std::string::npos);
  EXPECT_EQ(r.out.find("\"solver\""), std::string::npos);
}

// Several components: laid out one by one, reported, exported; one without an irregular vertex has no layout.
TEST(Cli, SeveralComponentsAreLaidOutOrNamedWhenTheyCannotBe) {
  TempDir tmp;
  writeCubeAndTorus(tmp.path / "two.obj");
  const fs::path out = tmp.path / "run";
  RunResult r = run("solve " + (tmp.path / "two.obj").string() + " --no-timings --out " + out.string(), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"components\": 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"genus\": 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"optimal\": true"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "base_complex.obj"));
  if (std::system("command -v glpsol >/dev/null 2>&1") == 0) {
    EXPECT_DOUBLE_EQ(glpsolEnergy(out / "bip.lp", tmp), layoutEnergy(r.out));
  }

  ql::TorusOptions regular;
  regular.defectPairs = 0;
  writeSideBySide(tmp.path / "bare.obj", {ql::makeSubdividedCube(3), ql::makeTorusWithDefects(regular)});
  r = run("solve " + (tmp.path / "bare.obj").string() + " --out " + (tmp.path / "bare").string(), tmp);
  EXPECT_NE(r.exitCode, 0);
  EXPECT_EQ(countLines(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("component 2 of 2 (face 54) has no irregular vertex"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(tmp.path / "bare")) << "no output folder when there is no layout";
}

// The motorcycle T-layout of a 7 x 6 rectangle with two notches (reflex corners at (2,4) and (5,2)): by the rules
// five rectangular patches and two T-junctions, (5,4) and (2,2) (test_motorcycle.cpp derives the trails).
TEST(Cli, MotorcycleLayoutWritesItsFiles) {
  TempDir tmp;
  std::set<qltest::Cell> cells;
  for (int i = 0; i < 7; ++i)
    for (int j = 0; j < 6; ++j)
      if (!(i < 2 && j >= 4) && !(i >= 5 && j < 2)) cells.insert({i, j});
  const fs::path mesh = tmp.path / "notched.obj";
  writeSideBySide(mesh, {qltest::gridMesh(cells)});
  const fs::path out1 = tmp.path / "a", out2 = tmp.path / "b";
  RunResult r = run("solve " + mesh.string() + " --layout motorcycle --no-timings --out " + out1.string(), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* key : {"\"kind\": \"motorcycle\"", "\"patches\": 5", "\"quad_patches\": 5", "\"t_junctions\": 2",
                          "\"trails\": 4", "\"lower_bound\": 3", "\"reached\": 2", "\"boundary\": 2"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key << " in " << r.out;
  for (const char* f : {"report.json", "layout.json", "patches.txt", "base_complex.obj", "separatrices.obj",
                        "initial_separatrices.obj"})
    EXPECT_TRUE(fs::exists(out1 / f)) << f;
  EXPECT_FALSE(fs::exists(out1 / "bip.lp"));
  EXPECT_EQ(countLines(readFile(out1 / "patches.txt")), int(cells.size()));
  const std::string json = readFile(out1 / "layout.json");
  size_t tj = 0;
  for (size_t p = json.find("t_junction"); p != std::string::npos; p = json.find("t_junction", p + 1)) ++tj;
  EXPECT_EQ(tj, 3u); // the count in "counts" and the two nodes
  // base_complex.obj: one face per patch.
  const std::string obj = readFile(out1 / "base_complex.obj");
  int faces = 0;
  std::istringstream objLines(obj);
  for (std::string line; std::getline(objLines, line);) faces += line.rfind("f ", 0) == 0 ? 1 : 0;
  EXPECT_EQ(faces, 5);
  r = run("solve " + mesh.string() + " --layout motorcycle --no-timings --out " + out2.string(), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* f : {"report.json", "layout.json", "patches.txt", "base_complex.obj", "separatrices.obj"})
    EXPECT_EQ(readFile(out1 / f), readFile(out2 / f)) << f;
  // The ordinary report of the same mesh counts the same motorcycle patches.
  r = run("solve " + mesh.string() + " --no-timings", tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"motorcycle_patches\": 5"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"lower_bound\": 3"), std::string::npos) << r.out;
  // Options of the solve are refused with the motorcycle layout, which runs none.
  for (const char* option : {"--alpha 2", "--time-limit 5", "--force-in 0", "--stages-only"}) {
    RunResult bad = run("solve " + mesh.string() + " --layout motorcycle " + option, tmp);
    EXPECT_EQ(bad.exitCode, 2) << option;
    EXPECT_EQ(countLines(bad.err), 1) << bad.err;
    EXPECT_NE(bad.err.find(std::string(option).substr(0, std::string(option).find(' '))), std::string::npos)
        << bad.err;
    EXPECT_TRUE(bad.out.empty()) << option;
  }
}

// A mesh without an irregular vertex starts no motorcycle: one patch, said on stderr, and its files still written.
TEST(Cli, MotorcycleLayoutOfAMeshWithoutIrregularVertex) {
  TempDir tmp;
  writeTorusGrid(tmp.path / "torus.obj", 12, 8);
  const fs::path out = tmp.path / "out";
  RunResult r = run("solve " + (tmp.path / "torus.obj").string() + " --layout motorcycle --no-timings --out " +
                        out.string(),
                    tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.err.find("no motorcycle starts"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("\"patches\": 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"trails\": 0"), std::string::npos) << r.out;
  const std::string obj = readFile(out / "base_complex.obj");
  EXPECT_NE(obj.find("# patch 0 has no nodes"), std::string::npos) << obj;
  EXPECT_EQ(obj.find("\nf "), std::string::npos) << "no face without nodes";
  EXPECT_EQ(countLines(readFile(out / "patches.txt")), 12 * 8);
}

// --candidates: a bad family is one line and exit 2 everywhere; the paper's report has no family field (it stays
// today's), the extended one names it with its counts; it has no meaning for the motorcycle layout.
TEST(Cli, CandidateFamilyIsParsedAndReported) {
  TempDir tmp;
  std::vector<std::string> bad = {"solve default --candidates all", "table default --candidates all"};
  if (run("render --help", tmp).exitCode == 0) {
    bad.push_back("render default --stage candidates --out x.png --candidates all");
    bad.push_back("view default --candidates all");
  }
  for (const std::string& args : bad) {
    RunResult r = run(args, tmp);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_EQ(countLines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--candidates"), std::string::npos) << r.err;
  }
  // Without --candidates the tool takes the zig-zag family; the paper's is the one that --candidates paper names.
  RunResult byDefault = run("solve default --no-timings", tmp);
  RunResult zigzagNamed = run("solve default --no-timings --candidates zigzag", tmp);
  RunResult paper = run("solve default --no-timings --candidates paper", tmp);
  RunResult ext = run("solve default --no-timings --candidates extended", tmp);
  ASSERT_EQ(byDefault.exitCode, 0) << byDefault.err;
  ASSERT_EQ(paper.exitCode, 0) << paper.err;
  ASSERT_EQ(ext.exitCode, 0) << ext.err;
  EXPECT_EQ(byDefault.out, zigzagNamed.out);
  EXPECT_NE(byDefault.out.find("\"family\": \"zigzag\""), std::string::npos) << byDefault.out;
  EXPECT_EQ(paper.out.find("\"family\""), std::string::npos);
  EXPECT_NE(ext.out.find("\"family\": \"extended\""), std::string::npos) << ext.out;
  EXPECT_NE(ext.out.find("\"immersed\": "), std::string::npos);
  EXPECT_NE(ext.out.find("\"valid\": true"), std::string::npos) << ext.out;
  EXPECT_LE(layoutEnergy(ext.out), layoutEnergy(paper.out));
  RunResult again = run("solve default --no-timings --candidates extended", tmp);
  EXPECT_EQ(again.out, ext.out) << "not byte-identical between runs";
  EXPECT_NE(ext.out.find("\"immersed_separatrices\": "), std::string::npos) << ext.out;
  EXPECT_EQ(paper.out.find("immersed"), std::string::npos);
  // candidates.json marks the immersed candidates, as many as the report counts; the paper's marks none.
  RunResult files = run("solve default --no-timings --candidates extended --out " + (tmp.path / "ext").string(), tmp);
  RunResult paperFiles =
      run("solve default --no-timings --candidates paper --out " + (tmp.path / "paper").string(), tmp);
  ASSERT_EQ(files.exitCode, 0) << files.err;
  ASSERT_EQ(paperFiles.exitCode, 0) << paperFiles.err;
  const std::string json = readFile(tmp.path / "ext" / "candidates.json");
  int marked = 0;
  for (size_t pos = json.find("\"immersed\": true"); pos != std::string::npos; pos = json.find("\"immersed\": true", pos + 1))
    ++marked;
  const size_t at = ext.out.find("\"immersed\": ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(marked, std::stoi(ext.out.substr(at + 12)));
  EXPECT_GT(marked, 0);
  EXPECT_EQ(readFile(tmp.path / "paper" / "candidates.json").find("immersed"), std::string::npos);
  RunResult moto = run("solve default --layout motorcycle --candidates extended", tmp);
  EXPECT_EQ(moto.exitCode, 2);
  EXPECT_NE(moto.err.find("--candidates"), std::string::npos) << moto.err;
  RunResult table = run("table default --candidates extended --time-limit 20", tmp);
  EXPECT_EQ(table.exitCode, 0) << table.err;
}

// Without --alpha the zig-zag family is solved with alpha 2 and the paper's and the extended family with the paper's
// 1; an explicit --alpha is kept for every family, and the default solve is the one --alpha 2 names.
TEST(Cli, TheDefaultAlphaIsTheFamilys) {
  TempDir tmp;
  auto alphaOf = [](const std::string& json) {
    const size_t at = json.find("\"alpha\": ");
    return at == std::string::npos ? std::string("none") : json.substr(at + 9, json.find_first_of(",\n", at) - at - 9);
  };
  const RunResult byDefault = run("solve default --no-timings", tmp);
  const RunResult zigzagTwo = run("solve default --no-timings --candidates zigzag --alpha 2", tmp);
  const RunResult zigzagOne = run("solve default --no-timings --candidates zigzag --alpha 1", tmp);
  const RunResult paper = run("solve default --no-timings --candidates paper", tmp);
  const RunResult paperOne = run("solve default --no-timings --candidates paper --alpha 1", tmp);
  const RunResult paperTwo = run("solve default --no-timings --candidates paper --alpha 2", tmp);
  const RunResult ext = run("solve default --no-timings --candidates extended", tmp);
  for (const RunResult* r : {&byDefault, &zigzagTwo, &zigzagOne, &paper, &paperOne, &paperTwo, &ext})
    ASSERT_EQ(r->exitCode, 0) << r->err;
  EXPECT_EQ(alphaOf(byDefault.out), "2");
  EXPECT_EQ(byDefault.out, zigzagTwo.out);
  EXPECT_EQ(alphaOf(zigzagOne.out), "1");
  EXPECT_NE(layoutEnergy(zigzagOne.out), layoutEnergy(byDefault.out));
  EXPECT_EQ(alphaOf(paper.out), "1");
  EXPECT_EQ(paper.out, paperOne.out);
  EXPECT_EQ(alphaOf(paperTwo.out), "2");
  EXPECT_EQ(alphaOf(ext.out), "1");
  // candidates.json states the alpha its energies were computed with.
  ASSERT_EQ(run("solve default --no-timings --out " + (tmp.path / "z").string(), tmp).exitCode, 0);
  EXPECT_EQ(alphaOf(readFile(tmp.path / "z" / "candidates.json")), "2");
}

// The extended and zig-zag families through the rest of the command line: GLPK's reference loop finds the branch-and-bound's
// energy, fixings and ties work, several components are solved one by one, and render draws its candidates.
TEST(Cli, ExtendedCandidatesWorkWithEveryMode) {
  for (const std::string family : {"extended", "zigzag"}) {
  SCOPED_TRACE(family);
  TempDir tmp;
  RunResult bnb = run("solve default --no-timings --candidates " + family, tmp);
  RunResult glpk = run("solve default --no-timings --candidates " + family + " --solver glpk-nogood", tmp);
  ASSERT_EQ(bnb.exitCode, 0) << bnb.err;
  ASSERT_EQ(glpk.exitCode, 0) << glpk.err;
  EXPECT_NE(glpk.out.find("\"optimal\": true"), std::string::npos) << glpk.out;
  EXPECT_EQ(layoutEnergy(glpk.out), layoutEnergy(bnb.out));
  RunResult tied = run("solve default --no-timings --candidates " + family + " --ties 4 --force-out 0", tmp);
  EXPECT_EQ(tied.exitCode, 0) << tied.err;
  EXPECT_NE(tied.out.find("\"valid\": true"), std::string::npos) << tied.out;
  RunResult badFix = run("solve default --candidates " + family + " --force-in 100000", tmp);
  EXPECT_EQ(badFix.exitCode, 2);
  EXPECT_NE(badFix.err.find("candidate 100000 does not exist"), std::string::npos) << badFix.err;

  writeCubeAndTorus(tmp.path / "two.obj");
  RunResult two = run("solve " + (tmp.path / "two.obj").string() + " --no-timings --candidates " + family, tmp);
  ASSERT_EQ(two.exitCode, 0) << two.err;
  EXPECT_NE(two.out.find("\"components\": 2"), std::string::npos) << two.out;
  EXPECT_NE(two.out.find("\"valid\": true"), std::string::npos) << two.out;

  if (run("render --help", tmp).exitCode != 0) continue; // built without the renderer
  const fs::path png = tmp.path / "candidates.png";
  RunResult shot = runRendering("render default --stage candidates --candidates " + family +
                                     " --width 200 --height 150 --out " + png.string(),
                                 tmp);
  EXPECT_EQ(shot.exitCode, 0) << shot.err;
  EXPECT_TRUE(fs::exists(png));
  }
}

namespace {

// The ids of the lines of candidates.json that hold `mark`.
std::set<int> markedCandidates(const fs::path& candidatesJson, const std::string& mark) {
  std::set<int> ids;
  std::istringstream lines(readFile(candidatesJson));
  for (std::string line; std::getline(lines, line);)
    if (line.find(mark) != std::string::npos) ids.insert(std::stoi(line.substr(line.find("\"id\": ") + 6)));
  return ids;
}

// The candidate of every arc of layout.json.
std::set<int> layoutCandidates(const fs::path& layoutJson) {
  std::set<int> ids;
  const std::string layout = readFile(layoutJson);
  for (size_t pos = layout.find("\"candidate\": "); pos != std::string::npos;
       pos = layout.find("\"candidate\": ", pos + 1))
    ids.insert(std::stoi(layout.substr(pos + 13)));
  return ids;
}

// How many of the layout's candidates (layout.json in `out`) candidates.json marks with `mark`.
int markedInLayout(const fs::path& out, const std::string& mark) {
  const std::set<int> marked = markedCandidates(out / "candidates.json", mark);
  int n = 0;
  for (int id : layoutCandidates(out / "layout.json")) n += marked.count(id) ? 1 : 0;
  return n;
}

} // namespace

// layout.immersed_separatrices counts the layout's separatrices that candidates.json marks immersed, recounted here
// from the files: the candidate of every arc of layout.json, and the marked ids.
TEST(Cli, ImmersedSeparatricesAreCountedFromTheLayoutsCandidates) {
  QL_SKIP_WITHOUT_MESHES();
  TempDir tmp;
  const fs::path out = tmp.path / "run";
  RunResult r = run("solve " + qltest::meshDir() + "/igea_qf_1k.obj --no-timings --candidates extended --node-limit "
                    "30000 --out " + out.string(), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const int expected = markedInLayout(out, "\"immersed\": true");
  const size_t at = r.out.find("\"immersed_separatrices\": ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_EQ(std::stoi(r.out.substr(at + 25)), expected);
  EXPECT_GT(expected, 0) << "no immersed separatrix in the layout: the count is not exercised";
}

// --candidates zigzag: the report names the family and counts the zig-zag candidates and separatrices, as
// candidates.json and layout.json mark and use them; the immersed counts stay.
TEST(Cli, ZigzagSeparatricesAreCountedFromTheLayoutsCandidates) {
  QL_SKIP_WITHOUT_MESHES();
  TempDir tmp;
  const fs::path out = tmp.path / "run";
  RunResult r = run("solve " + qltest::meshDir() + "/fandisk_bommes_quad.obj --no-timings --candidates zigzag "
                    "--node-limit 30000 --out " + out.string(), tmp);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("\"family\": \"zigzag\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"immersed_separatrices\": "), std::string::npos) << r.out;
  const std::set<int> marked = markedCandidates(out / "candidates.json", "\"zigzag\": true");
  const size_t at = r.out.find("\"zigzag\": ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_EQ(std::stoi(r.out.substr(at + 10)), int(marked.size()));
  const int expected = markedInLayout(out, "\"zigzag\": true");
  const size_t sep = r.out.find("\"zigzag_separatrices\": ");
  ASSERT_NE(sep, std::string::npos) << r.out;
  EXPECT_EQ(std::stoi(r.out.substr(sep + 23)), expected);
  EXPECT_GT(expected, 0) << "no zig-zag separatrix in the layout: the count is not exercised";
  RunResult again = run("solve " + qltest::meshDir() + "/fandisk_bommes_quad.obj --no-timings --candidates zigzag "
                        "--node-limit 30000", tmp);
  EXPECT_EQ(again.out, r.out) << "not byte-identical between runs";
  EXPECT_NE(r.out.find("\"zigzag_budget_stops\": 0"), std::string::npos) << r.out;
}

// --zigzag-paths K: the paths searched per port; it needs the zig-zag family (the default), and a bad K is one line
// and exit 2.
TEST(Cli, ZigzagPathsSetsThePathsPerPort) {
  TempDir tmp;
  auto zigzagCount = [&](const std::string& extra) {
    RunResult r = run("solve default --stages-only --no-timings --candidates zigzag" + extra, tmp);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    const size_t at = r.out.find("\"zigzag\": ");
    return at == std::string::npos ? -1 : std::stoi(r.out.substr(at + 10));
  };
  const int two = zigzagCount(" --zigzag-paths 2"), byDefault = zigzagCount(""), four = zigzagCount(" --zigzag-paths 4");
  EXPECT_EQ(byDefault, four);
  EXPECT_GT(two, 0);
  EXPECT_LT(two, byDefault) << "two paths per port keep as many candidates as four";
  RunResult implicitFamily = run("solve default --stages-only --no-timings --zigzag-paths 2", tmp);
  RunResult namedFamily = run("solve default --stages-only --no-timings --candidates zigzag --zigzag-paths 2", tmp);
  EXPECT_EQ(implicitFamily.exitCode, 0) << implicitFamily.err;
  EXPECT_EQ(implicitFamily.out, namedFamily.out);
  for (const char* args : {"solve default --candidates paper --zigzag-paths 2",
                                  "solve default --candidates extended --zigzag-paths 2",
                                  "solve default --candidates zigzag --zigzag-paths 0",
                                  "table default --candidates zigzag --zigzag-paths x"}) {
    RunResult r = run(args, tmp);
    EXPECT_EQ(r.exitCode, 2) << args;
    EXPECT_EQ(countLines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find("--zigzag-paths"), std::string::npos) << args << ": " << r.err;
  }
}
