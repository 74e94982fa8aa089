#include "app/cli/render_options.h"

#include <sys/stat.h>

#include <cstdio>

#include "algo/pipeline/pipeline.h"
#include "app/cli/cli_args.h"
#include "engine/offscreen_context.h"

namespace ql {
namespace {

const std::vector<OptionSpec> kRenderOptions = {
    {"stage", true},  {"out", true},       {"width", true},        {"height", true},     {"alpha", true},
    {"view", true},   {"save-view", true}, {"transparent", false}, {"port", true},       {"step", true},
    {"tie", true},    {"candidate", true}, {"supersample", true},  {"flat", false},      {"no-wireframe", false},
    {"up", true},     {"backend", true},   {"time-limit", true},   {"node-limit", true}, {"max-wid", true},
    {"length", true}, {"candidates", true}, {"zigzag-paths", true}, {"threads", true}, {"batch-nodes", true},   {"ortho", false},       {"help", false}};

bool folderOf(const std::string& path, std::string* folder) {
  size_t slash = path.find_last_of('/');
  *folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  struct stat st;
  return stat(folder->c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

} // namespace

void printRenderHelp() {
  std::printf("usage: quadlayout render MESH --stage STAGE --out FILE.png [options]\n"
              "Renders one stage of MESH to a PNG without a display (offscreen OpenGL through OSMesa).\n"
              "MESH: an OBJ, OFF, PLY or OM file of an all-quad mesh, 'default' for the built-in mesh, or a\n"
              "      procedural one: gen:cube:N, gen:large:QUADS, gen:torus, gen:blob:N, gen:zigzag:N.\n"
              "STAGE: mesh, ports, initial, sta, candidates, steps, layout, ties, motorcycle\n"
              "       (motorcycle: the motorcycle-graph T-layout, no solve).\n"
              "\n"
              "  --width W --height H  image size in pixels, 1..8192 (default 1600 x 1200)\n"
              "  --supersample S       render S x S samples per pixel and filter down, 1..4 (default 2)\n"
              "  --transparent         transparent background (straight alpha in the PNG)\n"
              "  --view FILE           camera file (JSON, as written by --save-view or the viewer)\n"
              "  --save-view FILE      write the camera used to FILE, to reuse it for other figures\n"
              "  --up x|y|z            up axis of the default view (default y)\n"
              "  --ortho               orthographic projection\n"
              "  --flat                flat shading (default smooth)\n"
              "  --no-wireframe        hide the mesh edges\n"
              "  --port P              sta: the port whose STAs are shown (default 0); without --view the camera\n"
              "                        frames its STAs\n"
              "  --candidate C         sta: show only candidate C (one STA of the port)\n"
              "  --step K              steps: the solver step (default the last one)\n"
              "  --tie K               ties: which equal-optimal layout, 0 = the optimum (default 0)\n"
              "  --alpha A             energy weight of L_wid, A >= 1 (default 2 with zigzag, 1 with paper and\n"
              "                        extended)\n"
              "  --max-wid W           sweep STAs up to L_wid = W (default unlimited)\n"
              "  --length L            edges (default) or geometric: how L_ext and L_wid are measured\n"
              "  --candidates C        paper (the paper's STAs), extended (also the STAs of immersed rectangles) or\n"
              "                        zigzag (also zig-zag separatrices, default)\n"
              "  --zigzag-paths K      zigzag: the zig-zag paths searched from each port (default 4)\n"
              "  --time-limit S        stop the solver after S seconds and show its best layout (default 60; 0: none)\n"
              "  --node-limit N        stop the solver after N nodes\n"
              "  --threads N           threads of the zig-zag search, the overlap pairs and the branch-and-bound,\n"
              "                        1..1024 (default: every core); the picture does not depend on N\n"
              "  --batch-nodes B       open nodes the branch-and-bound evaluates together (default 16)\n"
              "  --backend B           offscreen backend: osmesa or auto (default auto)\n"
              "Exit codes: 0 written, 1 the solver or the renderer failed, 2 bad arguments or input.\n");
}

RenderOptions parseRenderOptions(const std::vector<std::string>& args) {
  RenderOptions o;
  o.shot.width = 1600;
  o.shot.height = 1200;
  const ParsedArgs a = parseArgs(args, kRenderOptions);
  if (a.has("help")) {
    o.help = true;
    return o;
  }
  if (a.positional.size() != 1) throw UsageError("render takes exactly one MESH");
  o.mesh = a.positional[0];
  if (!a.has("stage"))
    throw UsageError("missing --stage (mesh, ports, initial, sta, candidates, steps, layout, ties, motorcycle)");
  if (!parseStage(a.get("stage"), &o.view.stage))
    throw UsageError("--stage: '" + a.get("stage") +
                     "' is not one of mesh, ports, initial, sta, candidates, steps, layout, ties, motorcycle");
  if (!a.has("out")) throw UsageError("missing --out FILE.png");
  o.out = a.get("out");
  std::string folder;
  if (!folderOf(o.out, &folder)) throw UsageError("--out: folder '" + folder + "' does not exist");
  if (a.has("width")) o.shot.width = int(parseInteger("width", a.get("width"), 1, kMaxScreenshotSide));
  if (a.has("height")) o.shot.height = int(parseInteger("height", a.get("height"), 1, kMaxScreenshotSide));
  if (a.has("supersample")) o.shot.supersample = int(parseInteger("supersample", a.get("supersample"), 1, 4));
  o.shot.transparentBackground = a.has("transparent");
  if (a.has("flat")) o.draw.shading = Shading::Flat;
  if (a.has("no-wireframe")) o.draw.wireframe = false;
  o.orthographic = a.has("ortho");
  if (a.has("port")) o.view.port = int(parseInteger("port", a.get("port"), 0, 2000000000));
  if (a.has("candidate")) o.view.candidate = int(parseInteger("candidate", a.get("candidate"), 0, 2000000000));
  if (a.has("step")) o.view.step = int(parseInteger("step", a.get("step"), 0, 2000000000));
  if (a.has("tie")) o.view.tie = int(parseInteger("tie", a.get("tie"), 0, 2000000000));
  o.request = parseLayoutRequest(a);
  o.view.alphaMilli = o.request.alphaMilli;
  o.solver.timeLimitSeconds = timeLimitOption(a);
  o.solver.nodeLimit = nodeLimitOption(a);
  o.solver.threads = threadsOption(a, defaultThreads());
  o.request.candidates.threads = o.solver.threads;
  o.solver.batchNodes = batchNodesOption(a);
  if (a.has("backend")) {
    o.backend = a.get("backend");
    if (o.backend != "osmesa" && o.backend != "auto")
      throw UsageError("--backend: '" + o.backend + "' is not one of " + offscreenBackendNames());
  }
  if (a.has("up")) {
    const std::string u = a.get("up");
    if (u == "x")
      o.upAxis = 0;
    else if (u == "y")
      o.upAxis = 1;
    else if (u == "z")
      o.upAxis = 2;
    else
      throw UsageError("--up: '" + u + "' is not one of x, y, z");
  }
  o.viewFile = a.get("view");
  o.saveViewFile = a.get("save-view");
  if (a.has("view") && o.viewFile.empty()) throw UsageError("--view: empty file name");
  if (a.has("save-view") && o.saveViewFile.empty()) throw UsageError("--save-view: empty file name");
  return o;
}

} // namespace ql
