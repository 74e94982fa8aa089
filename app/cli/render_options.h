// The options of `quadlayout render` as a plain struct, parsed and checked before anything is computed.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "algo/pipeline/pipeline.h"
#include "algo/solve/solver.h"
#include "app/scene/render_scene.h"
#include "engine/scene.h"
#include "engine/screenshot.h"

namespace ql {

struct RenderOptions {
  bool help = false; // --help: print the help and nothing else
  std::string mesh;  // the MESH argument
  std::string out;   // --out FILE.png (its folder exists)
  StageView view;    // --stage and its sub-selection (--port, --candidate, --step, --tie)
  ScreenshotOptions shot;
  DrawStyle draw;
  int upAxis = 1; // --up: 0 x, 1 y, 2 z
  bool orthographic = false;
  LayoutRequest request; // --alpha, --max-wid, --length
  SolverOptions solver; // --time-limit (solve's default when absent), --node-limit, --threads (every core)
  std::string backend = "auto";
  std::string viewFile;     // --view FILE ("" for none)
  std::string saveViewFile; // --save-view FILE ("" for none)
};

// Parses the arguments after "render"; throws UsageError (or InputError for a bad value) with one line.
RenderOptions parseRenderOptions(const std::vector<std::string>& args);

// Prints the help of `quadlayout render` on stdout.
void printRenderHelp();

} // namespace ql
