// `quadlayout render MESH --stage STAGE --out FILE.png [...]`: one stage of one mesh as a PNG, headless.
#include <sys/stat.h>

#include <cstdio>
#include <memory>
#include <string>

#include "algo/core/error.h"
#include "algo/pipeline/pipeline.h"
#include "app/cli/cli_args.h"
#include "app/scene/render_headless.h"
#include "app/scene/render_mesh_source.h"
#include "app/viewer/viewer_entry.h"

namespace ql {
namespace {

const std::vector<OptionSpec> kRenderOptions = {
    {"stage", true},  {"out", true},       {"width", true},        {"height", true},     {"alpha", true},
    {"view", true},   {"save-view", true}, {"transparent", false}, {"port", true},       {"step", true},
    {"tie", true},    {"candidate", true}, {"supersample", true},  {"flat", false},      {"no-wireframe", false},
    {"up", true},     {"backend", true},   {"time-limit", true},   {"node-limit", true}, {"max-wid", true},
    {"length", true}, {"ortho", false},    {"help", false}};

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
              "                        looks at its STAs\n"
              "  --candidate C         sta: show only candidate C (one STA of the port)\n"
              "  --step K              steps: the solver step (default the last one)\n"
              "  --tie K               ties: which equal-optimal layout, 0 = the optimum (default 0)\n"
              "  --alpha A             energy weight of L_wid, A >= 1 (default 1)\n"
              "  --max-wid W           sweep STAs up to L_wid = W (default unlimited)\n"
              "  --length L            edges (default) or geometric: how L_ext and L_wid are measured\n"
              "  --time-limit S        stop the solver after S seconds and show its best layout\n"
              "  --node-limit N        stop the solver after N nodes\n"
              "  --backend B           offscreen backend: osmesa or auto (default auto)\n"
              "Exit codes: 0 written, 1 the solver or the renderer failed, 2 bad arguments or input.\n");
}

bool folderOf(const std::string& path, std::string* folder) {
  size_t slash = path.find_last_of('/');
  *folder = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  struct stat st;
  return stat(folder->c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "quadlayout render: %s\n", message.c_str());
  return code;
}

} // namespace

