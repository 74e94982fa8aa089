// The viewer's ImGui panels: fixed left (files, stages, solver) and right (display, info, fixings, camera)
// panes placed every frame (no docking in 1.86), plus the dialogs and the key help.
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <thread>

#include "algo/core/decimal.h"
#include "app/scene/render_headless.h"
#include "app/scene/render_palette.h"
#include "app/viewer/viewer_app.h"
#include "app/viewer/viewer_widgets.h"

namespace ql {
namespace {

void copyTo(char* dst, size_t size, const std::string& s) {
  std::snprintf(dst, size, "%s", s.c_str());
}

void sectionTitle(const char* text) {
  ImGui::Spacing();
  ImGui::TextDisabled("%s", text);
  ImGui::Separator();
}

} // namespace

void ViewerApp::drawPanels() {
  drawLeftPanel();
  drawRightPanel();
  drawDialogs();
  if (settings_.showHelp) drawHelp();
}

void ViewerApp::drawLeftPanel() {
  if (!settings_.showLeftPanel) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float w = settings_.leftPanelWidth * uiScale_;
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(std::min(w, 0.35f * io.DisplaySize.x), io.DisplaySize.y));
  ImGui::Begin("##left", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  probe_.rects["window:left"] = ImVec4(0, 0, ImGui::GetWindowSize().x, ImGui::GetWindowSize().y);
  ImGui::Text("quadlayout");
  ImGui::SameLine();
  ImGui::TextDisabled("%s", mesh_ ? (mesh_->source == "default" ? "default mesh" : mesh_->name.c_str()) : "");

  sectionTitle("File");
  if (ImGui::Button("Open...")) openPrompt_ = true;
  ImGui::SameLine();
  if (ImGui::Button("Screenshot...")) shot_.open = true;
  ImGui::SameLine();
  if (ImGui::Button("Help")) settings_.showHelp = !settings_.showHelp;
  if (ImGui::CollapsingHeader("Layout files")) {
    ImGui::InputText("file##layout", layoutPath_, sizeof layoutPath_);
    if (ImGui::Button("Save layout")) saveLayoutFile(layoutPath_);
    ImGui::SameLine();
    if (ImGui::Button("Load layout")) loadLayoutFile(layoutPath_);
    ImGui::InputText("folder##export", exportDir_, sizeof exportDir_);
    if (ImGui::Button("Export layout files")) exportLayout(exportDir_);
  }
  if (worker_->loading()) ImGui::TextColored(ImVec4(0.1f, 0.4f, 0.8f, 1), "loading %s ...", pendingSource_.c_str());

  sectionTitle("Stages");
  NavigatorInfo info;
  info.haveSolution = solution_ != nullptr;
  if (solution_) {
    char buf[160];
    const int k = nav_.step();
    if (k >= 0 && k < int(solution_->solver.steps.size())) {
      const SolverStep& st = solution_->solver.steps[size_t(k)];
      std::snprintf(buf, sizeof buf, "%s %s, %s%s", st.fromSearch ? "incumbent" : "bound", milliTextFixed(st.bound).c_str(),
                    st.valid ? "valid" : "invalid",
                    st.fractional              ? " (fractional, pooled cut)"
                    : st.fromPool              ? " (pooled cut)"
                    : st.fromNeighbourhood     ? " (neighbourhood search)"
                    : st.fromSearch            ? " (cycle-exchange search)"
                                               : "");
      info.stepText = buf;
    }
    if (nav_.tie() < int(solution_->ties.size())) {
      std::snprintf(buf, sizeof buf, "energy %s, %d patches", milliTextFixed(solution_->solver.energy).c_str(),
                    int(solution_->ties[size_t(nav_.tie())].patches.size()));
      info.tieText = buf;
    }
  }
  if (mesh_) {
    const LayoutPipeline& pl = *mesh_->pipeline;
    const StageTimings& t = pl.timings();
    char buf[64];
    std::snprintf(buf, sizeof buf, "%d irr.", int(pl.topology().irregularVertices.size()));
    info.counts[0] = buf;
    std::snprintf(buf, sizeof buf, "%d", int(pl.topology().ports.size()));
    info.counts[1] = buf;
    std::snprintf(buf, sizeof buf, "N1 %d, %.0f ms", pl.initial().numPatches, t.initial);
    info.counts[2] = buf;
    std::snprintf(buf, sizeof buf, "%.0f ms", t.sta);
    info.counts[3] = buf;
    std::snprintf(buf, sizeof buf, "%d", int(pl.candidates().candidates.size()));
    info.counts[4] = buf;
    std::snprintf(buf, sizeof buf, "%d", mesh_->motorcyclePatches);
    info.counts[8] = buf;
    if (solution_) {
      std::snprintf(buf, sizeof buf, "%d, %.0f ms", int(solution_->solver.steps.size()), solution_->solveMs);
      info.counts[5] = buf;
      if (solution_->best()) {
        std::snprintf(buf, sizeof buf, "N2 %d", int(solution_->best()->patches.size()));
        info.counts[6] = buf;
      }
      std::snprintf(buf, sizeof buf, "%d", int(solution_->ties.size()));
      info.counts[7] = buf;
    }
  }
  stageNavigatorWidget(nav_, info, &probe_);
  if (mesh_ && nav_.stage() == Stage::Sta && nav_.port() < int(mesh_->pipeline->candidates().ofPort.size())) {
    // The port's STAs: pick one to show it alone (paper Fig. 1 c1-c4), or all of them.
    const auto& cands = mesh_->pipeline->candidates().candidates;
    const bool look = ImGui::Button("Look at the port");
    probe_.record("Look at the port");
    if (look) {
      int x0, x1, fbW, fbH;
      sceneArea(&x0, &x1, &fbW, &fbH);
      camera_ = lookAtPortCamera(*mesh_->pipeline, *mesh_->display, nav_.port(), camera_.upAxis,
                                 float(std::max(x1 - x0, 1)) / float(std::max(fbH, 1)), camera_.orthographic);
    }
    if (ImGui::BeginListBox("##stas", ImVec2(-1, 7.5f * ImGui::GetTextLineHeightWithSpacing()))) {
      if (ImGui::Selectable("all STAs of the port", nav_.view().candidate < 0)) nav_.setCandidate(-1);
      for (int id : mesh_->pipeline->candidates().ofPort[size_t(nav_.port())]) {
        const Candidate& c = cands[size_t(id)];
        char label[128];
        const int other = c.port0 == nav_.port() ? c.port1 : c.port0;
        const std::string target = other < 0 ? std::string("boundary") : "port " + std::to_string(other);
        std::snprintf(label, sizeof label, "#%d %s %dx%d -> %s, En %s", id,
                      c.side == StaSide::Left    ? "left "
                      : c.side == StaSide::Right ? "right"
                                                 : "init ",
                      c.X, c.Y, target.c_str(), milliTextFixed(candidateEnergy(c, request_.alphaMilli)).c_str());
        if (ImGui::Selectable(label, nav_.view().candidate == id)) nav_.setCandidate(id);
      }
      ImGui::EndListBox();
    }
  }

  sectionTitle("Solver");
  // alpha is kept in thousandths; the slider alone sees it as a float.
  float alpha = float(request_.alphaMilli) / 1000.0f;
  if (ImGui::SliderFloat("alpha", &alpha, 1.0f, 10.0f, "%.3f")) {
    const int64_t milli = std::max<int64_t>(1000, int64_t(std::lround(double(alpha) * 1000.0)));
    if (milli != request_.alphaMilli) {
      request_.alphaMilli = milli;
      requestSolve(); // live: cancels the running solve and restarts with the new alpha
    }
  }
  bool measured = request_.candidates.length == LengthMode::Geometric;
  if (ImGui::Checkbox("measured lengths", &measured)) {
    request_.candidates.length = measured ? LengthMode::Geometric : LengthMode::Edges;
    if (mesh_) openMesh(mesh_->source); // the candidates are measured again: the mesh is reloaded
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("L_ext and L_wid measured on the surface (--length geometric) instead of counted in edges");
  bool extended = request_.candidates.family != CandidateFamily::Paper;
  if (ImGui::Checkbox("immersed STAs", &extended)) {
    request_.candidates.family = extended ? CandidateFamily::Extended : CandidateFamily::Paper;
    if (mesh_) openMesh(mesh_->source); // other candidates: the mesh is reloaded
  }
  probe_.record("immersed STAs");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("also the STAs of rectangles that overlap themselves (--candidates extended); reloads the "
                      "mesh, so the fixings are cleared");
  bool zigzag = request_.candidates.family == CandidateFamily::Zigzag;
  if (ImGui::Checkbox("zig-zag separatrices", &zigzag)) {
    request_.candidates.family = zigzag ? CandidateFamily::Zigzag : CandidateFamily::Extended;
    if (mesh_) openMesh(mesh_->source);
  }
  probe_.record("zig-zag separatrices");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("also separatrices that shift sideways any number of times, with the immersed STAs "
                      "(--candidates zigzag); reloads the mesh, so the fixings are cleared");
  // Threads of the next solves (--threads); the layout does not depend on them, so a change starts no solve.
  const int maxThreads = 4 * int(std::max(1u, std::thread::hardware_concurrency()));
  ImGui::SetNextItemWidth(8 * ImGui::GetFontSize());
  if (ImGui::InputInt("threads", &solverThreads_)) solverThreads_ = std::clamp(solverThreads_, 1, maxThreads);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("threads of the branch-and-bound from the next solve on, and of the zig-zag search and the "
                      "overlap pairs from the next load on (--threads); the layout is the same");
  if (solvePending_) {
    const SolveProgress& p = worker_->progress();
    const int64_t inc = p.incumbent.load(), bound = p.bound.load();
    float frac = inc > 0 ? std::clamp(float(bound) / float(inc), 0.0f, 1.0f) : 0.0f;
    char overlay[96];
    std::snprintf(overlay, sizeof overlay, "%lld nodes", (long long)p.nodes.load());
    ImGui::ProgressBar(frac, ImVec2(-1, 0), overlay);
    ImGui::Text("bound %s / incumbent %s", milliTextFixed(bound).c_str(), milliTextFixed(inc).c_str());
    if (ImGui::Button("Cancel")) worker_->cancelSolve();
  } else if (mesh_ && ImGui::Button("Solve again")) {
    requestSolve();
  }
  if (keptAfterInfeasible_) ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(0.75f, 0.2f, 0.1f, 1));
  phraseWrappedText(solveStatus_);
  if (keptAfterInfeasible_) ImGui::PopStyleColor();
  if (mesh_) {
    const StageTimings& t = mesh_->pipeline->timings();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    ImGui::TextWrapped("load %.0f ms, pipeline %.0f ms (topology %.1f, initial %.1f, STAs %.1f, overlaps %.1f)",
                       mesh_->loadMs, mesh_->pipelineMs, t.topology, t.initial, t.sta, t.overlaps);
    if (solution_) ImGui::TextWrapped("solve %.0f ms, arrangements %.0f ms", solution_->solveMs, solution_->validateMs);
    ImGui::TextWrapped("scene %.1f ms", lastSceneMs_);
    ImGui::PopStyleColor();
  }
  if (!statusLine_.empty()) ImGui::TextWrapped("%s", statusLine_.c_str());
  ImGui::End();
}

void ViewerApp::drawRightPanel() {
  if (!settings_.showRightPanel) return;
  const ImGuiIO& io = ImGui::GetIO();
  const float w = std::min(settings_.rightPanelWidth * uiScale_, 0.35f * io.DisplaySize.x);
  ImGui::SetNextWindowPos(ImVec2(io.DisplaySize.x - w, 0));
  ImGui::SetNextWindowSize(ImVec2(w, io.DisplaySize.y));
  ImGui::Begin("##right", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings);
  sectionTitle("Shown");
  if (scene_) phraseWrappedText(std::string(stageTitle(shownView_.stage)) + ": " + scene_->caption);
  if (sceneRequested_) ImGui::TextDisabled("building the scene...");
  if (!nav_.ready())
    ImGui::TextDisabled(solvePending_ ? "this stage needs the solution: solving..."
                                      : "no layout to show (see the solver status)");
  if (!sceneError_.empty()) ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "%s", sceneError_.c_str());

