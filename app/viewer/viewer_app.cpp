// The viewer window: GLFW + ImGui setup, the frame loop (redraw on demand), worker results, the 3D view.
#include "app/viewer/viewer_app.h"

#include <GLFW/glfw3.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_opengl3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <glm/gtc/matrix_transform.hpp>

#include "algo/core/error.h"
#include "algo/mesh/default_mesh.h"
#include "app/scene/render_mesh_source.h"

namespace ql {
namespace {

ViewerApp* appOf(GLFWwindow* w) {
  return static_cast<ViewerApp*>(glfwGetWindowUserPointer(w));
}

// The viewer's callbacks only ask for redraws (and collect drops); ImGui, installed after them, chains to them.
void onCursor(GLFWwindow* w, double, double) {
  appOf(w)->requestRedraw();
}
void onButton(GLFWwindow* w, int, int, int) {
  appOf(w)->requestRedraw();
}
void onScroll(GLFWwindow* w, double, double) {
  appOf(w)->requestRedraw();
}
void onKey(GLFWwindow* w, int, int, int, int) {
  appOf(w)->requestRedraw();
}
void onChar(GLFWwindow* w, unsigned) {
  appOf(w)->requestRedraw();
}
void onDropCb(GLFWwindow* w, int n, const char** paths) {
  appOf(w)->onDrop(n, paths);
}
void onResize(GLFWwindow* w, int, int) {
  appOf(w)->requestRedraw();
}
void onRefresh(GLFWwindow* w) {
  appOf(w)->requestRedraw();
}
void onScale(GLFWwindow* w, float, float) {
  appOf(w)->requestRedraw();
}
void onGlfwError(int code, const char* text) {
  std::fprintf(stderr, "quadlayout: GLFW error %d: %s\n", code, text);
}

void* glfwLoader(const char* name) {
  return reinterpret_cast<void*>(glfwGetProcAddress(name));
}

} // namespace

bool sameView(const StageView& a, const StageView& b) {
  return a.stage == b.stage && a.port == b.port && a.candidate == b.candidate && a.step == b.step && a.tie == b.tie &&
         a.alphaMilli == b.alphaMilli && a.forcedIn == b.forcedIn && a.forcedOut == b.forcedOut &&
         a.greyed == b.greyed;
}

namespace {

std::function<Mesh()> meshMaker(const std::string& source) {
  return [source] { return loadMeshSource(source); };
}

} // namespace

ViewerApp::ViewerApp(const ViewerOptions& options) : options_(options) {
  settings_ = loadSettings();
  request_.candidates.length = options.geometricLengths ? LengthMode::Geometric : LengthMode::Edges;
  request_.candidates.family = options.candidates;
  request_.alphaMilli = toolDefaultAlphaMilli(options.candidates);
  solverThreads_ = std::max(1, options.solverThreads);
  style_.wireframe = settings_.wireframe;
  style_.shading = settings_.flatShading ? Shading::Flat : Shading::Smooth;
  style_.background = glm::vec4(1, 1, 1, 1);
  zenityAvailable_ = std::system("command -v zenity >/dev/null 2>&1") == 0;
}

ViewerApp::~ViewerApp() {
  shutdown();
}

void ViewerApp::onDrop(int count, const char** paths) {
  for (int i = 0; i < count; ++i)
    droppedPaths_.push_back(paths[i]);
  requestRedraw();
}

bool ViewerApp::createWindow(std::string* error) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) {
    *error = "cannot initialise GLFW (no display?)";
    return false;
  }
  // Window MSAA samples: QL_MSAA overrides the default (4 on a GPU; 0 on software rasterisers such as llvmpipe,
  // which run MSAA on the CPU; lines and points are anti-aliased in their shaders anyway).
  const char* env = std::getenv("QL_MSAA");
  int samples = env ? std::clamp(std::atoi(env), 0, 16) : 4;
  auto open = [&](int msaa) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_SAMPLES, msaa);
    glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);
    if (options_.hidden) glfwWindowHint(GLFW_VISIBLE, GLFW_FALSE);
    window_ = glfwCreateWindow(settings_.windowWidth, settings_.windowHeight, "quadlayout", nullptr, nullptr);
    if (!window_ && msaa > 0) return false;
    return window_ != nullptr;
  };
  if (!open(samples) && samples > 0) open(0); // some virtual displays have no multisampled visual
  if (window_ && !env && samples > 0) {
    glfwMakeContextCurrent(window_);
    auto getString = reinterpret_cast<const GLubyte* (*)(GLenum)>(glfwGetProcAddress("glGetString"));
    const char* renderer = getString ? reinterpret_cast<const char*>(getString(GL_RENDERER)) : nullptr;
    const std::string name = renderer ? renderer : "";
    if (name.find("llvmpipe") != std::string::npos || name.find("softpipe") != std::string::npos ||
        name.find("swrast") != std::string::npos) {
      glfwMakeContextCurrent(nullptr);
      glfwDestroyWindow(window_);
      window_ = nullptr;
      open(0);
    }
  }
  if (!window_) {
    *error = "cannot open an OpenGL 3.3 core window";
    return false;
  }
  glfwSetWindowUserPointer(window_, this);
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  if (!loadGlFunctions(gl_, &glfwLoader, error)) return false;
  try {
    renderer_ = std::make_unique<Renderer>(gl_);
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  float sx = 1, sy = 1;
  glfwGetWindowContentScale(window_, &sx, &sy);
  contentScale_ = std::max(1.0f, std::max(sx, sy));
  uiScale_ = settings_.uiScale > 0 ? settings_.uiScale : contentScale_;
  // The viewer's callbacks first: ImGui_ImplGlfw_InitForOpenGL(win, true) chains to them.
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetMouseButtonCallback(window_, onButton);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetKeyCallback(window_, onKey);
  glfwSetCharCallback(window_, onChar);
  glfwSetDropCallback(window_, onDropCb);
  glfwSetFramebufferSizeCallback(window_, onResize);
  glfwSetWindowRefreshCallback(window_, onRefresh);
  glfwSetWindowContentScaleCallback(window_, onScale);
  return true;
}

