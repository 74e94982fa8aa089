// The viewer's mouse and keys: orbit / pan / zoom, click versus drag, picking and editing, stage keys.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_widgets.h"

namespace ql {

void ViewerApp::handleInput() {
  ImGuiIO& io = ImGui::GetIO();
  int winW = 1, winH = 1, fbW = 1, fbH = 1;
  glfwGetWindowSize(window_, &winW, &winH);
  glfwGetFramebufferSize(window_, &fbW, &fbH);
  const float toFb = winW > 0 ? float(fbW) / float(winW) : 1.0f;
  const glm::vec2 mouse(io.MousePos.x * toFb, io.MousePos.y * toFb);

  if (pressButton_ < 0 && !io.WantCaptureMouse) {
    for (int b = 0; b < 3; ++b)
      if (ImGui::IsMouseClicked(b)) {
        pressButton_ = b;
        pressPos_ = mouse;
        dragging_ = false;
        break;
      }
    if (ImGui::IsMouseDoubleClicked(0)) centreAt(mouse);
    if (io.MouseWheel != 0 && mesh_) {
      camera_.zoom(std::pow(0.88f, io.MouseWheel));
      requestRedraw();
    }
  }
  if (pressButton_ >= 0) {
    if (glm::length(mouse - pressPos_) > kClickSlopPixels * uiScale_) dragging_ = true;
    glm::vec2 d(io.MouseDelta.x * toFb, io.MouseDelta.y * toFb);
    if (dragging_ && (d.x != 0 || d.y != 0)) {
      const bool pan = pressButton_ == 1 || pressButton_ == 2 || io.KeyShift;
      if (pan)
        camera_.pan(d.x, d.y, float(fbH));
      else
        camera_.orbit(d.x, d.y, 0.45f * float(fbH));
      requestRedraw();
    }
    if (ImGui::IsMouseReleased(pressButton_)) {
      if (!dragging_ && pressButton_ == 0) pickAt(pressPos_);
      pressButton_ = -1;
      dragging_ = false;
    }
  }
  if (!io.WantCaptureKeyboard) handleKeys();
}

void ViewerApp::handleKeys() {
  ImGuiIO& io = ImGui::GetIO();
  auto pressed = [](int key) { return ImGui::IsKeyPressed(key); };
  if (io.KeyCtrl) {
    if (pressed(GLFW_KEY_O)) openPrompt_ = true;
    fixingsKeys(fixings_);
    if (pressed(GLFW_KEY_S)) saveLayoutFile(layoutPath_);
    return;
  }
  navigatorKeys(nav_);
  if (pressed(GLFW_KEY_R) || pressed(GLFW_KEY_HOME)) fitView(true);
  if (pressed(GLFW_KEY_F)) fitView(false);
  if (pressed(GLFW_KEY_W)) style_.wireframe = !style_.wireframe;
  if (pressed(GLFW_KEY_S)) style_.shading = style_.shading == Shading::Flat ? Shading::Smooth : Shading::Flat;
  if (pressed(GLFW_KEY_O)) camera_.orthographic = !camera_.orthographic;
  if (pressed(GLFW_KEY_P)) shot_.open = true;
  if (pressed(GLFW_KEY_H) || pressed(GLFW_KEY_F1)) settings_.showHelp = !settings_.showHelp;
  if (pressed(GLFW_KEY_TAB)) {
    bool show = !(settings_.showLeftPanel || settings_.showRightPanel);
    settings_.showLeftPanel = settings_.showRightPanel = show;
  }
  if (pressed(GLFW_KEY_ESCAPE)) {
    shot_.open = false;
    settings_.showHelp = false;
    if (solvePending_) worker_->cancelSolve();
  }
}

void ViewerApp::pickAt(const glm::vec2& px) {
  if (!mesh_) return;
  const LayoutPipeline& pl = *mesh_->pipeline;
  const ScreenProjector proj = projector();
  // A few pixels of the screen (framebuffer pixels per window pixel on HiDPI), not scaled with the UI.
  int winW = 1, fbW = 1, h = 1;
  glfwGetWindowSize(window_, &winW, &h);
  glfwGetFramebufferSize(window_, &fbW, &h);
  const float radius = kPickRadiusPixels * (winW > 0 ? float(fbW) / float(winW) : 1.0f);
  const Stage stage = nav_.stage();
  if (stage == Stage::Candidates || stage == Stage::Sta) {
    // A port first (pick it and show its STAs); else a candidate polyline (force it in, or release it).
    int port = pickPort(pl, *mesh_->display, proj, px, radius);
    if (port >= 0) {
      nav_.setPort(port);
      nav_.setStage(Stage::Sta);
      return;
    }
    std::vector<int> ids;
    if (stage == Stage::Sta && nav_.port() < int(pl.candidates().ofPort.size()))
      ids = pl.candidates().ofPort[size_t(nav_.port())];
    else
      for (const Candidate& c : pl.candidates().candidates)
        ids.push_back(c.id);
    int c = pickCandidate(pl, ids, proj, px, radius, mesh_->display.get());
    if (c >= 0) {
      if (fixings_.isIn(c))
        fixings_.remove(c);
      else
        fixings_.forceIn(c);
    }
    return;
  }
  if (stage == Stage::Layout || stage == Stage::Ties || stage == Stage::Steps) {
    // A separatrix of the shown layout: forbid it (or release a fixing).
    std::vector<int> ids;
    const LayoutCheck* check = nullptr;
    if (solution_ && stage != Stage::Steps) {
      int k = stage == Stage::Ties ? nav_.tie() : 0;
      if (k < int(solution_->ties.size())) check = &solution_->ties[size_t(k)];
    }
    if (check) {
      for (const LayoutArc& a : check->arcs)
        if (a.candidate >= 0) ids.push_back(a.candidate); // not the boundary's arcs (open meshes)
    } else if (solution_ && stage == Stage::Steps && nav_.step() >= 0 &&
               nav_.step() < int(solution_->solver.steps.size())) {
      ids = solution_->solver.steps[size_t(nav_.step())].selection;
    }
    for (int id : fixings_.in())
      ids.push_back(id);
    for (int id : fixings_.out())
      ids.push_back(id);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    int c = pickCandidate(pl, ids, proj, px, radius, mesh_->display.get());
    if (c >= 0) {
      if (fixings_.isOut(c) || fixings_.isIn(c))
        fixings_.remove(c);
      else
        fixings_.forceOut(c);
    }
    return;
  }
  int port = pickPort(pl, *mesh_->display, proj, px, radius);
  if (port >= 0) {
    nav_.setPort(port);
    nav_.setStage(Stage::Sta);
  }
}

void ViewerApp::fitView(bool home) {
  if (home) camera_.reset();
  if (!mesh_) return;
  int x0, x1, fbW, fbH;
  sceneArea(&x0, &x1, &fbW, &fbH);
  camera_.fitPoints(mesh_->display->geometry.positions, float(std::max(x1 - x0, 1)) / float(std::max(fbH, 1)));
  requestRedraw();
}

void ViewerApp::centreAt(const glm::vec2& px) {
  if (!mesh_) return;
  const ScreenProjector proj = projector();
  const auto& g = mesh_->display->geometry;
  float best = 30.0f * uiScale_;
  int bestIndex = -1;
  for (size_t i = 0; i < g.positions.size(); i += 4) { // one corner per face is enough to find the spot
    glm::vec2 s;
    if (!proj.project(g.positions[i], &s) || !proj.facing(g.positions[i], g.normals[i])) continue;
    float d = glm::length(s - px);
    if (d < best) best = d, bestIndex = int(i);
  }
  if (bestIndex >= 0) {
    glm::vec3 eye = camera_.eye();
    camera_.target = g.positions[size_t(bestIndex)];
    camera_.distance = glm::length(eye - camera_.target);
  }
}

} // namespace ql
