// The navigator and fixings widgets driven through real ImGui frames with no renderer (as example_null does):
// DisplaySize and DeltaTime set by hand, clicks and keys injected through ImGuiIO.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>

#include <functional>

#include "app/viewer/viewer_widgets.h"

namespace {

class ImGuiFrames : public ::testing::Test {
protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(800, 600);
    io.DeltaTime = 1.0f / 60.0f;
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h); // the atlas must be built; nothing uploads it
  }
  void TearDown() override { ImGui::DestroyContext(); }

  // One frame with `draw` inside a fixed window.
  void frame(const std::function<void()>& draw) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImVec2(500, 600));
    ImGui::Begin("test", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings);
    draw();
    ImGui::End();
    ImGui::Render();
  }
  // Hover, press, release at the centre of the probed item `label` (drawn by the previous frame).
  void click(const std::string& label, const std::function<void()>& draw) {
    ImVec2 p = probe.centre(label);
    ASSERT_GE(p.x, 0) << "item '" << label << "' was not drawn";
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = p;
    frame(draw);
    io.MouseDown[0] = true;
    frame(draw);
    io.MouseDown[0] = false;
    frame(draw);
  }
  void key(int glfwKey, const std::function<void()>& draw, bool ctrl = false) {
    ImGuiIO& io = ImGui::GetIO();
    io.KeyCtrl = ctrl;
    io.KeysDown[glfwKey] = true;
    frame(draw);
    io.KeysDown[glfwKey] = false;
    io.KeyCtrl = false;
    frame(draw);
  }
  ql::WidgetProbe probe;
};

TEST_F(ImGuiFrames, NavigatorButtonsAndStageListChangeTheStage) {
  ql::StageNavigator nav;
  nav.setCounts(8, 3, 2);
  ql::NavigatorInfo info;
  info.haveSolution = true;
  auto draw = [&] { ql::stageNavigatorWidget(nav, info, &probe); };
  frame(draw);
  click("Next >", draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Ports);
  click("Next >", draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Initial);
  click("< Previous", draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Ports);
  click("stage:layout", draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Layout);
  click("stage:steps", draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Steps);
  EXPECT_EQ(nav.step(), 2);
  click("##sprev", draw);
  EXPECT_EQ(nav.step(), 1);
  click("##snext", draw);
  click("##snext", draw);
  EXPECT_EQ(nav.step(), 2) << "clamped at the last step";
  click("stage:ties", draw);
  click("##tnext", draw);
  EXPECT_EQ(nav.tie(), 1);
}

TEST_F(ImGuiFrames, NavigatorKeys) {
  ql::StageNavigator nav;
  nav.setCounts(6, 0, 0);
  auto draw = [&] { ql::navigatorKeys(nav); };
  frame(draw);
  key(GLFW_KEY_RIGHT, draw);
  key(GLFW_KEY_RIGHT, draw);
  key(GLFW_KEY_RIGHT, draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Sta);
  key(GLFW_KEY_UP, draw);
  key(GLFW_KEY_UP, draw);
  EXPECT_EQ(nav.port(), 2);
  key(GLFW_KEY_DOWN, draw);
  EXPECT_EQ(nav.port(), 1);
  key(GLFW_KEY_LEFT, draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Initial);
  key(GLFW_KEY_7, draw);
  EXPECT_EQ(nav.stage(), ql::Stage::Layout);
  key(GLFW_KEY_RIGHT, draw, /*ctrl=*/true);
  EXPECT_EQ(nav.stage(), ql::Stage::Layout) << "ctrl+arrow is not a navigator key";
}

TEST_F(ImGuiFrames, FixingsListRemoveUndoRedoClear) {
  ql::FixingsModel fixings;
  fixings.forceIn(3);
  fixings.forceOut(8);
  fixings.forceOut(11);
  auto draw = [&] {
    ql::fixingsWidget(
        fixings, [](int id) { return "candidate " + std::to_string(id); }, &probe);
  };
  frame(draw);
  click("remove out 8", draw);
  EXPECT_EQ(fixings.out(), std::vector<int>({11}));
  click("Undo", draw);
  EXPECT_EQ(fixings.out(), std::vector<int>({8, 11}));
  click("Redo", draw);
  EXPECT_EQ(fixings.out(), std::vector<int>({11}));
  click("Clear", draw);
  EXPECT_TRUE(fixings.in().empty());
  EXPECT_TRUE(fixings.out().empty());
  click("Undo", draw);
  EXPECT_EQ(fixings.in(), std::vector<int>({3}));
}

TEST_F(ImGuiFrames, FixingsKeysUndoAndRedo) {
  ql::FixingsModel fixings;
  fixings.forceIn(1);
  fixings.forceIn(2);
  auto draw = [&] { ql::fixingsKeys(fixings); };
  frame(draw);
  key(GLFW_KEY_Z, draw, true);
  EXPECT_EQ(fixings.in(), std::vector<int>({1}));
  key(GLFW_KEY_Y, draw, true);
  EXPECT_EQ(fixings.in(), std::vector<int>({1, 2}));
  key(GLFW_KEY_Z, draw, false);
  EXPECT_EQ(fixings.in(), std::vector<int>({1, 2})) << "plain Z is not undo";
}

// A long count ("10000, 10766 ms") in a narrow panel never runs into its stage title: it keeps a gap after the
// title or moves to the next line.
TEST_F(ImGuiFrames, StageCountsKeepAGapAfterTheirTitles) {
  ql::StageNavigator nav;
  nav.setCounts(8, 3, 2);
  ql::NavigatorInfo info;
  info.haveSolution = true;
  for (int s = 0; s < ql::kStageCount; ++s)
    info.counts[s] = s == 5 ? "10000, 10766 ms" : "12";
  for (float width : {500.0f, 230.0f}) {
    auto draw = [&] {
      ImGui::NewFrame();
      ImGui::SetNextWindowPos(ImVec2(0, 0));
      ImGui::SetNextWindowSize(ImVec2(width, 600));
      ImGui::Begin("narrow", nullptr, ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoSavedSettings);
      ql::stageNavigatorWidget(nav, info, &probe);
      ImGui::End();
      ImGui::Render();
    };
    draw();
    draw();
    for (int s = 0; s < ql::kStageCount; ++s) {
      const ImVec4 row = probe.rects.at(std::string("stage:") + ql::stageName(ql::Stage(s)));
      const ImVec4 count = probe.rects.at(std::string("count:") + ql::stageName(ql::Stage(s)));
      const std::string title = std::to_string(s + 1) + "  " + ql::stageTitle(ql::Stage(s));
      const float end = row.x + ImGui::CalcTextSize(title.c_str()).x;
      EXPECT_TRUE(count.x >= end + 0.5f * ImGui::GetFontSize() || count.y >= row.w - 1)
          << "width " << width << ", stage " << s << ": count at " << count.x << " after a title ending at " << end;
      EXPECT_LE(count.z, width) << "width " << width << ", stage " << s;
    }
  }
}

} // namespace
