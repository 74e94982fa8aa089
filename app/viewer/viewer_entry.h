#pragma once
#include <string>
#include <vector>
namespace ql {
// Opens the viewer window on `meshPath` (empty: the built-in default mesh). Returns the process exit code.
int runViewer(const std::vector<std::string>& args);   // args after "view" (mesh path and options)
// `quadlayout render ...`: headless rendering through OSMesa. args after "render". Returns the exit code.
int runRender(const std::vector<std::string>& args);
// True when a display can be opened (GLFW init + a window would work); used by run.sh's main job.
bool displayAvailable();
}
