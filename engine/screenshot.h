// Screenshots of any size up to 8192 x 8192, independent of the window: rendered in tiles through an
// offscreen target, optionally supersampled, with line and point sizes scaled with the resolution.
#pragma once
#include "engine/camera.h"
#include "engine/image.h"
#include "engine/renderer.h"

namespace ql {

struct ScreenshotOptions {
  int width = 1920, height = 1080;    // output pixels, 1..8192 each
  int supersample = 2;                // render at this factor and box-filter down (1..4)
  int msaa = 4;                       // MSAA samples per pass (0: none)
  bool transparentBackground = false; // alpha 0 where nothing is drawn
  // Widths and radii are scaled by height / referenceHeight (with style.pixelScale on top), so an image
  // twice as tall has lines twice as thick: the figure looks the same at any resolution.
  float referenceHeight = 720;
  float minSizeScale = 0.5f; // lower bound of that scale, so small images keep visible lines
  int tileSize = 1024;       // output pixels per tile side
};

// Largest accepted side of a screenshot.
constexpr int kMaxScreenshotSide = 8192;

// Renders the renderer's current scene seen through `camera` into an image with straight alpha (premultiplied
// colours are divided back on output). Restores the default framebuffer binding. Throws std::runtime_error
// on a bad size.
Image renderScreenshot(Renderer& renderer, const Camera& camera, const DrawStyle& style,
                       const ScreenshotOptions& options);

} // namespace ql
