// Engine behaviour through the offscreen context: sizes, transparency, tiling, supersampling, resolution-scaled
// line widths, the size limit, atomic PNG writing, camera files; and the GL-free scene helpers.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/scene/render_palette.h"
#include "engine/camera.h"
#include "engine/shader_sources.h"
#include "tests/render/render_fixture.h"

namespace {

namespace fs = std::filesystem;

ql::Image renderWith(const ql::ScreenshotOptions& shot, ql::Stage stage = ql::Stage::Initial,
                     const ql::DrawStyle& style = ql::DrawStyle()) {
  auto& mesh = qlrender::testMesh("cube3");
  ql::StageView view;
  view.stage = stage;
  ql::StageScene scene = ql::buildStageScene(*mesh.pipeline, mesh.display, nullptr, view);
  ql::Camera camera = ql::defaultCamera(mesh.display, 1, float(shot.width) / float(shot.height));
  return qlrender::sharedRenderer()->render(mesh.display, scene, camera, style, shot);
}

bool nearWhite(const uint8_t* p) {
  return p[0] > 245 && p[1] > 245 && p[2] > 245;
}

int darkPixels(const ql::Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const uint8_t* p = img.pixel(x, y);
      if (p[0] < 60 && p[1] < 60 && p[2] < 70) ++n;
    }
  return n;
}

TEST(Screenshot, HasRequestedSizeAndOpaqueWhiteBackground) {
  QL_REQUIRE_RENDERER();
  ql::ScreenshotOptions shot;
  shot.width = 203;
  shot.height = 97;
  shot.supersample = 1;
  ql::Image img = renderWith(shot);
  ASSERT_EQ(img.width, 203);
  ASSERT_EQ(img.height, 97);
  EXPECT_TRUE(nearWhite(img.pixel(0, 0)));
  EXPECT_EQ(img.pixel(0, 0)[3], 255);
  EXPECT_FALSE(nearWhite(img.pixel(101, 48))) << "the mesh is in the middle";
}

TEST(Screenshot, EveryStageRendersWithoutGlErrors) {
  QL_REQUIRE_RENDERER();
  auto* r = qlrender::sharedRenderer();
  r->glError(); // clear
  for (int s = 0; s < ql::kStageCount; ++s) {
    ql::StageView v;
    v.stage = ql::Stage(s);
    qlrender::renderStage(qlrender::testMesh("torus"), v, 64, 48);
    EXPECT_EQ(r->glError(), 0u) << ql::stageName(v.stage);
  }
  EXPECT_NE(r->description().find("/"), std::string::npos) << r->description();
}

TEST(Screenshot, TransparentBackgroundKeepsOpaqueMesh) {
  QL_REQUIRE_RENDERER();
  ql::ScreenshotOptions shot;
  shot.width = 120;
  shot.height = 90;
  shot.transparentBackground = true;
  ql::Image img = renderWith(shot);
  EXPECT_EQ(img.pixel(0, 0)[3], 0);
  EXPECT_EQ(img.pixel(119, 89)[3], 0);
  EXPECT_EQ(img.pixel(60, 45)[3], 255);
  // Edge pixels are partly covered: straight alpha keeps their colour, no dark fringe from premultiplication.
  int partial = 0, darkFringe = 0;
  for (size_t i = 0; i < img.rgba.size(); i += 4) {
    int a = img.rgba[i + 3];
    if (a > 20 && a < 235) {
      ++partial;
      if (img.rgba[i] + img.rgba[i + 1] + img.rgba[i + 2] < 3 * 25) ++darkFringe;
    }
  }
  EXPECT_GT(partial, 0);
  EXPECT_LT(darkFringe, partial / 2);
}

TEST(Screenshot, TiledRenderingMatchesSingleTile) {
  QL_REQUIRE_RENDERER();
  ql::ScreenshotOptions one;
  one.width = 300;
  one.height = 200;
  one.supersample = 1;
  ql::ScreenshotOptions tiled = one;
  tiled.tileSize = 64; // 5 x 4 tiles, the last ones partial
  auto r = qlrender::compareWithGolden(renderWith(tiled), renderWith(one), {8, 0.002});
  EXPECT_TRUE(r.match) << r.message;
}

