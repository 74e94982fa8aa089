// ImGui widgets of the viewer that need no GL and no window: the stage navigator and the fixings list, with
// their keys. Unit-tested by driving ImGui frames by hand (tests/ui).
#pragma once
#include <imgui.h>

#include <functional>
#include <map>
#include <string>

#include "app/viewer/viewer_state.h"

namespace ql {

// Records where labelled items were drawn (screen rectangles), so tests can click them.
struct WidgetProbe {
  std::map<std::string, ImVec4> rects; // label -> (min x, min y, max x, max y)
  // Centre of a recorded item; (-1, -1) when it was not drawn.
  ImVec2 centre(const std::string& label) const;
  void record(const std::string& label);
};

// What the navigator shows besides the navigator's own state.
struct NavigatorInfo {
  bool haveSolution = false;       // steps/layout/ties available
  std::string stepText;            // the shown step: "bound 148.000, valid"
  std::string tieText;             // the shown tie: "energy 148.000, 6 patches"
  std::string counts[kStageCount]; // a short count per stage, shown after its name ("136 ports")
};

// Text wrapped only between its comma-separated phrases ("energy 508.000, 24 patches"), never inside a number.
void phraseWrappedText(const std::string& text);

// The stage list, previous/next buttons and the control inside the stage (port slider, step slider with
// arrows, tie arrows). Returns true when the navigator changed.
bool stageNavigatorWidget(StageNavigator& nav, const NavigatorInfo& info, WidgetProbe* probe = nullptr);

// Arrow / page / digit keys of the navigator (GLFW key codes, as ImGui 1.86 expects). True when it changed.
bool navigatorKeys(StageNavigator& nav);

// Undo / redo / clear buttons and the list of fixings with a remove button each. `describe` (optional) gives a
// short text for a candidate id. Returns true when the fixings changed.
bool fixingsWidget(FixingsModel& fixings, const std::function<std::string(int)>& describe = {},
                   WidgetProbe* probe = nullptr);

// Ctrl+Z / Ctrl+Y (and Ctrl+Shift+Z) on the fixings. True when they changed.
bool fixingsKeys(FixingsModel& fixings);

} // namespace ql
