#include "tests/render/render_fixture.h"

#include <cstdlib>
#include <filesystem>
#include <map>

#include "algo/mesh/generators.h"

namespace qlrender {

namespace {

std::shared_ptr<const ql::Mesh> makeMesh(const std::string& name) {
  if (name == "cube3") return std::make_shared<const ql::Mesh>(ql::makeSubdividedCube(3));
  if (name == "torus") {
    ql::TorusOptions o;
    o.ringSegments = 16;
    o.tubeSegments = 10;
    o.defectPairs = 2;
    return std::make_shared<const ql::Mesh>(ql::makeTorusWithDefects(o));
  }
  if (name == "zigzag") return std::make_shared<const ql::Mesh>(ql::makeZigzag());
  throw std::runtime_error("unknown test mesh " + name);
}

} // namespace

TestMesh& testMesh(const std::string& name) {
  static std::map<std::string, std::unique_ptr<TestMesh>> cache;
  auto& slot = cache[name];
  if (!slot) {
    slot = std::make_unique<TestMesh>();
    slot->name = name;
    slot->pipeline = std::make_unique<ql::LayoutPipeline>(makeMesh(name));
    slot->display = ql::buildMeshDisplay(slot->pipeline->mesh(), slot->pipeline->topology());
  }
  return *slot;
}

ql::HeadlessRenderer* sharedRenderer(std::string* error) {
  static bool tried = false;
  static std::string failure;
  static std::unique_ptr<ql::HeadlessRenderer> renderer;
  if (!tried) {
    tried = true;
    renderer = ql::HeadlessRenderer::create("auto", &failure);
  }
  if (error) *error = failure;
  return renderer.get();
}

ql::Image renderStage(TestMesh& mesh, const ql::StageView& view, int width, int height) {
  if (ql::stageNeedsSolution(view.stage) && !mesh.solution) {
    ql::SolverOptions o;
    o.recordSteps = true;
    mesh.solution = std::make_unique<ql::LayoutSolution>(mesh.pipeline->solve(1000, o));
  }
  ql::StageScene scene = ql::buildStageScene(*mesh.pipeline, mesh.display, mesh.solution.get(), view);
  ql::ScreenshotOptions shot;
  shot.width = width;
  shot.height = height;
  shot.supersample = 2;
  const float aspect = float(width) / float(height);
  ql::Camera camera = view.stage == ql::Stage::Sta ? ql::portCamera(*mesh.pipeline, mesh.display, view.port, 1, aspect)
                                                   : ql::defaultCamera(mesh.display, 1, aspect);
  return sharedRenderer()->render(mesh.display, scene, camera, ql::DrawStyle(), shot);
}

std::string outputDir() {
  std::filesystem::path p = std::filesystem::path(QL_RENDER_OUTPUT_DIR);
  std::filesystem::create_directories(p);
  return p.string();
}

GoldenResult compareWithGolden(const ql::Image& actual, const ql::Image& golden, const GoldenPolicy& policy) {
  GoldenResult r;
  r.comparison = ql::compareImages(actual, golden, policy.channelTolerance);
  if (!r.comparison.sameSize) {
    r.message = "size " + std::to_string(actual.width) + "x" + std::to_string(actual.height) + " differs from golden " +
                std::to_string(golden.width) + "x" + std::to_string(golden.height);
    return r;
  }
  r.match = r.comparison.differingFraction <= policy.maxDifferingFraction;
  r.message = std::to_string(r.comparison.differingPixels) + " pixels (" +
              std::to_string(100.0 * r.comparison.differingFraction) + "%) differ by more than " +
              std::to_string(policy.channelTolerance) + "; max channel difference " +
              std::to_string(r.comparison.maxChannelDifference);
  return r;
}

GoldenResult checkGolden(const std::string& name, const ql::Image& actual, const GoldenPolicy& policy) {
  const std::string path = std::string(QL_GOLDEN_DIR) + "/" + name + ".png";
  const char* regen = std::getenv("QL_REGENERATE_GOLDENS");
  if (regen && std::string(regen) == "1") {
    ql::writePng(path, actual);
    GoldenResult r;
    r.regenerated = r.match = true;
    r.message = "regenerated " + path;
    return r;
  }
  if (!std::filesystem::exists(path)) {
    GoldenResult r;
    r.missing = true;
    r.message = "golden " + path + " is missing (run the tests once with QL_REGENERATE_GOLDENS=1)";
    ql::writePng(outputDir() + "/" + name + ".actual.png", actual);
    return r;
  }
  GoldenResult r = compareWithGolden(actual, ql::readPng(path), policy);
  if (!r.match) {
    ql::writePng(outputDir() + "/" + name + ".actual.png", actual);
    if (r.comparison.sameSize) ql::writePng(outputDir() + "/" + name + ".diff.png", r.comparison.diff);
    r.message += "; wrote " + name + ".actual.png and .diff.png into " + outputDir();
  }
  return r;
}

} // namespace qlrender
