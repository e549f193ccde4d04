// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/msaa_resolve.hpp"

#include <string>

#include "rotviz/render/gl/shaders/shaders.hpp"

namespace rotviz::render::gl {

MsaaResolve::MsaaResolve()
    : program_("resolve", shaders::resolve_vert, shaders::resolve_frag), u_samples_(program_.uniform("u_samples")) {}

void MsaaResolve::operator()(const gl::RenderTarget& from, GLuint to, const WindowRect& region) {
  if (from.samples() != kSamples)
    throw gl::GlError("the multisampled framebuffer has " + std::to_string(from.samples()) + " samples, the resolve needs " +
                      std::to_string(kSamples));
  if (region.empty()) return;
  glBindFramebuffer(GL_FRAMEBUFFER, to);
  glViewport(0, 0, from.width(), from.height());
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glDisable(GL_MULTISAMPLE);
  glEnable(GL_SCISSOR_TEST);
  glScissor(region.x, region.y, region.width, region.height);
  program_.use();
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, from.color_texture());
  glUniform1i(u_samples_, 0);
  glBindVertexArray(no_attributes_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0);
  glDisable(GL_SCISSOR_TEST);
  gl::check("resolving the multisampled framebuffer");
}

}  // namespace rotviz::render::gl
