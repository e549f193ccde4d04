// SPDX-License-Identifier: MIT
// PNG encode/decode speed on a figure-like 1280×720 image: stb_image_write at its defaults
// (per-row filter search, its own deflate at level 8) against rotviz/render/image/png (one forced filter,
// zlib at a low level). Meaningful only in a Release build on a quiet machine:
//   cmake --build --preset release --target rotviz_bench_png && ./build/release/bench/rotviz_bench_png
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>
#include <vector>

#include "rotviz/render/image/image.hpp"
#include "rotviz/render/image/png.hpp"

// The baseline: the prebuilt stb_image_write in Debian's libstb.a (linked through rotviz_render
// for imgui's stb_truetype), untouched, so at its defaults. Its header declares this function
// only in the implementation section, hence the declaration here.
extern "C" unsigned char* stbi_write_png_to_mem(const unsigned char* pixels, int stride_bytes, int x, int y, int n,
                                                int* out_len);

namespace {

using rotviz::render::image::Image;

struct Rgba {
  float r, g, b, a;
};

/// "Source over" of colour c with coverage·alpha onto pixel p.
void blend(std::uint8_t* p, Rgba c, float coverage) {
  const float a = c.a * coverage;
  p[0] = static_cast<std::uint8_t>(std::lround(p[0] * (1 - a) + c.r * a));
  p[1] = static_cast<std::uint8_t>(std::lround(p[1] * (1 - a) + c.g * a));
  p[2] = static_cast<std::uint8_t>(std::lround(p[2] * (1 - a) + c.b * a));
}

/// Fills a shape given by an inside test, with 4×4 supersampled coverage inside a bounding box:
/// flat interiors and anti-aliased edges, like an MSAA resolve.
template <class Inside>
void fill(Image& img, int x0, int y0, int x1, int y1, Rgba c, Inside inside) {
  x0 = std::max(x0, 0), y0 = std::max(y0, 0);
  x1 = std::min(x1, img.width - 1), y1 = std::min(y1, img.height - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) {
      int n = 0;
      for (int sy = 0; sy < 4; ++sy)
        for (int sx = 0; sx < 4; ++sx) n += inside(x + (sx + 0.5f) / 4, y + (sy + 0.5f) / 4) ? 1 : 0;
      if (n > 0) blend(img.pixel(x, y), c, n / 16.0f);
    }
}

void line(Image& img, float ax, float ay, float bx, float by, float width, Rgba c) {
  const float dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy, h = width / 2;
  fill(img, static_cast<int>(std::min(ax, bx) - h - 1), static_cast<int>(std::min(ay, by) - h - 1),
       static_cast<int>(std::max(ax, bx) + h + 1), static_cast<int>(std::max(ay, by) + h + 1), c,
       [=](float x, float y) {
         const float t = std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0f, 1.0f);
         const float ex = x - ax - t * dx, ey = y - ay - t * dy;
         return ex * ex + ey * ey <= h * h;
       });
}

void triangle(Image& img, float ax, float ay, float bx, float by, float cx, float cy, Rgba c) {
  auto edge = [](float px, float py, float qx, float qy, float x, float y) {
    return (qx - px) * (y - py) - (qy - py) * (x - px);
  };
  const float area = edge(ax, ay, bx, by, cx, cy);
  fill(img, static_cast<int>(std::min({ax, bx, cx})) - 1, static_cast<int>(std::min({ay, by, cy})) - 1,
       static_cast<int>(std::max({ax, bx, cx})) + 1, static_cast<int>(std::max({ay, by, cy})) + 1, c,
       [=](float x, float y) {
         const float e0 = edge(ax, ay, bx, by, x, y), e1 = edge(bx, by, cx, cy, x, y), e2 = edge(cx, cy, ax, ay, x, y);
         return area > 0 ? (e0 >= 0 && e1 >= 0 && e2 >= 0) : (e0 <= 0 && e1 <= 0 && e2 <= 0);
       });
}

