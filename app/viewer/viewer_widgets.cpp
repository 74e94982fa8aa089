#include "app/viewer/viewer_widgets.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

namespace ql {

ImVec2 WidgetProbe::centre(const std::string& label) const {
  auto it = rects.find(label);
  if (it == rects.end()) return ImVec2(-1, -1);
  return ImVec2(0.5f * (it->second.x + it->second.z), 0.5f * (it->second.y + it->second.w));
}

void WidgetProbe::record(const std::string& label) {
  ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  rects[label] = ImVec4(a.x, a.y, b.x, b.y);
}

namespace {

bool button(const char* label, WidgetProbe* probe) {
  bool pressed = ImGui::Button(label);
  if (probe) probe->record(label);
  return pressed;
}

bool arrow(const char* id, ImGuiDir dir, WidgetProbe* probe) {
  bool pressed = ImGui::ArrowButton(id, dir);
  if (probe) probe->record(id);
  return pressed;
}

} // namespace

void phraseWrappedText(const std::string& text) {
  // Phrases: the text cut after each ", " (the separator stays with its phrase).
  std::vector<std::string> phrases;
  for (size_t start = 0; start < text.size();) {
    size_t comma = text.find(", ", start);
    size_t end = comma == std::string::npos ? text.size() : comma + 2;
    phrases.push_back(text.substr(start, end - start));
    start = end;
  }
  const float right = ImGui::GetContentRegionMax().x;
  bool first = true;
  for (const std::string& p : phrases) {
    const float w = ImGui::CalcTextSize(p.c_str()).x;
    if (!first) {
      ImGui::SameLine(0, 0);
      if (ImGui::GetCursorPosX() + w > right) ImGui::NewLine();
    }
    if (ImGui::GetCursorPosX() + w > right) {
      ImGui::TextWrapped("%s", p.c_str()); // a phrase wider than the line (rare)
    } else {
      ImGui::TextUnformatted(p.c_str());
    }
    first = false;
  }
}

bool stageNavigatorWidget(StageNavigator& nav, const NavigatorInfo& info, WidgetProbe* probe) {
  const StageView before = nav.view();
  for (int s = 0; s < kStageCount; ++s) {
    const Stage st = Stage(s);
    char label[160];
    std::snprintf(label, sizeof label, "%d  %s", s + 1, stageTitle(st));
    const bool available = !stageNeedsSolution(st) || info.haveSolution;
    if (!available) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
    const float labelStart = ImGui::GetCursorPosX();
    if (ImGui::Selectable(label, nav.stage() == st)) nav.setStage(st);
    if (probe) probe->record(std::string("stage:") + stageName(st));
    if (!available) ImGui::PopStyleColor();
    if (!info.counts[s].empty()) {
      // Right-aligned after the title with at least a gap of one em; on a line of its own when both do not fit.
      const float w = ImGui::CalcTextSize(info.counts[s].c_str()).x;
      const float labelEnd = labelStart + ImGui::CalcTextSize(label).x + ImGui::GetFontSize();
      const float right = ImGui::GetContentRegionMax().x - w;
      if (labelEnd <= right) {
        ImGui::SameLine(right);
      } else {
        ImGui::SetCursorPosX(std::max(right, labelStart + 2 * ImGui::GetFontSize()));
      }
      ImGui::TextDisabled("%s", info.counts[s].c_str());
      if (probe) probe->record(std::string("count:") + stageName(st));
    }
  }
  if (button("< Previous", probe)) nav.previousStage();
  ImGui::SameLine();
  if (button("Next >", probe)) nav.nextStage();

  if (nav.stage() == Stage::Sta && nav.numPorts() > 0) {
    if (arrow("##pprev", ImGuiDir_Left, probe)) nav.moveWithin(-1);
    ImGui::SameLine();
    if (arrow("##pnext", ImGuiDir_Right, probe)) nav.moveWithin(+1);
    ImGui::SameLine();
    int p = nav.port();
    if (ImGui::SliderInt("port", &p, 0, nav.numPorts() - 1)) nav.setPort(p);
    ImGui::TextDisabled("click near a port to pick it");
  }
  if (nav.stage() == Stage::Steps) {
    if (nav.numSteps() > 0) {
      if (arrow("##sprev", ImGuiDir_Left, probe)) nav.moveWithin(-1);
      ImGui::SameLine();
      if (arrow("##snext", ImGuiDir_Right, probe)) nav.moveWithin(+1);
      ImGui::SameLine();
      int k = nav.step();
      if (ImGui::SliderInt("step", &k, 0, nav.numSteps() - 1)) nav.setStep(k);
      if (!info.stepText.empty()) ImGui::TextWrapped("%s", info.stepText.c_str());
    } else {
      ImGui::TextDisabled(info.haveSolution ? "no recorded steps" : "waiting for the solver");
    }
  }
  if (nav.stage() == Stage::Ties) {
    if (nav.numTies() > 0) {
      if (arrow("##tprev", ImGuiDir_Left, probe)) nav.moveWithin(-1);
      ImGui::SameLine();
      if (arrow("##tnext", ImGuiDir_Right, probe)) nav.moveWithin(+1);
      ImGui::SameLine();
      ImGui::Text("solution %d of %d", nav.tie() + 1, nav.numTies());
      if (!info.tieText.empty()) ImGui::TextWrapped("%s", info.tieText.c_str());
    } else {
      ImGui::TextDisabled("waiting for the solver");
    }
  }
  const StageView& after = nav.view();
  return after.stage != before.stage || after.port != before.port || after.step != before.step ||
         after.tie != before.tie;
}

bool navigatorKeys(StageNavigator& nav) {
  const StageView before = nav.view();
  const ImGuiIO& io = ImGui::GetIO();
  if (io.KeyCtrl || io.KeyAlt || io.KeySuper) return false;
  if (ImGui::IsKeyPressed(GLFW_KEY_RIGHT) || ImGui::IsKeyPressed(GLFW_KEY_PAGE_DOWN)) nav.nextStage();
  if (ImGui::IsKeyPressed(GLFW_KEY_LEFT) || ImGui::IsKeyPressed(GLFW_KEY_PAGE_UP)) nav.previousStage();
  if (ImGui::IsKeyPressed(GLFW_KEY_UP) || ImGui::IsKeyPressed(GLFW_KEY_PERIOD)) nav.moveWithin(+1);
  if (ImGui::IsKeyPressed(GLFW_KEY_DOWN) || ImGui::IsKeyPressed(GLFW_KEY_COMMA)) nav.moveWithin(-1);
  for (int s = 0; s < kStageCount; ++s)
    if (ImGui::IsKeyPressed(GLFW_KEY_1 + s, false)) nav.setStage(Stage(s));
  const StageView& after = nav.view();
  return after.stage != before.stage || after.port != before.port || after.step != before.step ||
         after.tie != before.tie;
}

bool fixingsWidget(FixingsModel& fixings, const std::function<std::string(int)>& describe, WidgetProbe* probe) {
  const int before = fixings.revision();
  if (button("Undo", probe) && fixings.canUndo()) fixings.undo();
  ImGui::SameLine();
  if (button("Redo", probe) && fixings.canRedo()) fixings.redo();
  ImGui::SameLine();
  if (button("Clear", probe)) fixings.clear();
  if (fixings.in().empty() && fixings.out().empty()) ImGui::TextDisabled("no fixings");
  int removeId = -1;
  for (int pass = 0; pass < 2; ++pass)
    for (int id : pass == 0 ? fixings.in() : fixings.out()) {
      ImGui::PushID(id * 2 + pass);
      if (ImGui::SmallButton("x")) removeId = id;
      if (probe) probe->record(std::string(pass == 0 ? "remove in " : "remove out ") + std::to_string(id));
      ImGui::SameLine();
      ImGui::TextColored(pass == 0 ? ImVec4(0.1f, 0.55f, 0.2f, 1) : ImVec4(0.8f, 0.15f, 0.15f, 1), "%s %d",
                         pass == 0 ? "in " : "out", id);
      if (describe) {
        ImGui::SameLine();
        ImGui::TextDisabled("%s", describe(id).c_str());
      }
      ImGui::PopID();
    }
  if (removeId >= 0) fixings.remove(removeId);
  return fixings.revision() != before;
}

bool fixingsKeys(FixingsModel& fixings) {
  const ImGuiIO& io = ImGui::GetIO();
  if (!io.KeyCtrl) return false;
  const int before = fixings.revision();
  if (ImGui::IsKeyPressed(GLFW_KEY_Z)) {
    if (io.KeyShift)
      fixings.redo();
    else
      fixings.undo();
  }
  if (ImGui::IsKeyPressed(GLFW_KEY_Y)) fixings.redo();
  return fixings.revision() != before;
}

} // namespace ql
