// Running the quadlayout binary in the CLI tests: a temporary folder, the exit code and both streams, and OBJ
// files of generated meshes.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "algo/mesh/mesh.h"

namespace qltest {

namespace fs = std::filesystem;

struct RunResult {
  int exitCode = -1;
  std::string out, err;
};

inline std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh temporary folder, removed at the end of the test.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("ql_cli_" + std::to_string(::getpid()) + "_" +
                                        std::to_string(reinterpret_cast<uintptr_t>(this)));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

// Runs the tool with `args` (`env`: assignments the shell puts before the command).
inline RunResult run(const std::string& args, const TempDir& tmp, const std::string& env = "") {
  RunResult r;
  const fs::path out = tmp.path / "stdout.txt", err = tmp.path / "stderr.txt";
  std::string cmd =
      env + std::string(QL_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  int status = std::system(cmd.c_str());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = readFile(out);
  r.err = readFile(err);
  return r;
}

// Runs a command that draws with OSMesa, with the leak checks of a sanitizer build turned off for it as test.sh
// turns them off for the render tests: LeakSanitizer's tracer can crash on llvmpipe's threads. Without sanitizers
// it is run().
inline RunResult runRendering(const std::string& args, const TempDir& tmp) {
  return run(args, tmp, "ASAN_OPTIONS=\"${ASAN_OPTIONS:+$ASAN_OPTIONS:}detect_leaks=0\" ");
}

inline int countLines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Writes the meshes side by side as one OBJ (part k moved by 4k along x).
inline void writeSideBySide(const fs::path& p, const std::vector<ql::Mesh>& parts) {
  std::ofstream o(p);
  o.precision(17);
  int base = 1;
  for (size_t k = 0; k < parts.size(); ++k) {
    for (auto vh : parts[k].vertices()) {
      const auto q = parts[k].point(vh);
      o << "v " << q[0] + 4.0 * double(k) << " " << q[1] << " " << q[2] << "\n";
    }
    for (auto fh : parts[k].faces()) {
      o << "f";
      for (auto vh : parts[k].fv_range(fh)) o << " " << vh.idx() + base;
      o << "\n";
    }
    base += int(parts[k].n_vertices());
  }
}

} // namespace qltest
