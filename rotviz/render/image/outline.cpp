// SPDX-License-Identifier: MIT
#include "rotviz/render/image/outline.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace rotviz::render::image {

void add_outline(Image& img, std::array<float, 3> color, float radius_px) {
  if (img.width <= 0 || img.height <= 0 || !(radius_px > 0.0f)) return;
  const int r = static_cast<int>(std::floor(radius_px));
  std::vector<std::pair<int, int>> disc;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if ((dx != 0 || dy != 0) && static_cast<float>(dx * dx + dy * dy) <= radius_px * radius_px) disc.emplace_back(dx, dy);
  const Image src = img;
  const float oc[3] = {color[0] * 255.0f, color[1] * 255.0f, color[2] * 255.0f};
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const std::uint8_t* s = src.pixel(x, y);
      unsigned m = 0;
      for (const auto& [dx, dy] : disc) {
        const int nx = x + dx, ny = y + dy;
        if (nx >= 0 && ny >= 0 && nx < img.width && ny < img.height) m = std::max<unsigned>(m, src.pixel(nx, ny)[3]);
      }
      if (m <= s[3]) continue;
      const float a = static_cast<float>(s[3]) / 255.0f, o = static_cast<float>(m - s[3]) / 255.0f;
      const float out_a = a + o * (1.0f - a);  // the pixel over its outline
      std::uint8_t* d = img.pixel(x, y);
      for (int c = 0; c < 3; ++c)
        d[c] = static_cast<std::uint8_t>(
            std::clamp(std::lround((static_cast<float>(s[c]) * a + oc[c] * o * (1.0f - a)) / out_a), 0L, 255L));
      d[3] = static_cast<std::uint8_t>(std::clamp(std::lround(out_a * 255.0f), 0L, 255L));
    }
}

}  // namespace rotviz::render::image
