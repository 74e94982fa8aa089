// The viewer window: GLFW + Dear ImGui 1.86 + the engine's renderer, the worker thread's results, the stage
// navigator, picking and editing, files and screenshots. Internal to app/ (entry points: viewer_entry.h).
#pragma once
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "app/viewer/viewer_picking.h"
#include "app/viewer/viewer_state.h"
#include "app/viewer/viewer_widgets.h"
#include "app/viewer/viewer_worker.h"
#include "engine/camera.h"
#include "engine/renderer.h"
#include "engine/screenshot.h"

struct GLFWwindow;

namespace ql {

struct ViewerOptions {
  std::string mesh = "default"; // a path or "default"
  std::string cameraFile;       // --view FILE: initial camera
  std::string layoutFile;       // --layout FILE: open a saved layout
  std::string smokeTestOut;     // --smoke-test OUT.png: drive every stage, screenshot, quit
  std::string guiScriptDir;     // --gui-script DIR: after the smoke test, drive the viewer with synthetic mouse and
                                // keys through its dialogs, files, ties, fixings and picking, checking each outcome
                                // (DIR holds tiny.obj and receives window captures); exit 1 on a failed check
  double smokeTimeoutSeconds = 120;
  bool hidden = false;          // --hidden: do not show the window (smoke tests)
  bool geometricLengths = false; // --length geometric: measure L_ext and L_wid on the surface (the UI's checkbox)
  CandidateFamily candidates = kToolDefaultFamily; // --candidates (the UI's two candidate checkboxes)
  int solverThreads = 1;        // --threads N: threads of the branch-and-bound, the zig-zag search and the overlap
                                // pairs (the UI's threads field)
  double quitAfterSeconds = 0;  // --quit-after S: close after S seconds (timing runs)
  bool frameStats = false;      // --frame-stats: print the UI thread's frame times at exit
  std::string captureWindowOut; // --capture-window OUT.png: with --smoke-test, also save the window (UI too),
                                // at the end and as OUT_<stage>.png at every stage
};

// True when two stage views show the same thing (stage, selection inside it, alpha, fixings).
bool sameView(const StageView& a, const StageView& b);

// State of the screenshot dialog.
struct ScreenshotDialog {
  bool open = false;
  int width = 1920, height = 1080;
  int supersample = 2;
  bool transparent = false;
  char path[1024] = "quadlayout.png";
  char cameraPath[1024] = "quadlayout_view.json";
};

class ViewerApp {
public:
  explicit ViewerApp(const ViewerOptions& options);
  ~ViewerApp();
  // Opens the window and runs until it is closed; returns the exit code.
  int run();

  // GLFW callbacks (static trampolines find the app through the window user pointer).
  void onDrop(int count, const char** paths);
  void requestRedraw(int frames = 3) { framesToDraw_ = std::max(framesToDraw_, frames); }

private:
  bool createWindow(std::string* error);
  void setupImGui();
  void rebuildFonts();
  void shutdown();

  // Per frame.
  void drainWorker();
  void syncScene();
  void handleInput();
  void handleKeys();
  void drawScene();
  void drawPanels();
  void drawLeftPanel();
  void drawRightPanel();
  void drawDialogs();
  void drawHelp();

  // Actions.
  void openMesh(const std::string& source);
  void requestSolve();
  // The view the scene should show now: the navigator's stage and selection with the fixings, alpha and greying.
  StageView wantedView() const;
  void pickAt(const glm::vec2& fbPixel);
  void centreAt(const glm::vec2& fbPixel);
  // Frames the mesh in the 3D area (keeping the direction); with `home`, also the default direction.
  void fitView(bool home);
  bool saveScreenshot(const ScreenshotOptions& shot, const std::string& path, std::string* error);
  void exportLayout(const std::string& dir);
  void saveLayoutFile(const std::string& path);
  void loadLayoutFile(const std::string& path);
  void showError(const std::string& message);
  void startZenity();

  // Geometry of the 3D area between the panels, in framebuffer pixels.
  void sceneArea(int* x0, int* x1, int* fbW, int* fbH) const;
  glm::mat4 sceneProjection() const;
  ScreenProjector projector() const;
  float pixelScale() const;

