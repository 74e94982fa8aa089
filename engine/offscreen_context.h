// A headless OpenGL context behind one interface: OSMesa; an EGL-surfaceless backend would fit the same one.
// Rendering always goes into framebuffer objects (engine/framebuffer.h), never into the context's own buffer.
#pragma once
#include <memory>
#include <string>

#include "engine/gl_functions.h"

namespace ql {

class OffscreenContext {
public:
  virtual ~OffscreenContext() = default;
  // Makes the context current on the calling thread; false on failure.
  virtual bool makeCurrent() = 0;
  // The loader for GL entry points of this context (valid while it lives).
  virtual GlProcLoader procLoader() const = 0;
  // Backend name ("osmesa").
  virtual std::string backendName() const = 0;
};

// Creates an OpenGL >= 3.3 core context for backend "osmesa" or "auto" (the first that works) and makes it
// current. Returns nullptr and sets `error` (one line) when no backend works.
std::unique_ptr<OffscreenContext> createOffscreenContext(const std::string& backend, std::string* error);

// Backend names createOffscreenContext accepts.
inline const char* offscreenBackendNames() {
  return "osmesa, auto";
}

} // namespace ql
