// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/msaa_resolve.hpp"

#include <string>

#include "rotviz/render/gl/shaders/shaders.hpp"

namespace rotviz::render::gl {

MsaaResolve::MsaaResolve()
    : program_("resolve", shaders::pixel_rects_vert, shaders::resolve_frag),
      u_samples_(program_.uniform("u_samples")),
      u_size_(program_.uniform("u_size")) {
  glBindVertexArray(rects_vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, rects_.id());
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
}

void MsaaResolve::operator()(const gl::RenderTarget& from, GLuint to, const WindowRect& region) {
  (*this)(from, to, std::span<const WindowRect>(&region, 1));
}

void MsaaResolve::operator()(const gl::RenderTarget& from, GLuint to, std::span<const WindowRect> rects) {
  if (from.samples() != kSamples)
    throw gl::GlError("the multisampled framebuffer has " + std::to_string(from.samples()) + " samples, the resolve needs " +
                      std::to_string(kSamples));
  corners_.clear();
  for (const WindowRect& r : rects) {
    if (r.empty()) continue;
    const float x0 = static_cast<float>(r.x), y0 = static_cast<float>(r.y);
    const float x1 = static_cast<float>(r.x + r.width), y1 = static_cast<float>(r.y + r.height);
    corners_.insert(corners_.end(), {x0, y0, x1, y0, x1, y1, x0, y0, x1, y1, x0, y1});
  }
  if (corners_.empty()) return;
  glBindFramebuffer(GL_FRAMEBUFFER, to);
  glViewport(0, 0, from.width(), from.height());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_MULTISAMPLE);
  glDisable(GL_SCISSOR_TEST);
  program_.use();
  glUniform2f(u_size_, static_cast<float>(from.width()), static_cast<float>(from.height()));
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, from.color_texture());
  glUniform1i(u_samples_, 0);
  glBindVertexArray(rects_vao_.id());
  glBindBuffer(GL_ARRAY_BUFFER, rects_.id());
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(corners_.size() * sizeof(float)), corners_.data(), GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(corners_.size() / 2));
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  gl::check("resolving the multisampled framebuffer");
}

}  // namespace rotviz::render::gl
