// RGBA8 images: PNG reading and atomic writing (stb), supersampling reduction, premultiplied alpha, comparison.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ql {

struct Image {
  int width = 0, height = 0;
  std::vector<uint8_t> rgba; // width * height * 4 bytes, rows top to bottom
  bool empty() const { return width <= 0 || height <= 0; }
  uint8_t* pixel(int x, int y) { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
  const uint8_t* pixel(int x, int y) const { return &rgba[(size_t(y) * size_t(width) + size_t(x)) * 4]; }
};

// Encodes `image` (straight alpha) as PNG and writes it atomically (temp file + rename); throws
// std::runtime_error naming the path on failure.
void writePng(const std::string& path, const Image& image);

// Reads a PNG (or any format stb reads) as RGBA8; throws std::runtime_error naming the path on failure.
Image readPng(const std::string& path);

// Reverses the row order (GL reads bottom-up).
void flipRows(Image& image);

// Box-filters a premultiplied-alpha image down by an integer factor (width and height divisible by it).
Image downsample(const Image& premultiplied, int factor);

// Converts premultiplied alpha to straight alpha, in place (colour / alpha, rounded).
void unpremultiply(Image& image);

// Copies `tile` into `dst` with its top-left corner at (x, y), clipped to dst.
void blit(Image& dst, const Image& tile, int x, int y);

struct ImageComparison {
  bool sameSize = false;
  int maxChannelDifference = 0; // largest |a - b| over every channel of every pixel
  int64_t differingPixels = 0;  // pixels with some channel differing by more than the tolerance
  double differingFraction = 0; // differingPixels / pixel count
  Image diff;                   // red where pixels differ beyond the tolerance, dimmed grey elsewhere
};

// Compares two images channel by channel with the given tolerance (0..255).
ImageComparison compareImages(const Image& a, const Image& b, int channelTolerance);

} // namespace ql
