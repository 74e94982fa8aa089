// Shared state of the render tests: one offscreen renderer for the whole run, the two procedural meshes with
// their pipelines and solutions, and golden-image comparison with actual/diff images written on failure.
#pragma once
#include <gtest/gtest.h>

#include <memory>
#include <string>

#include "algo/pipeline/pipeline.h"
#include "app/scene/render_headless.h"
#include "app/scene/render_scene.h"
#include "engine/image.h"

namespace qlrender {

// A procedural mesh ready to draw: pipeline, display data and (lazily) a solution with recorded steps.
struct TestMesh {
  std::string name;
  std::unique_ptr<ql::LayoutPipeline> pipeline;
  ql::MeshDisplay display;
  std::unique_ptr<ql::LayoutSolution> solution;
};

// "cube3": makeSubdividedCube(3); "torus": a small torus with two defect pairs; "zigzag": makeZigzag() (four equal-
// energy layouts). Built once.
TestMesh& testMesh(const std::string& name);

// The shared headless renderer, or nullptr when no offscreen context can be created (tests then skip).
ql::HeadlessRenderer* sharedRenderer(std::string* error = nullptr);

// Renders one stage of a test mesh at the golden size (160 x 120, supersample 2) with the default camera
// (the sta stage with portCamera, as `quadlayout render` does).
ql::Image renderStage(TestMesh& mesh, const ql::StageView& view, int width = 160, int height = 120);

struct GoldenPolicy {
  int channelTolerance = 24;           // per-channel difference counted as equal
  double maxDifferingFraction = 0.004; // fraction of pixels allowed beyond the tolerance
};

// Result of comparing an image with a golden file.
struct GoldenResult {
  bool regenerated = false; // QL_REGENERATE_GOLDENS=1: the golden was (re)written instead
  bool missing = false;     // no golden file
  bool match = false;
  ql::ImageComparison comparison;
  std::string message; // for the test log
};

// Compares `actual` with a golden image (no regeneration, no files written).
GoldenResult compareWithGolden(const ql::Image& actual, const ql::Image& golden, const GoldenPolicy& policy = {});

// Compares with tests/render/golden/<name>.png; with QL_REGENERATE_GOLDENS=1 rewrites it instead. On a mismatch
// writes <name>.actual.png and <name>.diff.png into the build's render_test_output folder.
GoldenResult checkGolden(const std::string& name, const ql::Image& actual, const GoldenPolicy& policy = {});

// Folder for images written by failing tests (created on demand).
std::string outputDir();

} // namespace qlrender

#define QL_REQUIRE_RENDERER()                                                                                          \
  std::string rendererError_;                                                                                          \
  if (!qlrender::sharedRenderer(&rendererError_))                                                                      \
  GTEST_SKIP() << "no offscreen OpenGL context (" << rendererError_ << "): skipping the render test"
