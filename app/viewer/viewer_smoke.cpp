// `quadlayout view --smoke-test OUT.png`: drives every stage of the real window (a port picked through the
// picking path on the way), saves a screenshot through the GUI path and exits; used by the gui test.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>

#include "app/viewer/viewer_app.h"

namespace ql {

void ViewerApp::smokeStep() {
  requestRedraw(2);
  const double elapsed = glfwGetTime() - smokeStart_;
  auto finish = [&](int code, const std::string& message) {
    std::fprintf(code == 0 ? stdout : stderr, "smoke test: %s\n", message.c_str());
    std::fflush(stdout);
    exitCode_ = code;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
    options_.smokeTestOut.clear();
  };
  if (elapsed > options_.smokeTimeoutSeconds) {
    finish(1, "timed out in state " + std::to_string(smokeState_) + " (stage " + std::to_string(smokeStage_) + ")");
    return;
  }
  if (smokeState_ == 3) {
    scriptStep(); // the script expects errors of its own
    return;
  }
  if (!errorMessage_.empty()) {
    finish(1, "error: " + errorMessage_);
    return;
  }
  switch (smokeState_) {
  case 0: // wait for the mesh and its solution
    if (mesh_ && solution_ && !solvePending_) {
      std::printf("smoke test: loaded %s, %s\n", mesh_->name.c_str(), solveStatus_.c_str());
      smokeState_ = 1;
      smokeStage_ = 0;
      nav_.setStage(Stage(0));
      smokeFrames_ = 0;
    }
    break;
  case 1: { // every stage: wait until its scene is shown, draw a few frames, go on
    const StageView want = wantedView();
    if (scene_ && sameView(shownView_, want) && !sceneRequested_) {
      if (++smokeFrames_ >= 3) {
        std::printf("smoke test: stage %s: %s\n", stageName(nav_.stage()), scene_->caption.c_str());
        if (!options_.captureWindowOut.empty()) {
          std::string base = options_.captureWindowOut;
          if (base.size() > 4 && base.substr(base.size() - 4) == ".png") base.resize(base.size() - 4);
          captureWindow_ = true;
          capturePath_ = base + "_" + stageName(nav_.stage()) + ".png";
        }
        if (nav_.stage() == Stage::Ports) {
          // Click on the arrow of the first visible port, through the real picking path.
          const LayoutPipeline& pl = *mesh_->pipeline;
          const ScreenProjector proj = projector();
          for (size_t p = 0; p < pl.topology().ports.size(); ++p) {
            int h = pl.topology().ports[p];
            const auto a = pl.mesh().point(Mesh::VertexHandle(pl.topology().from(h)));
            const auto b = pl.mesh().point(Mesh::VertexHandle(pl.topology().to[size_t(h)]));
            glm::vec3 mid(float(a[0] + 0.4 * (b[0] - a[0])), float(a[1] + 0.4 * (b[1] - a[1])),
                          float(a[2] + 0.4 * (b[2] - a[2])));
            glm::vec2 s;
            if (!proj.project(mid, &s)) continue;
            int picked = pickPort(pl, *mesh_->display, proj, s, 10.0f * uiScale_);
            if (picked >= 0) {
              pickAt(s);
              std::printf("smoke test: clicked port %d, the viewer picked port %d\n", int(p), nav_.port());
              break;
            }
          }
          if (nav_.stage() != Stage::Sta) nav_.setStage(Stage::Sta);
        } else if (nav_.stage() == Stage::Ties) {
          smokeState_ = 2;
          break;
        } else {
          nav_.nextStage();
        }
        smokeFrames_ = 0;
      }
    }
    break;
  }
  case 2: { // a screenshot through the GUI path (offscreen framebuffer in the window's context)
    ScreenshotOptions shot;
    shot.width = 640;
    shot.height = 480;
    std::string error;
    if (!saveScreenshot(shot, options_.smokeTestOut, &error)) {
      finish(1, "screenshot failed: " + error);
    } else {
      captureWindow_ = !options_.captureWindowOut.empty();
      capturePath_ = options_.captureWindowOut;
      if (!options_.guiScriptDir.empty()) {
        std::printf("smoke test: wrote %s, going on with the GUI script\n", options_.smokeTestOut.c_str());
        smokeState_ = 3;
        scriptActive_ = true;
        break;
      }
      finish(0, "wrote " + options_.smokeTestOut);
    }
    break;
  }
  }
}

} // namespace ql
