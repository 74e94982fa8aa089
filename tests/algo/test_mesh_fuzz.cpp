// The fuzz test of mesh input (ctest label "fuzz", test names MeshFuzz.*): seeded mutations of small generated
// meshes written as OBJ, OFF, PLY (ascii and binary) and OM. Every case goes through the loader, which must
// return a mesh or throw InputError with one line that starts with the file name; every case the loader
// accepts, and a seeded share of the rejected ones, also goes through `quadlayout solve`, which must exit 0 with
// a JSON report on stdout or exit 2 with exactly one line on stderr, within a time limit.
// QL_FUZZ_KEEP=DIR keeps every case file in DIR (to reproduce a failure by hand); QL_FUZZ_CASES=N runs N cases
// per format instead of the default number, with the same seeds (the first cases are the default run's).
#include <gtest/gtest.h>

// OpenMesh's IO templates trip a GCC 12 false positive (-Wmaybe-uninitialized in PropertyT::push_back).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <OpenMesh/Core/IO/MeshIO.hh>
#pragma GCC diagnostic pop

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "algo/core/error.h"
#include "algo/mesh/default_mesh.h"
#include "algo/mesh/generators.h"
#include "algo/mesh/mesh_io.h"
#include "tests/algo/fuzz_mesh_cases.h"