int runRender(const std::vector<std::string>& args) {
  // Everything that can be checked before the (possibly long) computation is checked first: exit 2.
  ParsedArgs a;
  Stage stage = Stage::Layout;
  StageView view;
  ScreenshotOptions shot;
  shot.width = 1600;
  shot.height = 1200;
  DrawStyle draw;
  int upAxis = 1;
  LayoutRequest request;
  SolverOptions solverOptions;
  std::string backend = "auto", out, meshArg;
  try {
    a = parseArgs(args, kRenderOptions);
    if (a.has("help")) {
      printRenderHelp();
      return 0;
    }
    if (a.positional.size() != 1) throw UsageError("render takes exactly one MESH");
    meshArg = a.positional[0];
    if (!a.has("stage"))
      throw UsageError("missing --stage (mesh, ports, initial, sta, candidates, steps, layout, ties, motorcycle)");
    if (!parseStage(a.get("stage"), &stage))
      throw UsageError("--stage: '" + a.get("stage") +
                       "' is not one of mesh, ports, initial, sta, candidates, steps, layout, ties, motorcycle");
    view.stage = stage;
    if (!a.has("out")) throw UsageError("missing --out FILE.png");
    out = a.get("out");
    std::string folder;
    if (!folderOf(out, &folder)) throw UsageError("--out: folder '" + folder + "' does not exist");
    if (a.has("width")) shot.width = int(parseInteger("width", a.get("width"), 1, kMaxScreenshotSide));
    if (a.has("height")) shot.height = int(parseInteger("height", a.get("height"), 1, kMaxScreenshotSide));
    if (a.has("supersample")) shot.supersample = int(parseInteger("supersample", a.get("supersample"), 1, 4));
    shot.transparentBackground = a.has("transparent");
    if (a.has("flat")) draw.shading = Shading::Flat;
    if (a.has("no-wireframe")) draw.wireframe = false;
    if (a.has("port")) view.port = int(parseInteger("port", a.get("port"), 0, 2000000000));
    if (a.has("candidate")) view.candidate = int(parseInteger("candidate", a.get("candidate"), 0, 2000000000));
    if (a.has("step")) view.step = int(parseInteger("step", a.get("step"), 0, 2000000000));
    if (a.has("tie")) view.tie = int(parseInteger("tie", a.get("tie"), 0, 2000000000));
    request = parseLayoutRequest(a);
    view.alphaMilli = request.alphaMilli;
    if (a.has("time-limit")) solverOptions.timeLimitSeconds = parseSeconds("time-limit", a.get("time-limit"));
    if (a.has("node-limit"))
      solverOptions.nodeLimit = parseInteger("node-limit", a.get("node-limit"), 1, 4000000000000000000LL);
    if (a.has("backend")) {
      backend = a.get("backend");
      if (backend != "osmesa" && backend != "auto")
        throw UsageError("--backend: '" + backend + "' is not one of " + offscreenBackendNames());
    }
    if (a.has("up")) {
      std::string u = a.get("up");
      if (u == "x")
        upAxis = 0;
      else if (u == "y")
        upAxis = 1;
      else if (u == "z")
        upAxis = 2;
      else
        throw UsageError("--up: '" + u + "' is not one of x, y, z");
    }
  } catch (const UsageError& e) {
    return fail(2, std::string(e.what()) + " (try quadlayout render --help)");
  } catch (const InputError& e) {
    return fail(2, e.what());
  }

  std::shared_ptr<const Mesh> mesh;
  std::unique_ptr<LayoutPipeline> pipeline;
  try {
    mesh = std::make_shared<const Mesh>(loadMeshSource(meshArg));
    pipeline = std::make_unique<LayoutPipeline>(mesh, request.candidates);
  } catch (const InputError& e) {
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, meshArg + ": " + e.what());
  }

  std::unique_ptr<LayoutSolution> solution;
  if (stageNeedsSolution(stage)) {
    try {
      solverOptions.recordSteps = stage == Stage::Steps;
      solution = std::make_unique<LayoutSolution>(pipeline->solve(request.alphaMilli, solverOptions));
    } catch (const InputError& e) {
      return fail(2, e.what());
    } catch (const std::exception& e) {
      return fail(1, std::string("the solver failed: ") + e.what());
    }
    if (stage != Stage::Steps && solution->ties.empty())
      return fail(1, std::string("the solver found no layout (") + toString(solution->solver.status) +
                         (solution->solver.failure.empty() ? "" : ": " + solution->solver.failure) + ")");
  }

  MeshDisplay display = buildMeshDisplay(*mesh, pipeline->topology());
  StageScene scene;
  try {
    scene = buildStageScene(*pipeline, display, solution.get(), view);
  } catch (const InputError& e) {
    return fail(2, e.what());
  }

  const float aspect = float(shot.width) / float(shot.height);
  Camera camera = stage == Stage::Sta ? portCamera(*pipeline, display, view.port, upAxis, aspect, a.has("ortho"))
                                      : defaultCamera(display, upAxis, aspect, a.has("ortho"));
  try {
    if (a.has("view")) camera = loadCamera(a.get("view"), camera);
  } catch (const std::exception& e) {
    return fail(2, e.what());
  }

  std::string error;
  auto renderer = HeadlessRenderer::create(backend, &error);
  if (!renderer) return fail(1, "no offscreen OpenGL: " + error);
  try {
    Image img = renderer->render(display, scene, camera, draw, shot);
    writePng(out, img);
    if (a.has("save-view")) saveCamera(a.get("save-view"), camera);
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  std::printf("%s: %s: %s\n", out.c_str(), stageName(stage), scene.caption.c_str());
  return 0;
}

} // namespace ql