/// A light-theme lecture figure at 1280×720: flat background, a translucent invariant disc, a
/// shaded box body, thick anti-aliased vectors with arrowheads, an arc, and a dark overlay panel
/// with rows of text-like strokes.
Image figure_like_image(int w = 1280, int h = 720) {
  Image img(w, h);
  for (std::size_t i = 0; i < img.pixel_count(); ++i) {
    img.rgba[i * 4] = 250, img.rgba[i * 4 + 1] = 250, img.rgba[i * 4 + 2] = 248, img.rgba[i * 4 + 3] = 255;
  }
  const float cx = w * 0.58f, cy = h * 0.55f;
  fill(img, static_cast<int>(cx - 330), static_cast<int>(cy - 130), static_cast<int>(cx + 330),
       static_cast<int>(cy + 130), {120, 170, 230, 0.35f}, [=](float x, float y) {
         const float u = (x - cx) / 320, v = (y - cy) / 120;
         return u * u + v * v <= 1;
       });
  // A smoothly lit ellipsoid (gradients, as in a Phong-shaded body) behind the box.
  const float ex = cx - 250, ey = cy + 40;
  for (int y = static_cast<int>(ey - 110); y <= static_cast<int>(ey + 110); ++y)
    for (int x = static_cast<int>(ex - 150); x <= static_cast<int>(ex + 150); ++x) {
      int n = 0;
      for (int s = 0; s < 16; ++s) {
        const float u = (x + (s % 4 + 0.5f) / 4 - ex) / 140, v = (y + (s / 4 + 0.5f) / 4 - ey) / 100;
        n += u * u + v * v <= 1 ? 1 : 0;
      }
      if (n == 0) continue;
      const float u = (x - ex) / 140, v = (y - ey) / 100;
      const float nz = std::sqrt(std::max(0.0f, 1 - u * u - v * v));
      const float light = 0.25f + 0.75f * std::max(0.0f, -0.4f * u - 0.5f * v + 0.77f * nz);
      blend(img.pixel(x, y), {90 * light + 30, 150 * light + 30, 200 * light + 40, 1}, n / 16.0f);
    }
  // Box body: three visible faces, flat shaded.
  triangle(img, cx - 120, cy - 40, cx + 40, cy - 90, cx + 150, cy - 30, {215, 140, 90, 0.9f});
  triangle(img, cx - 120, cy - 40, cx + 150, cy - 30, cx - 10, cy + 20, {215, 140, 90, 0.9f});
  triangle(img, cx - 120, cy - 40, cx - 10, cy + 20, cx - 10, cy + 160, {180, 110, 70, 0.9f});
  triangle(img, cx - 120, cy - 40, cx - 10, cy + 160, cx - 120, cy + 100, {180, 110, 70, 0.9f});
  triangle(img, cx - 10, cy + 20, cx + 150, cy - 30, cx + 150, cy + 110, {150, 90, 60, 0.9f});
  triangle(img, cx - 10, cy + 20, cx + 150, cy + 110, cx - 10, cy + 160, {150, 90, 60, 0.9f});
  // Axis, vectors, rhombus diagonals, frame triad.
  const Rgba colours[] = {{0, 114, 178, 1}, {213, 94, 0, 1}, {0, 158, 115, 1}, {204, 121, 167, 1}, {40, 40, 40, 1}};
  const float ends[][4] = {{cx, cy, cx + 80, cy - 300}, {cx, cy, cx - 80, cy + 300}, {cx, cy, cx + 260, cy - 60},
                           {cx, cy, cx + 120, cy + 150}, {cx + 260, cy - 60, cx + 120, cy + 150}, {cx, cy, cx + 380, cy + 90},
                           {cx, cy, cx - 200, cy - 20}, {cx, cy, cx - 40, cy - 170}};
  int k = 0;
  for (const auto& e : ends) {
    const Rgba c = colours[k++ % 5];
    line(img, e[0], e[1], e[2], e[3], k < 3 ? 5.0f : 3.5f, c);
    const float dx = e[2] - e[0], dy = e[3] - e[1], len = std::sqrt(dx * dx + dy * dy);
    const float ux = dx / len, uy = dy / len;
    triangle(img, e[2] + ux * 14, e[3] + uy * 14, e[2] - uy * 7, e[3] + ux * 7, e[2] + uy * 7, e[3] - ux * 7, c);
  }
  for (int i = 0; i < 40; ++i) {  // the arc of φ, as short segments
    const float a0 = -0.25f + i * 0.025f, a1 = a0 + 0.025f;
    line(img, cx + 150 * std::cos(a0), cy + 60 * std::sin(a0), cx + 150 * std::cos(a1), cy + 60 * std::sin(a1), 2.5f,
         {90, 90, 90, 1});
  }
  // Overlay panel with text-like strokes (glyph stems and bars, 1–2 px, anti-aliased).
  fill(img, 16, 16, 400, 330, {36, 38, 46, 0.88f}, [](float x, float y) { return x >= 16 && x < 400 && y >= 16 && y < 330; });
  std::mt19937 rng(1);
  for (int row = 0; row < 14; ++row)
    for (float x = 30; x < 370; x += 7.5f) {
      if (rng() % 6 == 0) continue;  // spaces
      const float y = 32 + row * 21.0f;
      const float stem = 8 + static_cast<float>(rng() % 5);
      line(img, x, y, x + static_cast<float>(rng() % 3) - 1, y + stem, 1.3f, {230, 230, 230, 1});
      if (rng() % 2) line(img, x, y + stem / 2, x + 4, y + stem / 2, 1.1f, {230, 230, 230, 1});
    }
  return img;
}

const Image& image() {
  static const Image img = figure_like_image();
  return img;
}

void BM_EncodeStbDefaults(benchmark::State& state) {
  const Image& img = image();
  int len = 0;
  for (auto _ : state) {
    unsigned char* png = stbi_write_png_to_mem(img.rgba.data(), img.width * 4, img.width, img.height, 4, &len);
    benchmark::DoNotOptimize(png);
    std::free(png);
  }
  state.counters["bytes"] = len;
}
BENCHMARK(BM_EncodeStbDefaults)->Unit(benchmark::kMillisecond);

void BM_EncodeRotviz(benchmark::State& state) {
  const Image& img = image();
  rotviz::render::image::PngEncodeOptions options;
  options.channels = state.range(0) ? rotviz::render::image::PngChannels::rgba : rotviz::render::image::PngChannels::rgb;
  options.zlib_level = static_cast<int>(state.range(1));
  std::size_t len = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = rotviz::render::image::encode_png(img, options);
    len = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["bytes"] = static_cast<double>(len);
}
BENCHMARK(BM_EncodeRotviz)
    ->ArgNames({"rgba", "level"})
    ->Args({1, 1})->Args({0, 1})->Args({1, 2})->Args({1, 3})->Args({1, 6})
    ->Unit(benchmark::kMillisecond);

void BM_DecodeRotviz(benchmark::State& state) {
  rotviz::render::image::PngEncodeOptions options;
  options.channels = rotviz::render::image::PngChannels::rgba;
  const std::vector<std::uint8_t> png = rotviz::render::image::encode_png(image(), options);
  for (auto _ : state) benchmark::DoNotOptimize(rotviz::render::image::decode_png(png).rgba.data());
}
BENCHMARK(BM_DecodeRotviz)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