  if (mesh_) {
    sectionTitle("Mesh");
    const QuadTopology& t = mesh_->pipeline->topology();
    ImGui::Text("%d faces, %d vertices, genus %d", t.numFaces, t.numVertices, t.genus);
    if (t.components > 1)
      ImGui::TextWrapped("%d components, laid out one by one (the others held while one is searched)",
                         t.components);
    if (t.boundaryLoops > 0)
      ImGui::TextWrapped("open mesh: boundary loops %d, candidates to the boundary %d", t.boundaryLoops,
                         mesh_->pipeline->candidates().stats.toBoundary);
    ImGui::Text("%d irregular vertices, %d ports", int(t.irregularVertices.size()), int(t.ports.size()));
    ImGui::Text("N1 = %d, %d candidates", mesh_->pipeline->initial().numPatches,
                int(mesh_->pipeline->candidates().candidates.size()));
    const CandidateFamily family = mesh_->pipeline->family();
    if (family != CandidateFamily::Paper)
      ImGui::Text("%d of them from immersed rectangles", mesh_->pipeline->candidates().stats.immersed);
    if (family == CandidateFamily::Zigzag)
      ImGui::Text("%d zig-zag separatrices", mesh_->pipeline->candidates().stats.zigzag);
    if (solution_ && solution_->best()) {
      ImGui::Text("N2 = %d", int(solution_->best()->patches.size()));
      if (family != CandidateFamily::Paper)
        ImGui::Text("%d of its separatrices from immersed rectangles",
                    countImmersed(mesh_->pipeline->candidates(), solution_->solver.best));
      if (family == CandidateFamily::Zigzag)
        ImGui::Text("%d of its separatrices zig-zag", countZigzag(mesh_->pipeline->candidates(), solution_->solver.best));
    }
    ImGui::Text("valence:");
    for (int v : {2, 3, 5, 6, 7}) {
      glm::vec4 c = valenceColor(v);
      ImGui::SameLine();
      ImGui::ColorButton(("##val" + std::to_string(v)).c_str(), ImVec4(c.r, c.g, c.b, 1), ImGuiColorEditFlags_NoTooltip,
                         ImVec2(ImGui::GetFontSize(), ImGui::GetFontSize()));
      ImGui::SameLine();
      ImGui::Text(v == 7 ? "7+" : "%d", v);
    }
  }

