// Stand-ins for the viewer entry points when quadlayout is built without engine/ (QUADLAYOUT_BUILD_VIEWER=OFF).
#include <cstdio>

#include "app/viewer/viewer_entry.h"

namespace ql {

int runViewer(const std::vector<std::string>&, int) {
  std::fprintf(stderr, "quadlayout: built without the viewer (QUADLAYOUT_BUILD_VIEWER=OFF)\n");
  return 1;
}

int runRender(const std::vector<std::string>&) {
  std::fprintf(stderr, "quadlayout: built without the renderer (QUADLAYOUT_BUILD_VIEWER=OFF)\n");
  return 1;
}

bool displayAvailable() {
  return false;
}

} // namespace ql