namespace {

namespace fs = std::filesystem;
using qlfuzz::Format;

constexpr int kCasesPerFormat = 220;    // 6 formats: 1320 cases
constexpr int kMaxSolvesPerFormat = 40; // runs of the binary per format (in proportion for QL_FUZZ_CASES)
constexpr int kRejectedSolveEvery = 12; // every 12th rejected case also goes through the binary
constexpr double kProcessTimeout = 120; // seconds: a slower run is a hang

// The generated meshes the cases start from.
struct BaseMesh {
  std::string name;
  qlfuzz::Soup soup;
};

const std::vector<BaseMesh>& baseMeshes() {
  static const std::vector<BaseMesh> bases = [] {
    std::vector<BaseMesh> out;
    out.push_back({"cube 2", qlfuzz::soupOf(ql::makeSubdividedCube(2))});
    ql::TorusOptions torus;
    torus.ringSegments = 8;
    torus.tubeSegments = 6;
    torus.defectPairs = 1;
    out.push_back({"torus 8 x 6", qlfuzz::soupOf(ql::makeTorusWithDefects(torus))});
    ql::SpiralBlobOptions blob;
    blob.n = 3;
    out.push_back({"blob 3", qlfuzz::soupOf(ql::makeSpiralBlob(blob))});
    BaseMesh open{"open cube 2", qlfuzz::soupOf(ql::makeSubdividedCube(2))};
    open.soup.faces.erase(open.soup.faces.begin() + 5);
    out.push_back(open);
    out.push_back({"default mesh", qlfuzz::soupOf(ql::defaultMesh())});
    return out;
  }();
  return bases;
}

// The soup as an OpenMesh .om file: faces OpenMesh cannot add (bad indices, non-manifold) are left out.
std::string omBytes(const qlfuzz::Soup& s, const fs::path& scratch) {
  ql::Mesh mesh;
  for (const auto& p : s.points)
    mesh.add_vertex(ql::Mesh::Point(p[0], p[1], p[2]));
  omerr().disable();
  omlog().disable();
  for (const auto& f : s.faces) {
    std::vector<ql::Mesh::VertexHandle> corners;
    bool usable = f.size() >= 3;
    for (long long v : f) {
      usable = usable && v >= 0 && v < static_cast<long long>(s.points.size());
      for (const auto& c : corners)
        usable = usable && c.idx() != v;
      if (usable) corners.emplace_back(static_cast<int>(v));
    }
    if (usable) mesh.add_face(corners);
  }
  const bool written = OpenMesh::IO::write_mesh(mesh, scratch.string());
  omlog().enable();
  omerr().enable();
  if (!written) return std::string();
  std::ifstream in(scratch, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

struct Case {
  std::string description;
  std::string bytes;
  bool geometric = false; // solve with --length geometric
  bool withOut = false;   // solve with --out
};

Case makeCase(Format format, uint32_t seed, const fs::path& scratch) {
  qlfuzz::Dice dice(seed);
  const auto& bases = baseMeshes();
  // The default mesh (864 quads) in one case of ten, the four small meshes otherwise.
  const BaseMesh& base = dice.chance(10) ? bases.back() : bases[dice.below(bases.size() - 1)];
  qlfuzz::Soup soup = base.soup;
  Case c;
  c.description =
      std::string(qlfuzz::formatName(format)) + " of the " + base.name + ", " + qlfuzz::mutateSoup(soup, dice);
  if (dice.chance(20)) c.description += " and " + qlfuzz::mutateSoup(soup, dice);
  switch (format) {
  case Format::Obj:
    c.bytes = qlfuzz::writeObj(soup, dice);
    break;
  case Format::Off:
    c.bytes = qlfuzz::writeOff(soup);
    break;
  case Format::Om:
    c.bytes = omBytes(soup, scratch);
    break;
  default:
    c.bytes = qlfuzz::writePly(soup, format, dice);
  }
  c.description += ", " + qlfuzz::mutateBytes(c.bytes, dice);
  c.geometric = dice.chance(30);
  c.withOut = dice.chance(20);
  return c;
}

struct ProcessResult {
  int exitCode = -1; // -1 when killed by a signal or by the timeout
  int signal = 0;
  bool timedOut = false;
  std::string out, err;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Runs the quadlayout binary with `args`, stdout and stderr into files of `dir`, killed after the timeout.
ProcessResult runBinary(const std::vector<std::string>& args, const fs::path& dir) {
  const std::string outPath = (dir / "stdout.txt").string(), errPath = (dir / "stderr.txt").string();
  std::vector<std::string> all{QL_BINARY};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : all)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  ProcessResult r;
  const pid_t pid = ::fork();
  if (pid < 0) {
    r.err = "fork failed";
    return r;
  }
  if (pid == 0) {
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(outPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) ::_exit(126);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::execv(QL_BINARY, argv.data());
    ::_exit(127);
  }
  const auto start = std::chrono::steady_clock::now();
  int status = 0;
  while (true) {
    const pid_t done = ::waitpid(pid, &status, WNOHANG);
    if (done == pid) break;
    if (done < 0) {
      r.err = "waitpid failed";
      return r;
    }
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > kProcessTimeout) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      r.timedOut = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
  }
  if (!r.timedOut && WIFEXITED(status)) r.exitCode = WEXITSTATUS(status);
  if (!r.timedOut && WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = readAll(outPath);
  r.err = readAll(errPath);
  return r;
}

int countLines(const std::string& s) {
  int n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

// The loader on one case: a mesh, or an InputError of one line "<path>: <problem>"; true when accepted.
bool loadCase(const std::string& path, const std::string& what) {
  try {
    const ql::Mesh mesh = ql::loadQuadMesh(path);
    EXPECT_GT(mesh.n_faces(), 0u) << what;
    EXPECT_NO_THROW(ql::validateQuadMesh(mesh, path)) << what;
    return true;
  } catch (const ql::InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.find('\n'), std::string::npos) << what << ": " << message;
    EXPECT_EQ(message.rfind(path + ": ", 0), 0u) << what << ": the message does not start with the file: " << message;
    EXPECT_GT(message.size(), path.size() + 6) << what << ": the message names no problem: " << message;
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << ": the loader threw something else than InputError: " << e.what();
  }
  return false;
}

// `quadlayout solve` on one case: exit 0 with a JSON report, or exit 2 with one stderr line (and no --out folder).
void solveCase(const std::string& path, const Case& c, const fs::path& dir) {
  const fs::path outDir = dir / "run";
  fs::remove_all(outDir);
  std::vector<std::string> args{"solve", path, "--no-timings", "--node-limit", "2000", "--time-limit", "30"};
  if (c.geometric) args.insert(args.end(), {"--length", "geometric"});
  if (c.withOut) args.insert(args.end(), {"--out", outDir.string()});
  const ProcessResult r = runBinary(args, dir);
  const std::string& what = c.description;
  ASSERT_FALSE(r.timedOut) << what << ": quadlayout solve ran longer than " << kProcessTimeout << " s";
  ASSERT_EQ(r.signal, 0) << what << ": quadlayout solve was killed by signal " << r.signal << "\n" << r.err;
  if (r.exitCode == 0) {
    ASSERT_GE(r.out.size(), 3u) << what << ": exit 0 without a report";
    EXPECT_EQ(r.out.front(), '{') << what;
    EXPECT_EQ(r.out.substr(r.out.size() - 2), "}\n") << what;
    for (const char* bad : {": nan", ": -nan", ": inf", ": -inf"})
      EXPECT_EQ(r.out.find(bad), std::string::npos) << what << ": the report has a non-finite number\n" << r.out;
    EXPECT_LE(countLines(r.err), 1) << what << ": " << r.err;
    if (c.withOut) {
      EXPECT_TRUE(fs::exists(outDir / "report.json")) << what;
    }
  } else if (r.exitCode == 2) {
    EXPECT_TRUE(r.out.empty()) << what << ": exit 2 with output " << r.out;
    EXPECT_EQ(countLines(r.err), 1) << what << ": stderr is not exactly one line:\n" << r.err;
    EXPECT_EQ(r.err.back(), '\n') << what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("quadlayout: ", 0), 0u) << what << ": " << r.err;
    EXPECT_FALSE(fs::exists(outDir)) << what << ": an output folder for a rejected mesh";
  } else {
    ADD_FAILURE() << what << ": quadlayout solve exited with " << r.exitCode << "\n" << r.err;
  }
}

// A folder for the cases of one test: QL_FUZZ_KEEP/<format> when set (kept), else a temporary one (removed).
class CaseDir {
public:
  explicit CaseDir(const std::string& tag) {
    const char* keep = std::getenv("QL_FUZZ_KEEP");
    keep_ = keep && *keep;
    path_ = keep_ ? fs::path(keep) / tag
                  : fs::temp_directory_path() / ("ql_fuzz_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~CaseDir() {
    std::error_code ec;
    if (!keep_) fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  bool keep() const { return keep_; }

private:
  fs::path path_;
  bool keep_ = false;
};

// The number of cases per format: kCasesPerFormat, or QL_FUZZ_CASES when set (longer explorations).
int casesPerFormat() {
  const char* text = std::getenv("QL_FUZZ_CASES");
  return text && std::atoi(text) > 0 ? std::atoi(text) : kCasesPerFormat;
}

void fuzzFormat(Format format, uint32_t seedBase, const std::string& tag) {
  ASSERT_TRUE(fs::exists(QL_BINARY)) << "the quadlayout executable " << QL_BINARY << " is not built";
  CaseDir dir(tag);
  const int numCases = casesPerFormat();
  const int maxSolves = kMaxSolvesPerFormat * numCases / kCasesPerFormat;
  int accepted = 0, rejected = 0, solves = 0;
  for (int i = 0; i < numCases; ++i) {
    const Case c = makeCase(format, seedBase + static_cast<uint32_t>(i), dir.path() / "scratch.om");
    const std::string what = "case " + std::to_string(i) + " (" + c.description + ")";
    const std::string path =
        (dir.path() / ((dir.keep() ? "case_" + std::to_string(i) : std::string("case")) + qlfuzz::extensionOf(format)))
            .string();
    {
      std::ofstream out(path, std::ios::binary);
      out.write(c.bytes.data(), static_cast<std::streamsize>(c.bytes.size()));
    }
    const bool ok = loadCase(path, what);
    (ok ? accepted : rejected) += 1;
    if (solves < maxSolves && (ok || rejected % kRejectedSolveEvery == 1)) {
      ++solves;
      Case named = c;
      named.description = what;
      solveCase(path, named, dir.path());
    }
    if (::testing::Test::HasFatalFailure()) return;
  }
  std::printf("%s: %d cases, %d loaded, %d rejected, %d through quadlayout solve\n", tag.c_str(), numCases, accepted,
              rejected, solves);
  EXPECT_GT(accepted, 0) << "no case loaded: the mutations break every file";
  EXPECT_GT(rejected, numCases / 4) << "too few cases rejected: the mutations do not reach the checks";
}

TEST(MeshFuzz, Obj) {
  fuzzFormat(Format::Obj, 1000, "obj");
}
TEST(MeshFuzz, Off) {
  fuzzFormat(Format::Off, 2000, "off");
}
TEST(MeshFuzz, PlyAscii) {
  fuzzFormat(Format::PlyAscii, 3000, "ply_ascii");
}
TEST(MeshFuzz, PlyBinaryLittleEndian) {
  fuzzFormat(Format::PlyLittle, 4000, "ply_le");
}
TEST(MeshFuzz, PlyBinaryBigEndian) {
  fuzzFormat(Format::PlyBig, 5000, "ply_be");
}
TEST(MeshFuzz, Om) {
  fuzzFormat(Format::Om, 6000, "om");
}

} // namespace
