// quadlayout: the command line. Dispatches to solve, table, view and render.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "algo/core/error.h"
#include "app/cli/cli_args.h"
#include "app/cli/cli_commands.h"
#include "app/viewer/viewer_entry.h"

namespace {

void printHelp() {
  std::printf(
      "quadlayout: coarse quad patch layouts of quad meshes (safety turning areas + a binary integer program)\n"
      "\n"
      "usage:\n"
      "  quadlayout [--threads N]        open the viewer on the built-in default mesh\n"
      "  quadlayout view [MESH]          open the viewer on MESH (OBJ, OFF, PLY, OM)\n"
      "  quadlayout solve MESH [...]     compute the optimal layout, print a JSON report\n"
      "  quadlayout table MESH... [...]  a Markdown table like the paper's Table 1\n"
      "  quadlayout render MESH [...]    render a stage to PNG without a display (OSMesa)\n"
      "  quadlayout help COMMAND         the options of COMMAND (or COMMAND --help)\n"
      "\n"
      "MESH may be the word 'default' for the built-in procedural mesh.\n"
      "solve, table, render and view take --threads N: the threads of the zig-zag search, the overlap pairs\n"
      "and the branch-and-bound (default: every core);\n"
      "solve, table and render take --batch-nodes B: the open nodes it evaluates together (default 16).\n"
      "solve, table, render and view take --candidates paper|extended|zigzag: the paper's STAs, also those of\n"
      "immersed rectangles, or also zig-zag separatrices (default; docs/extended_candidates.md).\n"
      "Exit codes: 0 success, 1 failure while running, 2 bad input or usage.\n");
}

} // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  try {
    if (args.empty()) return ql::runViewer({}, ql::defaultThreads());
    // `quadlayout --threads N` opens the viewer on the default mesh, as `quadlayout` does.
    if (args[0] == "--threads" || args[0].rfind("--threads=", 0) == 0) args.insert(args.begin(), "view");
    const std::string cmd = args[0];
    std::vector<std::string> rest(args.begin() + 1, args.end());
    bool wantsHelp = false;
    for (const std::string& a : rest)
      if (a == "--help" || a == "-h") wantsHelp = true;
    if (cmd == "--help" || cmd == "-h" || (cmd == "help" && rest.empty())) {
      printHelp();
      return 0;
    }
    if (cmd == "--version") {
      std::printf("quadlayout 0.1\n");
      return 0;
    }
    if (cmd == "help") {
      const std::string& sub = rest[0];
      if (sub == "solve") { ql::printSolveHelp(); return 0; }
      if (sub == "table") { ql::printTableHelp(); return 0; }
      if (sub == "view") return ql::runViewer({"--help"}, 1);
      if (sub == "render") return ql::runRender({"--help"});
      std::fprintf(stderr, "quadlayout: unknown command '%s' (try quadlayout --help)\n", sub.c_str());
      return 2;
    }
    if (cmd == "solve") {
      if (wantsHelp) { ql::printSolveHelp(); return 0; }
      return ql::runSolve(rest);
    }
    if (cmd == "table") {
      if (wantsHelp) { ql::printTableHelp(); return 0; }
      return ql::runTable(rest);
    }
    if (cmd == "view") {
      if (wantsHelp) return ql::runViewer({"--help"}, 1);
      const int threads = ql::takeThreadsOption(rest); // the viewer parses its other options itself
      return ql::runViewer(rest, threads);
    }
    if (cmd == "check-display") return ql::displayAvailable() ? 0 : 1; // used by run.sh
    if (cmd == "render") return ql::runRender(rest);
    std::fprintf(stderr, "quadlayout: unknown command '%s' (try quadlayout --help)\n", cmd.c_str());
    return 2;
  } catch (const ql::UsageError& e) {
    std::fprintf(stderr, "quadlayout: %s (try --help)\n", e.what());
    return 2;
  } catch (const ql::InputError& e) {
    std::fprintf(stderr, "quadlayout: %s\n", e.what());
    return 2;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "quadlayout: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "quadlayout: %s\n", e.what());
    return 1;
  }
}