TEST(Screenshot, LinesScaleWithResolution) {
  QL_REQUIRE_RENDERER();
  ql::DrawStyle style;
  style.wireframe = false;
  ql::ScreenshotOptions small;
  small.width = 400;
  small.height = 300;
  ql::ScreenshotOptions large = small;
  large.width = 800;
  large.height = 600;
  int a = darkPixels(renderWith(small, ql::Stage::Initial, style));
  int b = darkPixels(renderWith(large, ql::Stage::Initial, style));
  ASSERT_GT(a, 50);
  // Twice the resolution, twice the width and twice the length: about four times the dark pixels.
  EXPECT_GT(b, 3 * a);
  EXPECT_LT(b, 5 * a);
}

TEST(Screenshot, SupersamplingSmoothsEdges) {
  QL_REQUIRE_RENDERER();
  // The bare surface over a transparent background: partial alpha appears only where edges are anti-aliased.
  auto& mesh = qlrender::testMesh("cube3");
  ql::StageScene scene = ql::buildStageScene(*mesh.pipeline, mesh.display, nullptr, ql::StageView());
  scene.overlay = ql::Overlay();
  auto partialAlpha = [&](int supersample) {
    ql::ScreenshotOptions shot;
    shot.width = 160;
    shot.height = 120;
    shot.supersample = supersample;
    shot.msaa = 0;
    shot.transparentBackground = true;
    ql::Image img =
        qlrender::sharedRenderer()->render(mesh.display, scene, ql::defaultCamera(mesh.display), ql::DrawStyle(), shot);
    int n = 0;
    for (size_t i = 3; i < img.rgba.size(); i += 4)
      n += img.rgba[i] > 0 && img.rgba[i] < 255;
    return n;
  };
  EXPECT_EQ(partialAlpha(1), 0);
  EXPECT_GT(partialAlpha(4), 100);
}

TEST(Screenshot, RejectsSizesBeyondTheLimit) {
  QL_REQUIRE_RENDERER();
  ql::ScreenshotOptions shot;
  shot.width = ql::kMaxScreenshotSide + 1;
  shot.height = 10;
  EXPECT_THROW(renderWith(shot), std::runtime_error);
  shot.width = 0;
  EXPECT_THROW(renderWith(shot), std::runtime_error);
}

TEST(Png, WriteIsAtomicAndRoundTrips) {
  ql::Image img;
  img.width = 3, img.height = 2;
  img.rgba = {255, 0, 0, 255, 0, 255, 0, 128, 0, 0, 255, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12};
  fs::path dir = fs::path(qlrender::outputDir()) / "png_roundtrip";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::string path = (dir / "x.png").string();
  ql::writePng(path, img);
  ql::Image back = ql::readPng(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgba, img.rgba);
  int files = 0;
  for (auto& e : fs::directory_iterator(dir))
    files += e.is_regular_file();
  EXPECT_EQ(files, 1) << "no temporary file is left behind";
  EXPECT_THROW(ql::writePng((dir / "missing" / "y.png").string(), img), std::runtime_error);
  EXPECT_FALSE(fs::exists(dir / "missing"));
}

TEST(Png, OpaqueImageRoundTripsThroughRgb) {
  ql::Image img;
  img.width = 2, img.height = 1;
  img.rgba = {10, 20, 30, 255, 40, 50, 60, 255};
  std::string path = qlrender::outputDir() + "/opaque.png";
  ql::writePng(path, img);
  EXPECT_EQ(ql::readPng(path).rgba, img.rgba);
}

TEST(CameraFile, RoundTripsEveryField) {
  ql::Camera c;
  c.target = glm::vec3(1.5f, -2, 0.25f);
  c.distance = 7.5f;
  c.yaw = -1.25f;
  c.pitch = 0.3f;
  c.fovY = 0.9f;
  c.orthographic = true;
  c.upAxis = 2;
  c.sceneCenter = glm::vec3(0.5f, 0.5f, -1);
  c.sceneRadius = 3;
  std::string path = qlrender::outputDir() + "/camera.json";
  ql::saveCamera(path, c);
  ql::Camera d = ql::loadCamera(path);
  EXPECT_EQ(d.target, c.target);
  EXPECT_FLOAT_EQ(d.distance, c.distance);
  EXPECT_FLOAT_EQ(d.yaw, c.yaw);
  EXPECT_FLOAT_EQ(d.pitch, c.pitch);
  EXPECT_FLOAT_EQ(d.fovY, c.fovY);
  EXPECT_TRUE(d.orthographic);
  EXPECT_EQ(d.upAxis, 2);
  EXPECT_EQ(d.sceneCenter, c.sceneCenter);
  EXPECT_FLOAT_EQ(d.sceneRadius, 3);
}