  sectionTitle("Display");
  ImGui::Checkbox("wireframe (W)", &style_.wireframe);
  bool flat = style_.shading == Shading::Flat;
  if (ImGui::Checkbox("flat shading (S)", &flat)) style_.shading = flat ? Shading::Flat : Shading::Smooth;
  ImGui::Checkbox("orthographic (O)", &camera_.orthographic);
  float bg[3] = {style_.background.r, style_.background.g, style_.background.b};
  if (ImGui::ColorEdit3("background", bg, ImGuiColorEditFlags_NoInputs))
    style_.background = glm::vec4(bg[0], bg[1], bg[2], 1);
  float scale = uiScale_;
  if (ImGui::SliderFloat("UI scale", &scale, 0.75f, 3.0f, "%.2f")) {
  }
  if (ImGui::IsItemDeactivatedAfterEdit()) {
    pendingUiScale_ = scale;
    settings_.uiScale = scale;
  }

  sectionTitle("Camera");
  if (ImGui::Button("Reset (R)")) fitView(true);
  ImGui::SameLine();
  if (ImGui::Button("Fit (F)")) fitView(false);
  int up = camera_.upAxis;
  if (ImGui::Combo("up axis", &up, "x\0y\0z\0")) camera_.upAxis = up;
  ImGui::InputText("view file", shot_.cameraPath, sizeof shot_.cameraPath);
  if (ImGui::Button("Save view")) {
    try {
      saveCamera(shot_.cameraPath, camera_);
      statusLine_ = std::string("saved the view to ") + shot_.cameraPath;
    } catch (const std::exception& e) {
      showError(e.what());
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("Load view")) {
    try {
      camera_ = loadCamera(shot_.cameraPath, camera_);
    } catch (const std::exception& e) {
      showError(e.what());
    }
  }

  sectionTitle("Fixings (click a separatrix / candidate)");
  fixingsWidget(fixings_, [this](int id) {
    if (!mesh_ || id >= int(mesh_->pipeline->candidates().candidates.size())) return std::string();
    const Candidate& c = mesh_->pipeline->candidates().candidates[size_t(id)];
    const std::string ends = c.endsOnBoundary() ? "port " + std::to_string(c.port0) + " to the boundary"
                                                : "ports " + std::to_string(c.port0) + "-" + std::to_string(c.port1);
    return ends + ", " + std::to_string(c.X) + "x" + std::to_string(c.Y);
  });
  ImGui::End();
}

void ViewerApp::drawDialogs() {
  if (openPrompt_) {
    ImGui::OpenPopup("Open mesh");
    openPrompt_ = false;
  }
  ImGui::SetNextWindowSize(ImVec2(520 * uiScale_, 0), ImGuiCond_Appearing);
  if (ImGui::BeginPopupModal("Open mesh", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("A quad mesh (OBJ, OFF, PLY, OM), a .qlayout file, or 'default':");
    if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
    // The old path is selected when the field gets the focus, so typing replaces it.
    bool go = ImGui::InputText("##path", openPath_, sizeof openPath_,
                               ImGuiInputTextFlags_EnterReturnsTrue | ImGuiInputTextFlags_AutoSelectAll);
    if (ImGui::Button("Open") || go) {
      std::string p = openPath_;
      if (p.size() > 8 && p.substr(p.size() - 8) == ".qlayout")
        loadLayoutFile(p);
      else if (!p.empty())
        openMesh(p);
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (zenityAvailable_ && ImGui::Button("Browse...")) {
      startZenity();
      ImGui::CloseCurrentPopup();
    }
    ImGui::SameLine();
    if (ImGui::Button("Cancel") || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) ImGui::CloseCurrentPopup();
    if (!settings_.recentFiles.empty()) {
      ImGui::Separator();
      ImGui::TextDisabled("recent files (click to open)");
      std::string chosen;
      for (size_t i = 0; i < settings_.recentFiles.size(); ++i) {
        const std::string& f = settings_.recentFiles[i];
        if (ImGui::Selectable(f.c_str())) chosen = f;
        probe_.record("recent:" + std::to_string(i));
      }
      if (!chosen.empty()) {
        copyTo(openPath_, sizeof openPath_, chosen);
        if (chosen.size() > 8 && chosen.substr(chosen.size() - 8) == ".qlayout")
          loadLayoutFile(chosen);
        else
          openMesh(chosen);
        ImGui::CloseCurrentPopup();
      }
    }
    ImGui::EndPopup();
  }

  if (openErrorPopup_) {
    ImGui::OpenPopup("Error");
    openErrorPopup_ = false;
  }
  if (ImGui::BeginPopupModal("Error", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::PushTextWrapPos(520 * uiScale_);
    ImGui::TextUnformatted(errorMessage_.c_str());
    ImGui::PopTextWrapPos();
    if (mesh_) ImGui::TextDisabled("(the previous mesh stays open)");
    if (ImGui::Button("OK") || ImGui::IsKeyPressed(GLFW_KEY_ENTER) || ImGui::IsKeyPressed(GLFW_KEY_ESCAPE)) {
      errorMessage_.clear();
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }

  if (shot_.open) {
    // Opens in the middle of the 3D area, clear of both panels.
    int x0, x1, fbW, fbH;
    sceneArea(&x0, &x1, &fbW, &fbH);
    const float toUi = fbW > 0 ? ImGui::GetIO().DisplaySize.x / float(fbW) : 1.0f;
    ImGui::SetNextWindowPos(ImVec2(0.5f * float(x0 + x1) * toUi, 0.5f * ImGui::GetIO().DisplaySize.y),
                            ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    ImGui::SetNextWindowSize(ImVec2(420 * uiScale_, 0), ImGuiCond_Appearing);
    if (ImGui::Begin("Screenshot", &shot_.open, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::InputInt("width", &shot_.width);
      ImGui::InputInt("height", &shot_.height);
      shot_.width = std::clamp(shot_.width, 1, kMaxScreenshotSide);
      shot_.height = std::clamp(shot_.height, 1, kMaxScreenshotSide);
      if (ImGui::Button("window size")) {
        int x0, x1, fbW, fbH;
        sceneArea(&x0, &x1, &fbW, &fbH);
        shot_.width = x1 - x0;
        shot_.height = fbH;
      }
      ImGui::SameLine();
      if (ImGui::Button("1920x1080")) shot_.width = 1920, shot_.height = 1080;
      ImGui::SameLine();
      if (ImGui::Button("4K")) shot_.width = 3840, shot_.height = 2160;
      ImGui::SliderInt("supersampling", &shot_.supersample, 1, 4);
      ImGui::Checkbox("transparent background", &shot_.transparent);
      ImGui::InputText("file", shot_.path, sizeof shot_.path);
      if (ImGui::Button("Save PNG")) {
        ScreenshotOptions o;
        o.width = shot_.width;
        o.height = shot_.height;
        o.supersample = shot_.supersample;
        o.transparentBackground = shot_.transparent;
        std::string error;
        if (!saveScreenshot(o, shot_.path, &error)) showError("screenshot: " + error);
      }
      ImGui::TextDisabled("the camera is saved next to it (.view.json)");
      const ImVec2 at = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
      probe_.rects["window:Screenshot"] = ImVec4(at.x, at.y, at.x + size.x, at.y + size.y);
    }
    ImGui::End();
  }
}

void ViewerApp::drawHelp() {
  ImGui::SetNextWindowSize(ImVec2(380 * uiScale_, 0), ImGuiCond_Appearing);
  ImGui::SetNextWindowPos(ImVec2(ImGui::GetIO().DisplaySize.x * 0.5f, ImGui::GetIO().DisplaySize.y * 0.5f),
                          ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::Begin("Keys and mouse", &settings_.showHelp, ImGuiWindowFlags_AlwaysAutoResize)) {
    static const char* rows[][2] = {{"left drag", "orbit"},
                                    {"right / middle drag, shift+drag", "pan"},
                                    {"wheel", "zoom"},
                                    {"double click", "orbit around that point"},
                                    {"click a port", "its STAs (stage 4)"},
                                    {"click a candidate", "force it in / release"},
                                    {"click a layout separatrix", "forbid it / release"},
                                    {"left / right, page up / down", "previous / next stage"},
                                    {"up / down", "port, step or tie within the stage"},
                                    {"1 .. 9", "jump to a stage"},
                                    {"R, F", "reset view, fit"},
                                    {"W, S, O", "wireframe, flat/smooth, orthographic"},
                                    {"P", "screenshot"},
                                    {"ctrl+O", "open a mesh (or drop a file)"},
                                    {"ctrl+Z, ctrl+Y", "undo, redo fixings"},
                                    {"ctrl+S", "save the layout file"},
                                    {"tab", "hide / show the panels"},
                                    {"escape", "close dialogs, cancel the solve"},
                                    {"H, F1", "this help"}};
    if (ImGui::BeginTable("keys", 2)) {
      for (const auto& r : rows) {
        ImGui::TableNextRow();
        ImGui::TableNextColumn();
        ImGui::TextUnformatted(r[0]);
        ImGui::TableNextColumn();
        ImGui::TextDisabled("%s", r[1]);
      }
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

} // namespace ql
