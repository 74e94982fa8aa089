// An offscreen render target: a multisampled colour + depth framebuffer resolved into a single-sampled one and
// read back as a premultiplied RGBA8 image. Its size is independent of any window.
#pragma once
#include "engine/gl_functions.h"
#include "engine/image.h"

namespace ql {

class OffscreenTarget {
public:
  // Allocates width x height with up to `samples` MSAA samples (clamped to GL_MAX_SAMPLES; 0 or 1: none).
  // Throws std::runtime_error when the size exceeds the context's limits or the framebuffer is incomplete.
  OffscreenTarget(const GlFunctions& gl, int width, int height, int samples);
  ~OffscreenTarget();
  OffscreenTarget(const OffscreenTarget&) = delete;
  OffscreenTarget& operator=(const OffscreenTarget&) = delete;

  // Binds the (multisampled) framebuffer for drawing.
  void bind();
  // Resolves the samples and reads the pixels back, rows top to bottom (premultiplied alpha as drawn).
  Image read();
  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

private:
  void release();
  const GlFunctions& gl_;
  int width_, height_, samples_;
  GLuint drawFbo_ = 0, drawColor_ = 0, drawDepth_ = 0, resolveFbo_ = 0, resolveColor_ = 0;
};

// Largest renderbuffer side the current context accepts.
int maxRenderbufferSize(const GlFunctions& gl);

} // namespace ql
