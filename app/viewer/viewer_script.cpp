// `quadlayout view --smoke-test OUT.png --gui-script DIR`: after the smoke test, the viewer is driven with synthetic
// mouse and keys (fed to ImGui before each frame, as the GLFW backend would) through the Open and Error dialogs,
// recent files, ties, infeasible fixings, picking, the Screenshot window and the picked port, and each outcome is
// checked. Used by the gui test (tests/ui/gui_smoke.sh).
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "app/scene/render_palette.h"
#include "app/viewer/viewer_app.h"
#include "util/file_util.h"

namespace ql {

void ViewerApp::applySyntheticInput() {
  if (!scriptActive_) return;
  ImGuiIO& io = ImGui::GetIO();
  if (syntheticNext_ < synthetic_.size()) {
    const SyntheticEvent& e = synthetic_[syntheticNext_++];
    switch (e.kind) {
    case SyntheticEvent::Move:
      syntheticMouse_ = glm::vec2(e.x, e.y);
      break;
    case SyntheticEvent::Press:
      syntheticDown_ = true;
      break;
    case SyntheticEvent::Release:
      syntheticDown_ = false;
      break;
    case SyntheticEvent::KeyDown:
      if (e.key == GLFW_KEY_LEFT_CONTROL) syntheticCtrl_ = true;
      io.KeysDown[e.key] = true;
      break;
    case SyntheticEvent::KeyUp:
      if (e.key == GLFW_KEY_LEFT_CONTROL) syntheticCtrl_ = false;
      io.KeysDown[e.key] = false;
      break;
    case SyntheticEvent::Text:
      io.AddInputCharactersUTF8(e.text.c_str());
      break;
    case SyntheticEvent::Wait:
      break;
    }
  }
  io.MousePos = ImVec2(syntheticMouse_.x, syntheticMouse_.y);
  io.MouseDown[0] = syntheticDown_;
  io.KeyCtrl = syntheticCtrl_;
  requestRedraw(2);
}

namespace {

size_t count(const std::string& text, const std::string& part) {
  size_t n = 0;
  for (size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++n;
  return n;
}

} // namespace

void ViewerApp::scriptStep() {
  using E = SyntheticEvent;
  auto queue = [&](E::Kind k, float x = 0, float y = 0, int key = 0, const std::string& text = "") {
    E e;
    e.kind = k, e.x = x, e.y = y, e.key = key, e.text = text;
    synthetic_.push_back(e);
  };
  auto key = [&](int k) {
    queue(E::KeyDown, 0, 0, k);
    queue(E::KeyUp, 0, 0, k);
  };
  auto ctrlKey = [&](int k) {
    queue(E::KeyDown, 0, 0, GLFW_KEY_LEFT_CONTROL);
    key(k);
    queue(E::KeyUp, 0, 0, GLFW_KEY_LEFT_CONTROL);
  };
  auto type = [&](const std::string& text) {
    queue(E::Text, 0, 0, 0, text);
    queue(E::Wait);
  };
  auto click = [&](float x, float y) {
    queue(E::Move, x, y);
    queue(E::Wait);
    queue(E::Press);
    queue(E::Wait);
    queue(E::Release);
    queue(E::Wait);
  };
  auto clickItem = [&](const std::string& label) {
    const ImVec2 c = probe_.centre(label);
    if (c.x < 0) return false;
    click(c.x, c.y);
    return true;
  };
  auto check = [&](bool ok, const std::string& what) {
    std::printf("gui test: %s: %s\n", ok ? "ok" : "FAILED", what.c_str());
    std::fflush(stdout);
    if (!ok) ++scriptFailures_;
  };
  auto next = [&](int state) {
    scriptState_ = state;
    scriptFrames_ = 0;
  };
  auto finish = [&]() {
    std::printf("gui test: %s (%d failed checks)\n", scriptFailures_ ? "FAILED" : "passed", scriptFailures_);
    std::fflush(stdout);
    exitCode_ = scriptFailures_ ? 1 : 0;
    glfwSetWindowShouldClose(window_, GLFW_TRUE);
    options_.smokeTestOut.clear();
    scriptActive_ = false;
  };
  auto capture = [&](const std::string& name) {
    captureWindow_ = true;
    capturePath_ = options_.guiScriptDir + "/" + name;
  };
  const bool idle = syntheticNext_ >= synthetic_.size();
  const bool solved = mesh_ && !worker_->loading() && !solvePending_ && solution_;
  auto sceneReady = [&](Stage s) {
    const StageView want = wantedView();
    return scene_ && nav_.stage() == s && sameView(shownView_, want) && !sceneRequested_;
  };
  const double elapsed = glfwGetTime() - smokeStart_;
  if (elapsed > options_.smokeTimeoutSeconds) {
    check(false, "timed out in script state " + std::to_string(scriptState_));
    finish();
    return;
  }
  if (!idle) return;
  ++scriptFrames_;
  const std::string tiny = scriptState_ == 0 ? options_.guiScriptDir + "/tiny.obj" : scriptTyped_;
  if (scriptState_ == 0) scriptTyped_ = tiny; // typed as given (relative), stored absolute
  if (scriptState_ == 0) {
    options_.guiScriptDir = std::filesystem::absolute(options_.guiScriptDir).lexically_normal().string();
    scriptText_ = std::filesystem::absolute(tiny).lexically_normal().string();
  }
  const std::string& tinyAbs = scriptText_; // fixed before the script changes the working folder
  switch (scriptState_) {
  case 0: // open a mesh by typing its (relative) path into the Open dialog
    check(statusLine_.rfind("wrote ", 0) == 0, "the screenshot's status line: " + statusLine_);
    ctrlKey(GLFW_KEY_O);
    next(1);
    break;
  case 1:
    if (!ImGui::IsPopupOpen("Open mesh") || scriptFrames_ < 3) break;
    type(tiny);
    key(GLFW_KEY_ENTER);
    next(2);
    break;
  case 2:
    if (!solved || mesh_->source != tiny) break;
    check(statusLine_.empty(), "the status line is cleared when another mesh is loaded");
    check(!settings_.recentFiles.empty() && settings_.recentFiles.front() == tinyAbs,
          "the recent file is stored absolute: " + (settings_.recentFiles.empty() ? "" : settings_.recentFiles[0]));
    ctrlKey(GLFW_KEY_O);
    next(3);
    break;
  case 3: // the old text is selected: typing replaces it
    if (!ImGui::IsPopupOpen("Open mesh") || scriptFrames_ < 3) break;
    check(std::string(openPath_) == tiny, "the Open field shows the last path");
    check(request_.alphaMilli == toolDefaultAlphaMilli(request_.candidates.family),
          "the viewer solves at its family's alpha: " + std::to_string(request_.alphaMilli) + " thousandths");
    request_.alphaMilli = 1000; // gen:zigzag's 2^(N-1) equal-energy layouts are those of alpha 1 (README)
    type("gen:zigzag");
    key(GLFW_KEY_ENTER);
    next(4);
    break;
  case 4:
    if (!errorMessage_.empty()) {
      check(false, "typing into the Open field appended to the old path: " + errorMessage_);
      finish();
      return;
    }
    if (!solved || mesh_->source != "gen:zigzag") break;
    check(true, "typing into the Open field replaced the old path");
    check(nav_.numTies() == 4, "gen:zigzag has 4 equal-energy layouts: " + std::to_string(nav_.numTies()));
    key(GLFW_KEY_8);
    next(5);
    break;
  case 5: // ties: the up key, then the right arrow button
    if (!sceneReady(Stage::Ties)) break;
    key(GLFW_KEY_UP);
    next(6);
    break;
  case 6:
    if (!sceneReady(Stage::Ties) || nav_.tie() != 1) {
      if (scriptFrames_ > 200) check(false, "the up key moved to the second tie"), next(7);
      break;
    }
    check(scene_->caption.find("solution 2 of 4") != std::string::npos, "tie 2: " + scene_->caption);
    check(clickItem("##tnext"), "the next-tie arrow is drawn");
    next(7);
    break;
  case 7:
    if (!sceneReady(Stage::Ties) || nav_.tie() != 2) {
      if (scriptFrames_ > 200) check(false, "the arrow button moved to the third tie"), next(8);
      break;
    }
    check(scene_->caption.find("solution 3 of 4") != std::string::npos, "tie 3 by the arrow: " + scene_->caption);
    capture("gui_ties.png");
    next(8);
    break;
  case 8: { // fixings that leave no layout: every candidate of port 0 forced out (one undoable change)
    const LayoutPipeline& pl = *mesh_->pipeline;
    std::string text = "out";
    for (int id : pl.candidates().ofPort[0])
      text += " " + std::to_string(id);
    fixings_.loadText(text + "\n", int(pl.candidates().candidates.size()));
    scriptValue_ = pl.candidates().candidates[size_t(pl.candidates().ofPort[0][0])].port0;
    key(GLFW_KEY_7);
    next(9);
    break;
  }
  case 9:
    if (solvePending_ || !sceneReady(Stage::Layout) || !keptAfterInfeasible_) {
      if (scriptFrames_ > 400) check(false, "the infeasible fixing keeps the last layout"), next(11);
      break;
    }
    check(solveStatus_.find("leave no quad layout; undo them") != std::string::npos &&
              solveStatus_.find("forcing out the separatrix from port " + std::to_string(scriptValue_)) !=
                  std::string::npos,
          "the status says it in words: " + solveStatus_);
    check(solveStatus_.find("energy") == std::string::npos, "no energy in the status");
    check(scene_->caption.rfind("the last valid layout, greyed", 0) == 0, "layout kept greyed: " + scene_->caption);
    {
      bool red = false;
      for (const LineLayer& l : scene_->overlay.lines)
        for (uint32_t c : l.colors)
          red = red || c == packColor(glm::vec4(0.90f, 0.20f, 0.20f, 1));
      check(red, "the fixings are highlighted");
    }
    capture("gui_infeasible.png");
    ctrlKey(GLFW_KEY_Z);
    next(10);
    break;
  case 10:
    if (!fixings_.in().empty() || solvePending_ || !solution_) {
      if (scriptFrames_ > 400) check(false, "ctrl+Z undoes the fixing"), next(11);
      break;
    }
    check(!keptAfterInfeasible_ && !solution_->ties.empty(), "after the undo the layout is valid again");
    next(11);
    break;
  case 11: // picking: a click near a candidate picks it, a click 15 to 40 px away from every candidate picks nothing
    key(GLFW_KEY_5);
    next(12);
    break;
  case 12: {
    if (!sceneReady(Stage::Candidates)) break;
    const LayoutPipeline& pl = *mesh_->pipeline;
    const ScreenProjector proj = projector();
    int winW = 1, winH = 1, fbW = 1, fbH = 1;
    glfwGetWindowSize(window_, &winW, &winH);
    glfwGetFramebufferSize(window_, &fbW, &fbH);
    const float toWin = fbW > 0 ? float(winW) / float(fbW) : 1.0f, px = float(fbW) / float(std::max(winW, 1));
    std::vector<int> all;
    for (const Candidate& c : pl.candidates().candidates)
      all.push_back(c.id);
    int x0, x1, w, h;
    sceneArea(&x0, &x1, &w, &h);
    glm::vec2 near(-1), far(-1);
    for (float y = 0.2f * float(h); y < 0.8f * float(h) && (near.x < 0 || far.x < 0); y += 4 * px)
      for (float x = float(x0) + 0.2f * float(x1 - x0); x < float(x1) - 0.2f * float(x1 - x0); x += 4 * px) {
        const glm::vec2 p(x, y);
        if (near.x < 0 && pickCandidate(pl, all, proj, p, 2 * px, mesh_->display.get()) >= 0)
          near = p + glm::vec2(0, 2 * px);
        if (far.x < 0 && pickCandidate(pl, all, proj, p, 15 * px, mesh_->display.get()) < 0 &&
            pickCandidate(pl, all, proj, p, 40 * px, mesh_->display.get()) >= 0)
          far = p;
      }
    check(near.x >= 0 && far.x >= 0, "found points near and 15..40 px away from the candidates");
    if (near.x < 0 || far.x < 0) {
      next(15);
      break;
    }
    scriptValue_ = fixings_.revision();
    click(far.x * toWin, far.y * toWin);
    next(13);
    synthetic_.push_back(E()); // a frame for the click to land
    probe_.rects["script:near"] = ImVec4(near.x * toWin, near.y * toWin, near.x * toWin, near.y * toWin);
    break;
  }
  case 13:
    if (scriptFrames_ < 3) break;
    check(fixings_.revision() == scriptValue_, "a click 15..40 px away from every candidate picks nothing");
    clickItem("script:near");
    next(14);
    break;
  case 14:
    if (scriptFrames_ < 3) break;
    check(fixings_.revision() != scriptValue_ && fixings_.in().size() == 1, "a click 2 px from a candidate picks it");
    fixings_.clear();
    next(15);
    break;
  case 15: // the Screenshot window opens clear of the panels; Escape closes it
    key(GLFW_KEY_P);
    next(16);
    break;
  case 16: {
    if (!shot_.open || scriptFrames_ < 3) break;
    const ImVec4 r = probe_.rects["window:Screenshot"], left = probe_.rects["window:left"];
    const ImVec2 size = ImGui::GetIO().DisplaySize;
    check(r.z > r.x && r.x >= left.z && r.y >= 0 && r.z <= size.x && r.w <= size.y,
          "the Screenshot window is fully visible, clear of the left panel");
    key(GLFW_KEY_ESCAPE);
    next(17);
    break;
  }
  case 17: // the Error dialog: the path named once, Escape closes it
    if (scriptFrames_ < 3) break;
    check(!shot_.open, "Escape closes the Screenshot window");
    ctrlKey(GLFW_KEY_O);
    next(18);
    break;
  case 18:
    if (!ImGui::IsPopupOpen("Open mesh") || scriptFrames_ < 3) break;
    type("/nope.obj");
    key(GLFW_KEY_ENTER);
    next(19);
    break;
  case 19:
    if (errorMessage_.empty() || !ImGui::IsPopupOpen("Error")) {
      if (scriptFrames_ > 400) check(false, "opening /nope.obj shows an error"), next(20);
      break;
    }
    check(count(errorMessage_, "/nope.obj") == 1, "the error names the path once: " + errorMessage_);
    key(GLFW_KEY_ESCAPE);
    next(20);
    break;
  case 20:
    if (scriptFrames_ < 3) break;
    check(!ImGui::IsPopupOpen("Error") && errorMessage_.empty(), "Escape closes the Error dialog");
    check(mesh_ && mesh_->source == "gen:zigzag", "the previous mesh stays");
    ctrlKey(GLFW_KEY_O);
    next(21);
    break;
  case 21:
    if (!ImGui::IsPopupOpen("Open mesh") || scriptFrames_ < 3) break;
    key(GLFW_KEY_ESCAPE);
    next(22);
    break;
  case 22:
    if (scriptFrames_ < 3) break;
    check(!ImGui::IsPopupOpen("Open mesh"), "Escape closes the Open dialog");
    // From another folder: a relative recent entry would fail now.
    std::filesystem::current_path("/");
    ctrlKey(GLFW_KEY_O);
    next(23);
    break;
  case 23:
    if (!ImGui::IsPopupOpen("Open mesh") || scriptFrames_ < 3) break;
    check(clickItem("recent:0"), "the recent files are listed");
    next(24);
    break;
  case 24:
    if (!errorMessage_.empty()) {
      check(false, "the recent file failed to open: " + errorMessage_);
      errorMessage_.clear();
      next(25);
      break;
    }
    if (!solved || mesh_->source != tinyAbs) {
      if (scriptFrames_ > 400) check(false, "a click on a recent file opens it"), next(25);
      break;
    }
    check(true, "a click on a recent file opens it, from another folder too");
    next(25);
    break;
  case 25: // the picked port: a marker in its own colour; Look at the port centres it
    nav_.setStage(Stage::Sta);
    nav_.setPort(0);
    next(26);
    break;
  case 26: {
    if (!sceneReady(Stage::Sta)) break;
    bool marker = false;
    for (const LineLayer& l : scene_->overlay.lines)
      for (uint32_t c : l.colors)
        marker = marker || c == packColor(pickedPortColor());
    check(marker, "the picked port has its marker");
    check(clickItem("Look at the port"), "the Look at the port button is drawn");
    next(27);
    break;
  }
  case 27: {
    if (scriptFrames_ < 4) break;
    const LayoutPipeline& pl = *mesh_->pipeline;
    const auto p = pl.mesh().point(Mesh::VertexHandle(pl.topology().from(pl.topology().ports[0])));
    glm::vec2 s;
    int x0, x1, w, h;
    sceneArea(&x0, &x1, &w, &h);
    const bool on = projector().project(glm::vec3(float(p[0]), float(p[1]), float(p[2])), &s);
    check(on && std::abs(s.x - 0.5f * float(x0 + x1)) < 3 && std::abs(s.y - 0.5f * float(h)) < 3,
          "Look at the port puts the port in the middle of the 3D area");
    capture("gui_port.png");
    next(28);
    break;
  }
  case 28: { // stage counts never run into their titles
    int checked = 0, bad = 0;
    for (int st = 0; st < kStageCount; ++st) {
      auto label = probe_.rects.find(std::string("stage:") + stageName(Stage(st)));
      auto cnt = probe_.rects.find(std::string("count:") + stageName(Stage(st)));
      if (label == probe_.rects.end() || cnt == probe_.rects.end()) continue;
      char text[160];
      std::snprintf(text, sizeof text, "%d  %s", st + 1, stageTitle(Stage(st)));
      const float end = label->second.x + ImGui::CalcTextSize(text).x;
      ++checked;
      if (!(cnt->second.x >= end + 0.5f * ImGui::GetFontSize() || cnt->second.y >= label->second.w - 1)) ++bad;
    }
    check(checked >= 6 && bad == 0, "stage counts keep a gap after their titles (" + std::to_string(checked) +
                                        " rows, " + std::to_string(bad) + " crowded)");
    scriptValue_ = int(mesh_->pipeline->candidates().candidates.size());
    check(mesh_->pipeline->family() == CandidateFamily::Zigzag, "the zig-zag family by default");
    check(clickItem("zig-zag separatrices"), "the zig-zag separatrices box is drawn");
    next(29);
    break;
  }
  case 29: { // unticking the zig-zag box reloads the mesh with the extended family; a saved layout file records it
    if (!solved || mesh_->pipeline->family() != CandidateFamily::Extended) {
      if (scriptFrames_ > 600) check(false, "the zig-zag separatrices box reloads the mesh"), finish();
      break;
    }
    const CandidateSet& cs = mesh_->pipeline->candidates();
    check(int(cs.candidates.size()) <= scriptValue_ && cs.stats.zigzag == 0,
          "the extended family drops the zig-zag separatrices (" + std::to_string(scriptValue_) + " -> " +
              std::to_string(cs.candidates.size()) + ")");
    const std::string path = options_.guiScriptDir + "/extended.qlayout";
    saveLayoutFile(path);
    std::string text;
    try {
      text = readWholeFile(path);
    } catch (const std::exception&) {
    }
    check(text.find("candidates extended\n") != std::string::npos, "the layout file records the family");
    scriptValue_ = int(cs.candidates.size());
    check(clickItem("immersed STAs"), "the immersed STAs box is drawn");
    next(30);
    break;
  }
  case 30: { // unticking the immersed box reloads the mesh with the paper's candidates, which the extended ones keep
    if (!solved || mesh_->pipeline->family() != CandidateFamily::Paper) {
      if (scriptFrames_ > 600) check(false, "the immersed STAs box reloads the mesh"), finish();
      break;
    }
    const CandidateSet& cs = mesh_->pipeline->candidates();
    check(int(cs.candidates.size()) <= scriptValue_ && cs.stats.immersed == 0,
          "the paper's family drops the immersed STAs (" + std::to_string(scriptValue_) + " -> " +
              std::to_string(cs.candidates.size()) + ")");
    check(solution_ && solution_->best() && solution_->best()->valid, "the paper family's layout is valid");
    finish();
    break;
  }
  }
}

} // namespace ql