TEST(CameraFile, MalformedValueNamesTheKey) {
  try {
    ql::Camera::fromJson("{\"distance\": banana}", ql::Camera());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("distance"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ql::Camera::fromJson("{\"upAxis\": 7}", ql::Camera()), std::runtime_error);
  EXPECT_THROW(ql::loadCamera(qlrender::outputDir() + "/no_such_camera.json"), std::runtime_error);
}

TEST(CameraFit, FramesEveryPoint) {
  std::vector<glm::vec3> pts = {{-1, -1, -1}, {3, 1, 1}, {0, 2, -2}, {1, -0.5f, 2}};
  for (bool ortho : {false, true}) {
    ql::Camera c;
    c.orthographic = ortho;
    c.fitPoints(pts, 1.5f);
    glm::mat4 m = c.projection(1.5f) * c.view();
    float extreme = 0;
    for (const glm::vec3& p : pts) {
      glm::vec4 q = m * glm::vec4(p, 1);
      ASSERT_GT(q.w, 0);
      extreme = std::max({extreme, std::fabs(q.x / q.w), std::fabs(q.y / q.w)});
      EXPECT_GT(q.z / q.w, -1.0f);
      EXPECT_LT(q.z / q.w, 1.0f);
    }
    EXPECT_LE(extreme, 1.0f);
    EXPECT_GT(extreme, 0.85f) << "tight";
  }
}

TEST(Shaders, AreEmbedded) {
  auto names = ql::shaderNames();
  EXPECT_NE(std::find(names.begin(), names.end(), "surface.frag"), names.end());
  EXPECT_NE(ql::shaderSource("line.geom").find("#version 330 core"), std::string::npos);
  EXPECT_THROW(ql::shaderSource("nope.frag"), std::runtime_error);
}

TEST(Palette, GreedyColoringSeparatesNeighbours) {
  // A wheel: hub 0 joined to a 7-cycle 1..7 (needs 4 colours).
  std::vector<std::vector<int>> adj(8);
  auto join = [&](int a, int b) { adj[size_t(a)].push_back(b), adj[size_t(b)].push_back(a); };
  for (int i = 1; i <= 7; ++i)
    join(0, i), join(i, i % 7 + 1);
  auto color = ql::greedyColoring(adj, 12);
  for (int a = 0; a < 8; ++a)
    for (int b : adj[size_t(a)])
      EXPECT_NE(color[size_t(a)], color[size_t(b)]) << a << "-" << b;
}

TEST(Palette, PatchAdjacencyFromFaces) {
  // Faces 0-1-2-3 in a row, patches {0,1}, {2}, {3}.
  std::vector<std::vector<int>> nb = {{1}, {0, 2}, {1, 3}, {2}};
  auto adj = ql::patchAdjacency({0, 0, 1, 2}, 3, nb);
  EXPECT_EQ(adj[0], std::vector<int>({1}));
  EXPECT_EQ(adj[1], std::vector<int>({0, 2}));
  EXPECT_EQ(adj[2], std::vector<int>({1}));
}

TEST(SceneBuilding, StaRectanglesHaveXTimesYFaces) {
  auto& mesh = qlrender::testMesh("torus");
  const auto& topo = mesh.pipeline->topology();
  int checked = 0;
  for (const ql::Candidate& c : mesh.pipeline->candidates().candidates) {
    auto faces = ql::staRectangleFaces(topo, c);
    if (c.Y == 0) {
      EXPECT_TRUE(faces.empty());
      continue;
    }
    EXPECT_EQ(int(faces.size()), c.X * c.Y) << "candidate " << c.id; // injective rectangles: distinct faces
    ++checked;
  }
  EXPECT_GT(checked, 0);
}

TEST(SceneBuilding, EveryStageHasCaptionAndColours) {
  auto& mesh = qlrender::testMesh("cube3");
  ql::SolverOptions o;
  o.recordSteps = true;
  ql::LayoutSolution sol = mesh.pipeline->solve(1000, o);
  for (int s = 0; s < ql::kStageCount; ++s) {
    ql::StageView v;
    v.stage = ql::Stage(s);
    ql::StageScene scene = ql::buildStageScene(*mesh.pipeline, mesh.display, &sol, v);
    EXPECT_EQ(scene.vertexColors.size(), mesh.display.geometry.positions.size()) << ql::stageName(v.stage);
    EXPECT_FALSE(scene.caption.empty()) << ql::stageName(v.stage);
  }
}

TEST(SceneBuilding, InvalidStepsShowTheirDefects) {
  auto& mesh = qlrender::testMesh("torus");
  ql::SolverOptions o;
  o.recordSteps = true;
  ql::LayoutSolution sol = mesh.pipeline->solve(1000, o);
  const uint32_t badRed = ql::packColor(glm::vec4(0.93f, 0.33f, 0.31f, 1));
  int checked = 0;
  for (size_t k = 0; k < sol.solver.steps.size(); ++k) {
    if (sol.solver.steps[k].valid) continue;
    ql::LayoutCheck check = mesh.pipeline->arrangement(sol.solver.steps[k].selection, true);
    bool badPatch = false, overlap = false;
    for (const ql::LayoutDefect& d : check.defects) {
      if (d.kind == ql::LayoutDefect::Overlap)
        overlap = true;
      else if (d.patch >= 0 && d.patch < int(check.patches.size()))
        badPatch = true;
    }
    ql::StageView v;
    v.stage = ql::Stage::Steps;
    v.step = int(k);
    ql::StageScene scene = ql::buildStageScene(*mesh.pipeline, mesh.display, &sol, v);
    bool red = std::find(scene.vertexColors.begin(), scene.vertexColors.end(), badRed) != scene.vertexColors.end();
    EXPECT_EQ(red, badPatch) << "step " << k;
    // Overlaps add a thick line layer (twice the separatrix width) with the two candidates.
    bool thick = false;
    for (const ql::LineLayer& l : scene.overlay.lines)
      thick |= l.widthPx > 1.5f * ql::FigureStyle().separatrixWidth;
    EXPECT_EQ(thick, overlap) << "step " << k;
    EXPECT_NE(scene.caption.find("invalid"), std::string::npos) << scene.caption;
    ++checked;
  }
  if (checked == 0) GTEST_SKIP() << "the solver examined no invalid selection on this mesh";
}

TEST(SceneBuilding, FractionalStepsShowTheirSupportAndTheRejectingCut) {
  // A fractional relaxation's support is not a matching: the step shows its polylines (no arrangement) and the
  // rejecting cut's members in a thick red layer.
  auto& mesh = qlrender::testMesh("torus");
  ql::SolverOptions o;
  ql::LayoutSolution sol = mesh.pipeline->solve(1000, o);
  const int numCandidates = int(mesh.pipeline->candidates().candidates.size());
  ASSERT_GE(numCandidates, 3);
  ql::SolverStep step;
  step.fromPool = true;
  step.fractional = true;
  step.selection = {0, 1, 2};
  step.cuts = {{{1, 2}, {}}};
  sol.solver.steps = {step};
  ql::StageView v;
  v.stage = ql::Stage::Steps;
  v.step = 0;
  ql::StageScene scene = ql::buildStageScene(*mesh.pipeline, mesh.display, &sol, v);
  EXPECT_NE(scene.caption.find("fractional"), std::string::npos) << scene.caption;
  EXPECT_NE(scene.caption.find("support of 3 candidates"), std::string::npos) << scene.caption;
  const uint32_t cutRed = ql::packColor(glm::vec4(0.90f, 0.20f, 0.20f, 1));
  size_t redPoints = 0, thinPoints = 0;
  for (const ql::LineLayer& l : scene.overlay.lines) {
    if (l.widthPx > 1.5f * ql::FigureStyle().separatrixWidth)
      redPoints += size_t(std::count(l.colors.begin(), l.colors.end(), cutRed));
    else
      thinPoints += l.positions.size();
  }
  EXPECT_GT(redPoints, 0u) << "the cut's two members in red";
  EXPECT_GT(thinPoints, 0u) << "the support's polylines";
}

TEST(SceneBuilding, OutOfRangeSelectionsAreInputErrors) {
  auto& mesh = qlrender::testMesh("cube3");
  ql::StageView v;
  v.stage = ql::Stage::Sta;
  v.port = 24; // the cube has 24 ports
  EXPECT_THROW(ql::buildStageScene(*mesh.pipeline, mesh.display, nullptr, v), ql::InputError);
  v.stage = ql::Stage::Layout;
  EXPECT_THROW(ql::buildStageScene(*mesh.pipeline, mesh.display, nullptr, v), ql::InputError);
}

} // namespace
