#pragma once
#include <string>
#include <vector>
namespace ql {
// Opens the viewer window on the mesh named in `args` (the arguments after "view": mesh path and options; none: the
// built-in default mesh); its solves use `solverThreads` threads (SolverOptions::threads, from --threads, which
// the command line takes out of `args`). Returns the process exit code.
int runViewer(const std::vector<std::string>& args, int solverThreads);
// `quadlayout render ...`: headless rendering through OSMesa. args after "render". Returns the exit code.
int runRender(const std::vector<std::string>& args);
// True when a display can be opened (GLFW init + a window would work); used by run.sh's main job.
bool displayAvailable();
}
