#include "engine/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "util/file_util.h"

namespace ql {
namespace {

void appendBytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), size_t(size));
}

} // namespace

void writePng(const std::string& path, const Image& image) {
  if (image.empty() || image.rgba.size() != size_t(image.width) * size_t(image.height) * 4)
    throw std::runtime_error("cannot write " + path + ": empty or malformed image");
  // Fully opaque images are stored as RGB (a quarter smaller); others keep their alpha channel.
  bool opaque = true;
  for (size_t i = 3; i < image.rgba.size() && opaque; i += 4)
    opaque = image.rgba[i] == 255;
  std::vector<uint8_t> rgb;
  if (opaque) {
    rgb.reserve(image.rgba.size() / 4 * 3);
    for (size_t i = 0; i < image.rgba.size(); i += 4)
      rgb.insert(rgb.end(), &image.rgba[i], &image.rgba[i] + 3);
  }
  const int channels = opaque ? 3 : 4;
  std::string bytes;
  stbi_write_png_compression_level = 9;
  if (!stbi_write_png_to_func(&appendBytes, &bytes, image.width, image.height, channels,
                              opaque ? rgb.data() : image.rgba.data(), image.width * channels))
    throw std::runtime_error("cannot encode PNG " + path);
  writeFileAtomically(path, bytes);
}

Image readPng(const std::string& path) {
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &n, 4);
  if (!data) throw std::runtime_error("cannot read image " + path + ": " + stbi_failure_reason());
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + size_t(w) * size_t(h) * 4);
  stbi_image_free(data);
  return img;
}

void flipRows(Image& image) {
  size_t row = size_t(image.width) * 4;
  for (int y = 0; y < image.height / 2; ++y)
    std::swap_ranges(image.rgba.begin() + long(y * row), image.rgba.begin() + long((y + 1) * row),
                     image.rgba.begin() + long((image.height - 1 - y) * row));
}

Image downsample(const Image& src, int factor) {
  if (factor <= 1) return src;
  Image dst;
  dst.width = src.width / factor;
  dst.height = src.height / factor;
  dst.rgba.resize(size_t(dst.width) * size_t(dst.height) * 4);
  const int count = factor * factor;
  for (int y = 0; y < dst.height; ++y)
    for (int x = 0; x < dst.width; ++x) {
      int sum[4] = {0, 0, 0, 0};
      for (int j = 0; j < factor; ++j)
        for (int i = 0; i < factor; ++i) {
          const uint8_t* p = src.pixel(x * factor + i, y * factor + j);
          for (int c = 0; c < 4; ++c)
            sum[c] += p[c];
        }
      uint8_t* q = dst.pixel(x, y);
      for (int c = 0; c < 4; ++c)
        q[c] = uint8_t((sum[c] + count / 2) / count);
    }
  return dst;
}

void unpremultiply(Image& image) {
  for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
    int a = image.rgba[i + 3];
    if (a == 255) continue;
    for (int c = 0; c < 3; ++c)
      image.rgba[i + size_t(c)] = a == 0 ? 0 : uint8_t(std::min(255, (image.rgba[i + size_t(c)] * 255 + a / 2) / a));
  }
}

void blit(Image& dst, const Image& tile, int x0, int y0) {
  for (int y = 0; y < tile.height; ++y) {
    int dy = y0 + y;
    if (dy < 0 || dy >= dst.height) continue;
    int xs = std::max(0, -x0), xe = std::min(tile.width, dst.width - x0);
    if (xe <= xs) continue;
    std::copy(tile.pixel(xs, y), tile.pixel(xs, y) + size_t(xe - xs) * 4, dst.pixel(x0 + xs, dy));
  }
}

ImageComparison compareImages(const Image& a, const Image& b, int tolerance) {
  ImageComparison r;
  r.sameSize = a.width == b.width && a.height == b.height && !a.empty();
  if (!r.sameSize) return r;
  r.diff.width = a.width;
  r.diff.height = a.height;
  r.diff.rgba.resize(a.rgba.size());
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x) {
      const uint8_t* p = a.pixel(x, y);
      const uint8_t* q = b.pixel(x, y);
      int worst = 0;
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(int(p[c]) - int(q[c])));
      r.maxChannelDifference = std::max(r.maxChannelDifference, worst);
      uint8_t* d = r.diff.pixel(x, y);
      if (worst > tolerance) {
        ++r.differingPixels;
        d[0] = 255, d[1] = 0, d[2] = 0, d[3] = 255;
      } else {
        uint8_t g = uint8_t(128 + (int(p[0]) + p[1] + p[2]) / 12);
        d[0] = d[1] = d[2] = g, d[3] = 255;
      }
    }
  r.differingFraction = double(r.differingPixels) / (double(a.width) * double(a.height));
  return r;
}

} // namespace ql