  // Smoke test (--smoke-test): a small state machine run once per frame.
  void smokeStep();
  // GUI script (--gui-script, viewer_script.cpp): synthetic input fed to ImGui before each frame, and the checks.
  void applySyntheticInput();
  void scriptStep();
  struct SyntheticEvent {
    enum Kind { Move, Press, Release, KeyDown, KeyUp, Text, Wait } kind = Wait;
    float x = 0, y = 0; // Move: window (ImGui) coordinates
    int key = 0;        // KeyDown / KeyUp: a GLFW key code
    std::string text;   // Text
  };
  std::vector<SyntheticEvent> synthetic_; // queued, one per frame
  size_t syntheticNext_ = 0;
  bool scriptActive_ = false, syntheticDown_ = false, syntheticCtrl_ = false;
  glm::vec2 syntheticMouse_{-1, -1};
  int scriptState_ = 0, scriptFrames_ = 0, scriptFailures_ = 0, scriptValue_ = 0;
  std::string scriptText_, scriptTyped_; // the script's mesh file: absolute, and as typed (relative)
  WidgetProbe probe_; // where the panels drew the items the script clicks

  ViewerOptions options_;
  GLFWwindow* window_ = nullptr;
  GlFunctions gl_;
  std::unique_ptr<Renderer> renderer_;
  ViewerSettings settings_;
  float contentScale_ = 1, uiScale_ = 1, pendingUiScale_ = 0;
  std::string iniPath_;
  Camera camera_;
  DrawStyle style_;
  bool showIrregular_ = true;

  std::unique_ptr<ViewerWorker> worker_;
  StageNavigator nav_;
  FixingsModel fixings_;
  int requestedGeneration_ = 0;
  std::shared_ptr<const LoadedMesh> mesh_;
  std::string pendingSource_; // the mesh being loaded
  std::shared_ptr<const LayoutSolution> solution_;
  int solutionId_ = 0, requestedSolveId_ = 0;
  bool solvePending_ = false;
  bool keptAfterInfeasible_ = false; // solution_ is the last valid one; the current fixings leave no layout
  int requestedFixingsRevision_ = -1;
  int64_t requestedAlphaMilli_ = 0;
  std::string solveStatus_;
  double lastSolveMs_ = 0;
  LayoutRequest request_; // what a load (the length mode) and a solve (alpha in thousandths) ask for
  int solverThreads_ = 1;  // threads of the next solves (the solution does not depend on them)
  std::unique_ptr<LayoutFile> pendingLayout_; // applied once its mesh is loaded

  std::shared_ptr<const StageScene> scene_;
  StageView shownView_, requestedView_;
  int shownSolveId_ = -1, requestedSceneSolveId_ = -1, requestedSceneGeneration_ = -1;
  bool sceneRequested_ = false;
  std::string sceneError_;
  double lastSceneMs_ = 0;

  // Input.
  int pressButton_ = -1;
  glm::vec2 pressPos_{0};
  bool dragging_ = false;
  std::vector<std::string> droppedPaths_;

  // UI.
  int framesToDraw_ = 3;
  std::string errorMessage_;
  bool openErrorPopup_ = false;
  bool openPrompt_ = false;
  char openPath_[1024] = "";
  char exportDir_[1024] = "quadlayout_out";
  char layoutPath_[1024] = "layout.qlayout";
  ScreenshotDialog shot_;
  std::string statusLine_;
  bool zenityAvailable_ = false;
  // The optional zenity file dialog runs on its own detached thread; it shares only this state with the app,
  // so the app may close while the dialog is still open.
  struct ZenityState {
    std::mutex mutex;
    bool running = false, done = false;
    std::string result;
  };
  std::shared_ptr<ZenityState> zenity_ = std::make_shared<ZenityState>();

  // Smoke test.
  int smokeState_ = 0, smokeStage_ = 0, smokeFrames_ = 0;
  double smokeStart_ = 0;
  int exitCode_ = 0;
  bool captureWindow_ = false; // read the window back buffer after this frame UI (to capturePath_)
  std::string capturePath_;
  // Frame times of the UI thread (from the end of the event wait to after the swap), overall and while solving.
  struct FrameStats {
    int frames = 0, solvingFrames = 0;
    double maxMs = 0, maxSolvingMs = 0, sumSolvingMs = 0, maxDrainMs = 0;
  } frameStats_; // read the window's back buffer after this frame's UI

  // Saves the current back buffer (scene and UI) as a PNG.
  void captureWindow(const std::string& path);
};

} // namespace ql
