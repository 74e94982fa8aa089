// `quadlayout` / `quadlayout view MESH [options]` and the display probe of run.sh.
#include <GLFW/glfw3.h>

#include <cstdio>
#include <cstdlib>

#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_entry.h"

namespace ql {
namespace {

void printViewHelp() {
  std::printf("usage: quadlayout view [MESH] [options]\n"
              "Opens the viewer window on MESH (OBJ, OFF, PLY, OM), a saved .qlayout file, or 'default'.\n"
              "\n"
              "  --view FILE          start with the camera of FILE (as saved by the viewer or render --save-view)\n"
              "  --length L           edges (default) or geometric: how L_ext and L_wid are measured\n"
              "  --candidates C       paper (the paper's STAs), extended (also the STAs of immersed rectangles) or\n"
              "                       zigzag (also zig-zag separatrices, default)\n"
              "  --threads N          threads of the zig-zag search, the overlap pairs and the branch-and-bound,\n"
              "                       1..1024 (default: every core); the layouts do not depend on N (also the panel's\n"
              "                       threads field)\n"
              "  --smoke-test OUT.png steps through every stage, saves a screenshot through the GUI, and exits\n"
              "  --gui-script DIR     with --smoke-test: then drive dialogs, files, ties, fixings and picking with\n"
              "                       synthetic mouse and keys and check them (DIR/tiny.obj is opened; the GUI test)\n"
              "  --timeout S          smoke test: give up after S seconds (default 120)\n"
              "  --hidden             do not show the window (with --smoke-test)\n"
              "  --quit-after S       close the window after S seconds; --frame-stats prints the UI frame times\n"
              "MESH may also be a procedural mesh: gen:cube:N, gen:large:QUADS, gen:torus, gen:blob:N, gen:zigzag:N.\n"
              "Keys: press H in the window.\n");
}

} // namespace

int runViewer(const std::vector<std::string>& args, int solverThreads) {
  ViewerOptions o;
  o.solverThreads = solverThreads;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* name) -> std::string {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "quadlayout view: %s needs a value\n", name);
        std::exit(2);
      }
      return args[++i];
    };
    if (a == "--help" || a == "-h") {
      printViewHelp();
      return 0;
    } else if (a == "--view") {
      o.cameraFile = value("--view");
    } else if (a == "--smoke-test") {
      o.smokeTestOut = value("--smoke-test");
    } else if (a == "--gui-script") {
      o.guiScriptDir = value("--gui-script");
    } else if (a == "--timeout") {
      o.smokeTimeoutSeconds = std::atof(value("--timeout").c_str());
      if (!(o.smokeTimeoutSeconds > 0)) {
        std::fprintf(stderr, "quadlayout view: --timeout needs a positive number of seconds\n");
        return 2;
      }
    } else if (a == "--quit-after") {
      o.quitAfterSeconds = std::atof(value("--quit-after").c_str());
    } else if (a == "--frame-stats") {
      o.frameStats = true;
    } else if (a == "--capture-window") {
      o.captureWindowOut = value("--capture-window");
    } else if (a == "--hidden") {
      o.hidden = true;
    } else if (a == "--length") {
      o.geometricLengths = parseLengthMode(value("--length")) == LengthMode::Geometric; // InputError: exit 2
    } else if (a == "--candidates") {
      o.candidates = parseCandidateFamily(value("--candidates"));
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "quadlayout view: unknown option '%s' (try quadlayout view --help)\n", a.c_str());
      return 2;
    } else {
      if (a.size() > 8 && a.substr(a.size() - 8) == ".qlayout")
        o.layoutFile = a;
      else
        o.mesh = a;
    }
  }
  ViewerApp app(o);
  return app.run();
}

bool displayAvailable() {
  glfwSetErrorCallback(nullptr);
  if (!glfwInit()) return false;
  glfwDefaultWindowHints();
  glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* w = glfwCreateWindow(64, 64, "quadlayout probe", nullptr, nullptr);
  const bool ok = w != nullptr;
  if (w) glfwDestroyWindow(w);
  glfwTerminate();
  return ok;
}

} // namespace ql
