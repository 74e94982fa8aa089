#include "engine/framebuffer.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ql {

int maxRenderbufferSize(const GlFunctions& gl) {
  GLint v = 0;
  gl.GetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &v);
  return v;
}

OffscreenTarget::OffscreenTarget(const GlFunctions& gl, int width, int height, int samples)
    : gl_(gl), width_(width), height_(height), samples_(samples) {
  int maxSize = maxRenderbufferSize(gl);
  if (width < 1 || height < 1 || width > maxSize || height > maxSize)
    throw std::runtime_error("offscreen target " + std::to_string(width) + "x" + std::to_string(height) +
                             " outside 1.." + std::to_string(maxSize));
  GLint maxSamples = 0;
  gl.GetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  samples_ = std::clamp(samples, 0, int(maxSamples));
  if (samples_ == 1) samples_ = 0;

  gl.GenFramebuffers(1, &drawFbo_);
  gl.GenRenderbuffers(1, &drawColor_);
  gl.GenRenderbuffers(1, &drawDepth_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  gl.BindRenderbuffer(GL_RENDERBUFFER, drawColor_);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_RGBA8, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, drawColor_);
  gl.BindRenderbuffer(GL_RENDERBUFFER, drawDepth_);
  gl.RenderbufferStorageMultisample(GL_RENDERBUFFER, samples_, GL_DEPTH24_STENCIL8, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, drawDepth_);
  GLenum status = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);

  gl.GenFramebuffers(1, &resolveFbo_);
  gl.GenRenderbuffers(1, &resolveColor_);
  gl.BindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
  gl.BindRenderbuffer(GL_RENDERBUFFER, resolveColor_);
  gl.RenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, width, height);
  gl.FramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, resolveColor_);
  GLenum status2 = gl.CheckFramebufferStatus(GL_FRAMEBUFFER);
  gl.BindRenderbuffer(GL_RENDERBUFFER, 0);
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  if (status != GL_FRAMEBUFFER_COMPLETE || status2 != GL_FRAMEBUFFER_COMPLETE) {
    release();
    throw std::runtime_error("offscreen framebuffer incomplete");
  }
}

OffscreenTarget::~OffscreenTarget() {
  release();
}

void OffscreenTarget::release() {
  if (drawFbo_) gl_.DeleteFramebuffers(1, &drawFbo_);
  if (resolveFbo_) gl_.DeleteFramebuffers(1, &resolveFbo_);
  if (drawColor_) gl_.DeleteRenderbuffers(1, &drawColor_);
  if (drawDepth_) gl_.DeleteRenderbuffers(1, &drawDepth_);
  if (resolveColor_) gl_.DeleteRenderbuffers(1, &resolveColor_);
  drawFbo_ = resolveFbo_ = drawColor_ = drawDepth_ = resolveColor_ = 0;
}

void OffscreenTarget::bind() {
  gl_.BindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  gl_.Viewport(0, 0, width_, height_);
}

Image OffscreenTarget::read() {
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
  gl_.BindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
  gl_.BlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl_.BindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  gl_.ReadBuffer(GL_COLOR_ATTACHMENT0);
  gl_.PixelStorei(GL_PACK_ALIGNMENT, 1);
  Image img;
  img.width = width_;
  img.height = height_;
  img.rgba.resize(size_t(width_) * size_t(height_) * 4);
  gl_.ReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, img.rgba.data());
  gl_.BindFramebuffer(GL_FRAMEBUFFER, 0);
  flipRows(img);
  return img;
}

} // namespace ql
