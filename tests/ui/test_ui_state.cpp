// The viewer's plain UI models: stage navigator, fixings with undo/redo, settings and layout files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "algo/core/error.h"
#include "app/viewer/viewer_state.h"

namespace {

using ql::Stage;

TEST(StageNavigator, WalksTheStagesInOrderAndStopsAtTheEnds) {
  ql::StageNavigator nav;
  EXPECT_EQ(nav.stage(), Stage::Mesh);
  nav.previousStage();
  EXPECT_EQ(nav.stage(), Stage::Mesh);
  const Stage order[] = {Stage::Ports, Stage::Initial, Stage::Sta, Stage::Candidates,
                         Stage::Steps, Stage::Layout,  Stage::Ties,  Stage::Motorcycle};
  for (Stage s : order) {
    nav.nextStage();
    EXPECT_EQ(nav.stage(), s);
  }
  nav.nextStage();
  EXPECT_EQ(nav.stage(), Stage::Motorcycle);
}

TEST(StageNavigator, SolutionStagesWaitForTheSolution) {
  ql::StageNavigator nav;
  nav.setCounts(24, 0, 0);
  nav.setStage(Stage::Layout);
  EXPECT_FALSE(nav.ready());
  nav.setStage(Stage::Candidates);
  EXPECT_TRUE(nav.ready());
  nav.setCounts(24, 5, 2);
  nav.setStage(Stage::Layout);
  EXPECT_TRUE(nav.ready());
}

TEST(StageNavigator, StepFollowsTheLastStepUntilPicked) {
  ql::StageNavigator nav;
  nav.setCounts(10, 4, 1);
  EXPECT_EQ(nav.step(), 3);
  nav.setCounts(10, 9, 1); // a new solve with more steps: still the last
  EXPECT_EQ(nav.step(), 8);
  nav.setStage(Stage::Steps);
  nav.moveWithin(-2);
  EXPECT_EQ(nav.step(), 6);
  nav.setCounts(10, 12, 1); // the user picked one: it stays
  EXPECT_EQ(nav.step(), 6);
  nav.setCounts(10, 3, 1); // out of range now: clamped to the last
  EXPECT_EQ(nav.step(), 2);
}

TEST(StageNavigator, MovesWithinPortsAndTiesClamped) {
  ql::StageNavigator nav;
  nav.setCounts(5, 0, 3);
  nav.setStage(Stage::Sta);
  nav.moveWithin(+3);
  EXPECT_EQ(nav.port(), 3);
  nav.moveWithin(+10);
  EXPECT_EQ(nav.port(), 4);
  nav.moveWithin(-10);
  EXPECT_EQ(nav.port(), 0);
  nav.setCandidate(7);
  nav.setPort(2);
  EXPECT_EQ(nav.view().candidate, -1) << "another port drops the single-STA focus";
  nav.setStage(Stage::Ties);
  nav.moveWithin(+1);
  EXPECT_EQ(nav.tie(), 1);
  nav.moveWithin(+5);
  EXPECT_EQ(nav.tie(), 2);
}

TEST(FixingsModel, ForceInOutRemoveWithUndoRedo) {
  ql::FixingsModel f;
  EXPECT_FALSE(f.canUndo());
  f.forceIn(5);
  f.forceIn(2);
  f.forceOut(9);
  EXPECT_EQ(f.in(), std::vector<int>({2, 5}));
  EXPECT_EQ(f.out(), std::vector<int>({9}));
  f.forceOut(5); // moves 5 from in to out
  EXPECT_EQ(f.in(), std::vector<int>({2}));
  EXPECT_EQ(f.out(), std::vector<int>({5, 9}));
  ASSERT_TRUE(f.undo());
  EXPECT_EQ(f.in(), std::vector<int>({2, 5}));
  EXPECT_EQ(f.out(), std::vector<int>({9}));
  ASSERT_TRUE(f.redo());
  EXPECT_TRUE(f.isOut(5));
  f.remove(9);
  EXPECT_FALSE(f.canRedo());
  EXPECT_EQ(f.out(), std::vector<int>({5}));
  while (f.undo()) {
  }
  EXPECT_TRUE(f.in().empty());
  EXPECT_TRUE(f.out().empty());
}

TEST(FixingsModel, NoOpChangesAreNotRecorded) {
  ql::FixingsModel f;
  f.forceIn(3);
  int rev = f.revision();
  f.forceIn(3);
  f.remove(7);
  EXPECT_EQ(f.revision(), rev);
  ASSERT_TRUE(f.undo());
  EXPECT_FALSE(f.undo());
}

TEST(FixingsModel, TextRoundTripAndBadIds) {
  ql::FixingsModel f;
  f.forceIn(4);
  f.forceIn(1);
  f.forceOut(8);
  ql::FixingsModel g;
  g.loadText(f.toText(), 10);
  EXPECT_EQ(g.in(), f.in());
  EXPECT_EQ(g.out(), f.out());
  EXPECT_TRUE(g.undo()) << "loading is one undoable change";
  EXPECT_THROW(g.loadText("in 3 12\n", 10), ql::InputError);
  EXPECT_THROW(g.loadText("in 3\nout 3\n", 10), ql::InputError);
  EXPECT_THROW(g.loadText("in x\n", 10), ql::InputError);
}

TEST(LayoutFile, RoundTripsMeshAlphaFixingsAndSelection) {
  ql::LayoutFile f;
  f.mesh = "meshes/some mesh.obj";
  f.alphaMilli = 2125;
  f.fixingsText = "in 3 17\nout 5\n";
  f.selection = {0, 4, 9};
  f.length = ql::LengthMode::Geometric;
  ql::LayoutFile g = ql::LayoutFile::fromText(f.toText());
  EXPECT_EQ(g.mesh, f.mesh);
  EXPECT_EQ(g.alphaMilli, 2125);
  EXPECT_EQ(g.length, ql::LengthMode::Geometric);
  // Files written before the length line existed read as edge counts.
  EXPECT_EQ(ql::LayoutFile::fromText("quadlayout-layout 1\nmesh a\n").length, ql::LengthMode::Edges);
  EXPECT_EQ(g.fixingsText, f.fixingsText);
  EXPECT_EQ(g.selection, f.selection);
}

TEST(LayoutFile, RecordsTheCandidateFamily) {
  ql::LayoutFile f;
  f.mesh = "a.obj";
  EXPECT_EQ(f.toText().find("candidates"), std::string::npos) << "the paper's family writes no line";
  f.family = ql::CandidateFamily::Extended;
  EXPECT_NE(f.toText().find("candidates extended\n"), std::string::npos);
  EXPECT_EQ(ql::LayoutFile::fromText(f.toText()).family, ql::CandidateFamily::Extended);
  f.family = ql::CandidateFamily::Zigzag;
  EXPECT_NE(f.toText().find("candidates zigzag\n"), std::string::npos);
  EXPECT_EQ(ql::LayoutFile::fromText(f.toText()).family, ql::CandidateFamily::Zigzag);
  EXPECT_EQ(ql::LayoutFile::fromText("quadlayout-layout 1\nmesh a\n").family, ql::CandidateFamily::Paper);
  EXPECT_THROW(ql::LayoutFile::fromText("quadlayout-layout 1\nmesh a\ncandidates all\n"), ql::InputError);
  for (const auto& [text, message] :
       {std::pair<std::string, std::string>{"candidates all", "line 3: candidates 'all' is not one of paper, extended, zigzag"},
        {"length metres", "line 3: length 'metres' is not one of edges, geometric"}}) {
    try {
      ql::LayoutFile::fromText("quadlayout-layout 1\nmesh a\n" + text + "\n");
      ADD_FAILURE() << text << ": no error";
    } catch (const ql::InputError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  }
}

TEST(LayoutFile, RejectsOtherFiles) {
  EXPECT_THROW(ql::LayoutFile::fromText("v 1 2 3\n"), ql::InputError);
  EXPECT_THROW(ql::LayoutFile::fromText(""), ql::InputError);
  EXPECT_THROW(ql::LayoutFile::fromText("quadlayout-layout 2\nmesh a\n"), ql::InputError);
  EXPECT_THROW(ql::LayoutFile::fromText("quadlayout-layout 1\nalpha 1\n"), ql::InputError) << "no mesh";
  EXPECT_THROW(ql::LayoutFile::fromText("quadlayout-layout 1\nmesh a\nalpha 0.5\n"), ql::InputError);
  EXPECT_THROW(ql::LayoutFile::fromText("quadlayout-layout 1\nmesh a\nlength metres\n"), ql::InputError);
}

TEST(ViewerSettings, RoundTripAndMalformedLinesIgnored) {
  ql::ViewerSettings s;
  s.windowWidth = 1234;
  s.windowHeight = 777;
  s.uiScale = 1.5f;
  s.showLeftPanel = false;
  s.showHelp = true;
  s.leftPanelWidth = 333;
  s.wireframe = false;
  s.flatShading = true;
  s.addRecent("a.obj");
  s.addRecent("b b.obj");
  s.addRecent("a.obj");
  const std::string cwd = std::filesystem::current_path().string();
  EXPECT_EQ(s.recentFiles, std::vector<std::string>({cwd + "/a.obj", cwd + "/b b.obj"}));
  ql::ViewerSettings t = ql::ViewerSettings::fromText(s.toText() + "window -5 x\nnonsense line\n");
  EXPECT_EQ(t.windowWidth, 1234);
  EXPECT_EQ(t.windowHeight, 777);
  EXPECT_FLOAT_EQ(t.uiScale, 1.5f);
  EXPECT_FALSE(t.showLeftPanel);
  EXPECT_TRUE(t.showRightPanel);
  EXPECT_TRUE(t.showHelp);
  EXPECT_FLOAT_EQ(t.leftPanelWidth, 333);
  EXPECT_FALSE(t.wireframe);
  EXPECT_TRUE(t.flatShading);
  EXPECT_EQ(t.recentFiles, s.recentFiles);
}

// Recent files open from any folder: they are stored absolute and normalised; built-in meshes are no files.
TEST(ViewerSettings, RecentFilesAreAbsolute) {
  ql::ViewerSettings s;
  s.addRecent("../shared/meshes/fandisk_quad.obj");
  s.addRecent("/tmp/./x/../y.obj");
  s.addRecent("default");
  s.addRecent("gen:zigzag");
  const std::string parent = std::filesystem::current_path().parent_path().string();
  EXPECT_EQ(s.recentFiles, std::vector<std::string>({"/tmp/y.obj", parent + "/shared/meshes/fandisk_quad.obj"}));
}

// Fixings that leave no layout are said in words, by ports and size, without an energy.
TEST(ViewerMessages, InfeasibleFixingsInWords) {
  ql::CandidateSet set;
  set.candidates.resize(3);
  set.candidates[1].id = 1, set.candidates[1].port0 = 60, set.candidates[1].port1 = 72;
  set.candidates[1].X = 9, set.candidates[1].Y = 13;
  set.candidates[2].id = 2, set.candidates[2].port0 = 5, set.candidates[2].port1 = -1;
  set.candidates[2].X = 4, set.candidates[2].Y = 0;
  EXPECT_EQ(ql::infeasibleFixingsMessage(set, {1}, {}),
            "Forcing in the separatrix from port 60 to port 72 (9 x 13) leaves no quad layout; undo it or remove it "
            "from the list");
  EXPECT_EQ(ql::infeasibleFixingsMessage(set, {1}, {2}),
            "Forcing in the separatrix from port 60 to port 72 (9 x 13) and forcing out the separatrix from port 5 to "
            "the boundary (4 x 0) leave no quad layout; undo them or remove them from the list");
}

TEST(ViewerMessages, ThePathIsNamedOnce) {
  EXPECT_EQ(ql::messageNamingPath("/nope.obj", "/nope.obj: file not found"), "/nope.obj: file not found");
  EXPECT_EQ(ql::messageNamingPath("/nope.obj", "file not found"), "/nope.obj: file not found");
}

TEST(ViewerSettings, LiveInXdgConfigHome) {
  namespace fs = std::filesystem;
  fs::path dir = fs::temp_directory_path() / ("ql_ui_settings_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const char* old = std::getenv("XDG_CONFIG_HOME");
  std::string saved = old ? old : "";
  ::setenv("XDG_CONFIG_HOME", dir.string().c_str(), 1);
  EXPECT_EQ(ql::configDir(), (dir / "quadlayout").string());
  ql::ViewerSettings s;
  s.windowWidth = 999;
  ASSERT_TRUE(ql::saveSettings(s));
  EXPECT_TRUE(fs::exists(dir / "quadlayout" / "settings.txt"));
  EXPECT_EQ(ql::loadSettings().windowWidth, 999);
  if (old)
    ::setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
  else
    ::unsetenv("XDG_CONFIG_HOME");
  fs::remove_all(dir);
}

} // namespace
