// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/drawn_line_contrast.hpp"

#include <cstdint>

#include "rotviz/render/gl/gl.hpp"

namespace rotviz::render::gl {

std::vector<figure::ElementLayoutReport> drawn_line_contrast(const OverlayFrame& frame) {
  const int w = frame.width, h = frame.height;
  std::vector<std::uint8_t> px(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  // GL's rows run bottom-up; the figure's pixels top-down. The framebuffer is premultiplied.
  const figure::PixelAt at = [&](int x, int y) {
    const std::uint8_t* p = px.data() + (static_cast<std::size_t>(h - 1 - y) * static_cast<std::size_t>(w) + x) * 4;
    return glm::vec4(p[0], p[1], p[2], p[3]) / 255.0f;
  };
  return figure::measure_line_contrast(frame.figure, at);
}

}  // namespace rotviz::render::gl
