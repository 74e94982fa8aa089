// `quadlayout render MESH --stage STAGE --out FILE.png [...]`: one stage of one mesh as a PNG, headless.
#include <cstdio>
#include <memory>
#include <string>

#include "algo/core/error.h"
#include "algo/pipeline/pipeline.h"
#include "app/cli/cli_args.h"
#include "app/cli/render_options.h"
#include "app/scene/render_headless.h"
#include "app/scene/render_mesh_source.h"
#include "app/viewer/viewer_entry.h"

namespace ql {
namespace {

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "quadlayout render: %s\n", message.c_str());
  return code;
}

} // namespace

int runRender(const std::vector<std::string>& args) {
  // Everything that can be checked before the (possibly long) computation is checked first: exit 2.
  RenderOptions o;
  try {
    o = parseRenderOptions(args);
    if (o.help) {
      printRenderHelp();
      return 0;
    }
  } catch (const UsageError& e) {
    return fail(2, std::string(e.what()) + " (try quadlayout render --help)");
  } catch (const InputError& e) {
    return fail(2, e.what());
  }
  const Stage stage = o.view.stage;
  const StageView& view = o.view;
  const std::string& meshArg = o.mesh;
  SolverOptions solverOptions = o.solver;

  std::shared_ptr<const Mesh> mesh;
  std::unique_ptr<LayoutPipeline> pipeline;
  try {
    mesh = std::make_shared<const Mesh>(loadMeshSource(meshArg));
    pipeline = std::make_unique<LayoutPipeline>(mesh, o.request.candidates);
  } catch (const InputError& e) {
    return fail(2, e.what());
  } catch (const std::exception& e) {
    return fail(1, meshArg + ": " + e.what());
  }

  std::unique_ptr<LayoutSolution> solution;
  if (stageNeedsSolution(stage)) {
    try {
      solverOptions.recordSteps = stage == Stage::Steps;
      solution = std::make_unique<LayoutSolution>(pipeline->solve(o.request.alphaMilli, solverOptions));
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

  const float aspect = float(o.shot.width) / float(o.shot.height);
  Camera camera = stage == Stage::Sta ? portCamera(*pipeline, display, view.port, o.upAxis, aspect, o.orthographic)
                                      : defaultCamera(display, o.upAxis, aspect, o.orthographic);
  try {
    if (!o.viewFile.empty()) camera = loadCamera(o.viewFile, camera);
  } catch (const std::exception& e) {
    return fail(2, e.what());
  }

  std::string error;
  auto renderer = HeadlessRenderer::create(o.backend, &error);
  if (!renderer) return fail(1, "no offscreen OpenGL: " + error);
  try {
    Image img = renderer->render(display, scene, camera, o.draw, o.shot);
    writePng(o.out, img);
    if (!o.saveViewFile.empty()) saveCamera(o.saveViewFile, camera);
  } catch (const std::exception& e) {
    return fail(1, e.what());
  }
  std::printf("%s: %s: %s\n", o.out.c_str(), stageName(stage), scene.caption.c_str());
  return 0;
}

} // namespace ql