void ViewerApp::setupImGui() {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  std::string dir = configDir();
  if (!dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    iniPath_ = dir + "/imgui.ini";
    io.IniFilename = ec ? nullptr : iniPath_.c_str();
  } else {
    io.IniFilename = nullptr; // never the working folder
  }
  ImGui_ImplGlfw_InitForOpenGL(window_, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  rebuildFonts();
}

void ViewerApp::rebuildFonts() {
  ImGuiIO& io = ImGui::GetIO();
  io.Fonts->Clear();
  const char* candidates[] = {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf"};
  ImFont* font = nullptr;
  for (const char* path : candidates)
    if (std::filesystem::exists(path)) {
      font = io.Fonts->AddFontFromFileTTF(path, std::round(15.0f * uiScale_));
      if (font) break;
    }
  if (!font) {
    ImFontConfig cfg;
    cfg.SizePixels = std::round(13.0f * uiScale_);
    io.Fonts->AddFontDefault(&cfg);
  }
  ImGuiStyle fresh;
  ImGui::StyleColorsLight(&fresh);
  fresh.WindowRounding = 0;
  fresh.FrameRounding = 3;
  fresh.GrabRounding = 3;
  fresh.WindowBorderSize = 0;
  fresh.ScaleAllSizes(uiScale_);
  ImGui::GetStyle() = fresh;
  ImGui_ImplOpenGL3_DestroyFontsTexture();
  ImGui_ImplOpenGL3_CreateFontsTexture();
}

void ViewerApp::shutdown() {
  worker_.reset();
  if (!window_) return;
  int w = 0, h = 0;
  glfwGetWindowSize(window_, &w, &h);
  if (w > 0 && h > 0 && !options_.hidden) {
    float cs = contentScale_ > 0 ? contentScale_ : 1;
    settings_.windowWidth = int(std::lround(w / cs));
    settings_.windowHeight = int(std::lround(h / cs));
  }
  settings_.wireframe = style_.wireframe;
  settings_.flatShading = style_.shading == Shading::Flat;
  saveSettings(settings_);
  renderer_.reset();
  if (ImGui::GetCurrentContext()) {
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  }
  glfwDestroyWindow(window_);
  window_ = nullptr;
  glfwTerminate();
}

int ViewerApp::run() {
  std::string error;
  if (!createWindow(&error)) {
    std::fprintf(stderr, "quadlayout: %s\n", error.c_str());
    shutdown();
    return 1;
  }
  setupImGui();
  worker_ = std::make_unique<ViewerWorker>([] { glfwPostEmptyEvent(); });
  if (!options_.layoutFile.empty())
    loadLayoutFile(options_.layoutFile);
  else
    openMesh(options_.mesh);
  if (!options_.cameraFile.empty()) {
    try {
      camera_ = loadCamera(options_.cameraFile, camera_);
    } catch (const std::exception& e) {
      showError(e.what());
    }
  }
  smokeStart_ = glfwGetTime();

  while (!glfwWindowShouldClose(window_)) {
    const bool busy =
        worker_->loading() || worker_->solving() || solvePending_ || sceneRequested_ || !options_.smokeTestOut.empty();
    if (framesToDraw_ <= 0) {
      // Redraw on demand: sleep until an event, a worker result (glfwPostEmptyEvent) or a progress tick.
      glfwWaitEventsTimeout(busy ? 0.1 : 1.0);
      framesToDraw_ = 1;
    } else {
      glfwPollEvents();
    }
    --framesToDraw_;
    const double frameStart = glfwGetTime();
    if (options_.quitAfterSeconds > 0 && frameStart - smokeStart_ > options_.quitAfterSeconds)
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
    if (pendingUiScale_ > 0) {
      uiScale_ = pendingUiScale_;
      pendingUiScale_ = 0;
      rebuildFonts();
    }
    const double drainStart = glfwGetTime();
    drainWorker();
    frameStats_.maxDrainMs = std::max(frameStats_.maxDrainMs, 1000.0 * (glfwGetTime() - drainStart));
    if (!droppedPaths_.empty()) {
      std::string path = droppedPaths_.back();
      droppedPaths_.clear();
      if (path.size() > 8 && path.substr(path.size() - 8) == ".qlayout")
        loadLayoutFile(path);
      else
        openMesh(path);
    }
    {
      std::string picked;
      {
        std::lock_guard<std::mutex> lock(zenity_->mutex);
        if (zenity_->done) {
          zenity_->done = false;
          picked = zenity_->result;
        }
      }
      if (!picked.empty()) openMesh(picked);
    }

    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    applySyntheticInput();
    ImGui::NewFrame();
    handleInput();
    drawPanels();
    syncScene();
    if (!options_.smokeTestOut.empty()) smokeStep();
    ImGui::Render();

    drawScene();
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
    if (captureWindow_) {
      captureWindow_ = false;
      captureWindow(capturePath_);
    }
    glfwSwapBuffers(window_);
    const double ms = 1000.0 * (glfwGetTime() - frameStart);
    ++frameStats_.frames;
    frameStats_.maxMs = std::max(frameStats_.maxMs, ms);
    if (worker_->solving()) {
      ++frameStats_.solvingFrames;
      frameStats_.maxSolvingMs = std::max(frameStats_.maxSolvingMs, ms);
      frameStats_.sumSolvingMs += ms;
    }
  }
  if (options_.frameStats)
    std::printf("frame stats: %d frames, max %.1f ms (result uploads at most %.1f ms); while solving: %d frames, "
                "max %.1f ms, mean %.1f ms\n",
                frameStats_.frames, frameStats_.maxMs, frameStats_.maxDrainMs, frameStats_.solvingFrames,
                frameStats_.maxSolvingMs,
                frameStats_.solvingFrames ? frameStats_.sumSolvingMs / frameStats_.solvingFrames : 0.0);
  shutdown();
  return exitCode_;
}

// ---- worker results ----------------------------------------------------------------------------------------

void ViewerApp::drainWorker() {
  if (auto load = worker_->takeLoad()) {
    requestRedraw();
    if (load->generation == requestedGeneration_) {
      if (!load->mesh) {
        showError(messageNamingPath(load->source, load->error));
        pendingLayout_.reset();
      } else {
        const bool first = !mesh_;
        mesh_ = load->mesh;
        solution_.reset();
        keptAfterInfeasible_ = false;
        scene_.reset();
        shownSolveId_ = -1;
        renderer_->setSurface(mesh_->display->geometry, mesh_->display->packedVertices);
        renderer_->setOverlay(Overlay());
        if (!(first && !options_.cameraFile.empty())) fitView(first); // a --view camera is kept as saved
        fixings_ = FixingsModel();
        nav_ = StageNavigator();
        nav_.setCounts(int(mesh_->pipeline->topology().ports.size()), 0, 0);
        settings_.addRecent(mesh_->source);
        statusLine_.clear(); // "wrote ..." and the like were about the previous mesh
        glfwSetWindowTitle(window_, ("quadlayout - " + meshSourceName(mesh_->source)).c_str());
        if (pendingLayout_) {
          try {
            request_.alphaMilli = pendingLayout_->alphaMilli;
            fixings_.loadText(pendingLayout_->fixingsText, int(mesh_->pipeline->candidates().candidates.size()));
            nav_.setStage(Stage::Layout);
          } catch (const std::exception& e) {
            showError(e.what());
          }
          pendingLayout_.reset();
        }
        requestSolve();
      }
    }
  }
  if (auto solve = worker_->takeSolve()) {
    requestRedraw();
    if (mesh_ && solve->meshGeneration == mesh_->generation && solve->solveId == requestedSolveId_) {
      solvePending_ = false;
      lastSolveMs_ = solve->ms;
      const bool noLayout = solve->solution && !solve->cancelled && solve->solution->ties.empty() &&
                            solve->solution->solver.status == SolverStatus::Infeasible;
      if (noLayout && (!fixings_.in().empty() || !fixings_.out().empty())) {
        // The fixings leave no quad layout: say so in words, keep the last valid layout (greyed) until the user acts.
        const bool keep = solution_ && !solution_->ties.empty();
        if (!keep) {
          solution_ = solve->solution;
          solutionId_ = solve->solveId;
          nav_.setCounts(int(mesh_->pipeline->topology().ports.size()), int(solution_->solver.steps.size()), 0);
        }
        keptAfterInfeasible_ = keep;
        solveStatus_ = infeasibleFixingsMessage(mesh_->pipeline->candidates(), fixings_.in(), fixings_.out());
      } else if (solve->solution && (!solve->cancelled || !solve->solution->ties.empty())) {
        keptAfterInfeasible_ = false;
        solution_ = solve->solution;
        solutionId_ = solve->solveId;
        const SolverResult& r = solution_->solver;
        nav_.setCounts(int(mesh_->pipeline->topology().ports.size()), int(r.steps.size()), int(solution_->ties.size()));
        char buf[256];
        std::snprintf(buf, sizeof buf, "%s: energy %.3f, %d ties, %lld nodes, %.0f ms", toString(r.status),
                      double(r.energy) / 1000.0, int(solution_->ties.size()), (long long)r.nodes, solve->ms);
        solveStatus_ = buf;
        if (solve->cancelled) solveStatus_ += " - showing the best layout found before the cancel";
        if (r.status == SolverStatus::LimitReached) solveStatus_ += " - " + r.failure; // says when none was found
        else if (solution_->ties.empty()) solveStatus_ += " (no layout: " + r.failure + ")";
      } else if (solve->cancelled) {
        solveStatus_ = "cancelled";
      } else {
        solveStatus_ = "failed: " + solve->error;
        showError("the solver failed: " + solve->error);
      }
    }
  }
  if (auto scene = worker_->takeScene()) {
    requestRedraw();
    if (mesh_ && scene->meshGeneration == mesh_->generation) {
      lastSceneMs_ = scene->ms;
      if (sceneRequested_ && sameView(scene->view, requestedView_) && scene->solveId == requestedSceneSolveId_)
        sceneRequested_ = false;
      if (scene->scene) {
        scene_ = scene->scene;
        shownView_ = scene->view;
        shownSolveId_ = scene->solveId;
        sceneError_.clear();
        renderer_->setSurfaceColors(scene_->vertexColors);
        renderer_->setSurfacePieces(scene_->pieces, scene_->pieceColors);
        renderer_->setOverlay(scene_->overlay);
      } else {
        sceneError_ = scene->error;
      }
    }
  }
}

void ViewerApp::requestSolve() {
  if (!mesh_) return;
  SolveRequest r;
  r.alphaMilli = request_.alphaMilli;
  r.forceIn = fixings_.in();
  r.forceOut = fixings_.out();
  r.fixingsRevision = fixings_.revision();
  r.threads = solverThreads_;
  requestedFixingsRevision_ = r.fixingsRevision;
  requestedAlphaMilli_ = r.alphaMilli;
  requestedSolveId_ = worker_->requestSolve(mesh_, r);
  solvePending_ = true;
  solveStatus_ = "solving...";
  requestRedraw();
}

void ViewerApp::syncScene() {
  if (!mesh_) return;
  // Fixings or alpha changed since the last request: re-solve at once (a running solve is cancelled).
  if (fixings_.revision() != requestedFixingsRevision_ || request_.alphaMilli != requestedAlphaMilli_) requestSolve();
  if (!nav_.ready()) return;
  const StageView want = wantedView();
  const int solveId = stageNeedsSolution(want.stage) ? solutionId_ : 0;
  const bool shown = scene_ && sameView(shownView_, want) && shownSolveId_ == solveId;
  const bool asked = sceneRequested_ && sameView(requestedView_, want) && requestedSceneSolveId_ == solveId &&
                     requestedSceneGeneration_ == mesh_->generation;
  if (shown || asked) return;
  requestedView_ = want;
  requestedSceneSolveId_ = solveId;
  requestedSceneGeneration_ = mesh_->generation;
  sceneRequested_ = true;
  worker_->requestScene(mesh_, stageNeedsSolution(want.stage) ? solution_ : nullptr, solveId, want);
}

StageView ViewerApp::wantedView() const {
  StageView want = nav_.view();
  want.forcedIn = fixings_.in();
  want.forcedOut = fixings_.out();
  want.alphaMilli = request_.alphaMilli;
  want.greyed = keptAfterInfeasible_;
  return want;
}

void ViewerApp::openMesh(const std::string& source) {
  pendingSource_ = source;
  CandidateOptions candidates = request_.candidates;
  candidates.threads = solverThreads_; // the zig-zag search's and the overlap pairs' threads (neither depends on them)
  requestedGeneration_ = worker_->requestLoad(source, meshMaker(source), candidates);
  solvePending_ = false;
  requestRedraw();
}

void ViewerApp::showError(const std::string& message) {
  errorMessage_ = message;
  openErrorPopup_ = true;
  std::fprintf(stderr, "quadlayout: %s\n", message.c_str());
  requestRedraw();
}

// ---- view geometry -----------------------------------------------------------------------------------------

void ViewerApp::sceneArea(int* x0, int* x1, int* fbW, int* fbH) const {
  int winW = 1, winH = 1;
  glfwGetWindowSize(window_, &winW, &winH);
  glfwGetFramebufferSize(window_, fbW, fbH);
  const float toFb = winW > 0 ? float(*fbW) / float(winW) : 1.0f;
  float left = settings_.showLeftPanel ? settings_.leftPanelWidth * uiScale_ : 0;
  float right = settings_.showRightPanel ? settings_.rightPanelWidth * uiScale_ : 0;
  // Panels never take more than 70% of the window.
  float maxPanels = 0.7f * float(winW);
  if (left + right > maxPanels && left + right > 0) {
    float k = maxPanels / (left + right);
    left *= k, right *= k;
  }
  *x0 = int(std::lround(left * toFb));
  *x1 = std::max(*x0 + 1, int(std::lround((float(winW) - right) * toFb)));
}

glm::mat4 ViewerApp::sceneProjection() const {
  int x0, x1, fbW, fbH;
  sceneArea(&x0, &x1, &fbW, &fbH);
  fbW = std::max(fbW, 1);
  fbH = std::max(fbH, 1);
  const float areaW = float(x1 - x0);
  // Project for the free area's aspect, then squeeze and shift it into that area of the full framebuffer.
  glm::mat4 proj = camera_.projection(areaW / float(fbH));
  const float sx = areaW / float(fbW), ox = float(x0 + x1) / float(fbW) - 1.0f;
  return glm::translate(glm::mat4(1.0f), glm::vec3(ox, 0, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(sx, 1, 1)) * proj;
}

ScreenProjector ViewerApp::projector() const {
  int x0, x1, fbW, fbH;
  sceneArea(&x0, &x1, &fbW, &fbH);
  return ScreenProjector::from(camera_, sceneProjection(), fbW, fbH);
}

float ViewerApp::pixelScale() const {
  int fbW = 1, fbH = 1;
  glfwGetFramebufferSize(window_, &fbW, &fbH);
  // The same rule as screenshots (height / 720), so the window previews the figure.
  return std::max(0.5f * contentScale_, float(fbH) / 720.0f);
}

void ViewerApp::drawScene() {
  int fbW = 0, fbH = 0;
  glfwGetFramebufferSize(window_, &fbW, &fbH);
  if (fbW <= 0 || fbH <= 0) return;
  FrameSetup frame;
  frame.view = camera_.view();
  frame.proj = sceneProjection();
  frame.orthographic = camera_.orthographic;
  frame.width = fbW;
  frame.height = fbH;
  DrawStyle style = style_;
  style.pixelScale = pixelScale();
  style.showSurface = mesh_ != nullptr;
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  renderer_->draw(frame, style);
}

} // namespace ql
