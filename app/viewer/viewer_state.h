// The viewer's UI state as plain C++ (no GL, no ImGui), so it is unit-tested: the stage navigator, the user's
// fixings with undo/redo, and the persisted settings.
#pragma once
#include <string>
#include <vector>

#include "app/scene/render_scene.h"

namespace ql {

// Which stage is shown and where inside it (port, step, tie); ranges come from the loaded mesh and solution.
class StageNavigator {
public:
  // Sets the ranges: ports of the mesh, recorded solver steps and ties (0 when there is no solution yet).
  void setCounts(int numPorts, int numSteps, int numTies);
  // Next / previous stage (stops at the ends).
  void nextStage();
  void previousStage();
  void setStage(Stage s);
  // Moves inside the stage by delta: the port (sta), the step (steps) or the tie (ties); clamped.
  void moveWithin(int delta);
  void setPort(int p);
  void setStep(int k);
  void setTie(int k);
  // Shows only one STA of the port (-1: all of them).
  void setCandidate(int c) { view_.candidate = c; }

  Stage stage() const { return view_.stage; }
  int port() const { return view_.port; }
  int step() const { return view_.step; } // always a valid index once steps exist (the last by default)
  int tie() const { return view_.tie; }
  int numPorts() const { return numPorts_; }
  int numSteps() const { return numSteps_; }
  int numTies() const { return numTies_; }
  // True when the stage can be shown now (solution stages need a solution).
  bool ready() const {
    return !stageNeedsSolution(view_.stage) || numTies_ > 0 || (view_.stage == Stage::Steps && numSteps_ > 0);
  }
  // The StageView to build (fixings are added by the caller).
  const StageView& view() const { return view_; }

private:
  StageView view_;
  int numPorts_ = 0, numSteps_ = 0, numTies_ = 0;
  bool stepFollowsLast_ = true; // the step index tracks the last step until the user picks one
};

// The user's fixings (candidates forced in or out of the layout) with undo/redo.
class FixingsModel {
public:
  // Forces candidate `id` in (removing a force-out of it); no-op when already forced in.
  void forceIn(int id);
  // Forces candidate `id` out (removing a force-in of it).
  void forceOut(int id);
  // Removes any fixing of `id`.
  void remove(int id);
  // Removes every fixing.
  void clear();
  bool undo();
  bool redo();
  bool canUndo() const { return !undo_.empty(); }
  bool canRedo() const { return !redo_.empty(); }

  const std::vector<int>& in() const { return in_; }   // ascending
  const std::vector<int>& out() const { return out_; } // ascending
  bool isIn(int id) const;
  bool isOut(int id) const;
  // Increases with every change (undo/redo included), so the viewer knows when to re-solve.
  int revision() const { return revision_; }

  // Text form: "in 3 17\nout 5\n" (also the layout file's fixings lines).
  std::string toText() const;
  // Replaces the fixings by those of `text` (one undoable change); throws InputError naming the line.
  void loadText(const std::string& text, int numCandidates);

private:
  struct Snapshot {
    std::vector<int> in, out;
  };
  void apply(const Snapshot& next);
  std::vector<int> in_, out_;
  std::vector<Snapshot> undo_, redo_;
  int revision_ = 0;
};

// The viewer's layout file: the mesh, alpha and the fixings (and, for reference, the selection shown).
//   quadlayout-layout 1
//   mesh PATH            (or "default")
//   alpha 1.5
//   length geometric     (optional; edges when absent)
//   candidates extended  (optional; paper when absent)
//   in 3 17
//   out 5
//   selection 0 4 9 ...
struct LayoutFile {
  std::string mesh;
  int64_t alphaMilli = 1000;
  LengthMode length = LengthMode::Edges; // how the candidates' lengths were measured (--length)
  CandidateFamily family = CandidateFamily::Paper; // which candidates were swept (--candidates); the ids depend on it
  std::string fixingsText;    // the "in" and "out" lines (FixingsModel::toText)
  std::vector<int> selection; // candidate ids of the layout when it was saved (informative)

  std::string toText() const;
  // Parses toText()'s format; throws InputError naming the line on a malformed file.
  static LayoutFile fromText(const std::string& text);
};

// Remembered between runs in $XDG_CONFIG_HOME/quadlayout/settings.txt (fallback ~/.config/quadlayout/).
struct ViewerSettings {
  int windowWidth = 1400, windowHeight = 900; // logical size
  float uiScale = 0;                          // 0: from the monitor's content scale
  bool showLeftPanel = true, showRightPanel = true, showHelp = false;
  float leftPanelWidth = 300, rightPanelWidth = 320; // logical pixels at scale 1
  bool wireframe = true, flatShading = false;
  std::vector<std::string> recentFiles; // most recent first, at most 10

  // Adds a file at the front of the recent list (no duplicates), as an absolute path (relative to the working
  // folder), so that it opens from any folder later; "default" and "gen:..." are not files and are not added.
  void addRecent(const std::string& file);
  std::string toText() const;
  // Parses toText()'s format; unknown or malformed lines are ignored (settings never block the start).
  static ViewerSettings fromText(const std::string& text);
};

// A fixing in words, naming the separatrix by its ports and size: "forcing in the separatrix from port 60 to port 72
// (9 x 13)" ("... from port 3 to the boundary (4 x 0)"; "forcing out ..." when !in).
std::string describeFixing(const CandidateSet& candidates, int id, bool in);
// The status when the fixings leave no quad layout: every fixing in words (describeFixing, joined by "and"), then
// "leaves no quad layout; undo it or remove it from the list" (plural for several). No energy.
std::string infeasibleFixingsMessage(const CandidateSet& candidates, const std::vector<int>& in,
                                     const std::vector<int>& out);

// An error about a file for the user: `error` as it is when it already names `path` at its start, else
// "path: error" (so the path is named once).
std::string messageNamingPath(const std::string& path, const std::string& error);

// The settings folder: $XDG_CONFIG_HOME/quadlayout, else $HOME/.config/quadlayout; "" when neither is set.
std::string configDir();
// Loads settings from configDir() (defaults when absent or unreadable).
ViewerSettings loadSettings();
// Saves to configDir() (creating it); false when it cannot be written.
bool saveSettings(const ViewerSettings& s);

} // namespace ql
