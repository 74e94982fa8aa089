#include "engine/screenshot.h"

#include <algorithm>
#include <glm/gtc/matrix_transform.hpp>
#include <memory>
#include <stdexcept>
#include <string>

#include "engine/framebuffer.h"

namespace ql {

Image renderScreenshot(Renderer& renderer, const Camera& camera, const DrawStyle& style,
                       const ScreenshotOptions& options) {
  const int W = options.width, H = options.height;
  if (W < 1 || H < 1 || W > kMaxScreenshotSide || H > kMaxScreenshotSide)
    throw std::runtime_error("screenshot size " + std::to_string(W) + "x" + std::to_string(H) + " outside 1.." +
                             std::to_string(kMaxScreenshotSide));
  const GlFunctions& gl = renderer.gl();
  const int ss = std::clamp(options.supersample, 1, 4);
  const int tile = std::clamp(options.tileSize, 64, std::max(64, maxRenderbufferSize(gl) / ss));

  DrawStyle passStyle = style;
  passStyle.transparentBackground = options.transparentBackground;
  const float sizeScale = std::max(options.minSizeScale, float(H) / std::max(options.referenceHeight, 1.0f));
  passStyle.pixelScale = style.pixelScale * float(ss) * sizeScale;

  const glm::mat4 view = camera.view();
  const glm::mat4 proj = camera.projection(float(W) / float(H));
  Image out;
  out.width = W;
  out.height = H;
  out.rgba.assign(size_t(W) * size_t(H) * 4, 0);

  std::unique_ptr<OffscreenTarget> target;
  for (int y0 = 0; y0 < H; y0 += tile)
    for (int x0 = 0; x0 < W; x0 += tile) {
      const int tw = std::min(tile, W - x0), th = std::min(tile, H - y0);
      if (!target || target->width() != tw * ss || target->height() != th * ss)
        target = std::make_unique<OffscreenTarget>(gl, tw * ss, th * ss, options.msaa);
      // Maps the whole image's NDC onto this tile's NDC (tile rows counted from the top, GL from the bottom).
      const float yb = float(H - (y0 + th));
      const float sx = float(W) / float(tw), sy = float(H) / float(th);
      const float ox = float(W - 2 * x0) / float(tw) - 1.0f, oy = float(H) / float(th) - 2.0f * yb / float(th) - 1.0f;
      glm::mat4 tileMap = glm::translate(glm::mat4(1.0f), glm::vec3(ox, oy, 0.0f)) *
                          glm::scale(glm::mat4(1.0f), glm::vec3(sx, sy, 1.0f));
      FrameSetup frame;
      frame.view = view;
      frame.proj = tileMap * proj;
      frame.orthographic = camera.orthographic;
      frame.width = tw * ss;
      frame.height = th * ss;
      target->bind();
      renderer.draw(frame, passStyle);
      Image img = downsample(target->read(), ss);
      blit(out, img, x0, y0);
    }
  gl.BindFramebuffer(GL_FRAMEBUFFER, 0);
  unpremultiply(out);
  return out;
}

} // namespace ql
