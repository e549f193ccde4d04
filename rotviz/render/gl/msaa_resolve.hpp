// SPDX-License-Identifier: MIT
#pragma once
/// The 4× MSAA resolve as a shader (shaders/resolve.frag: the mean of a pixel's samples, the
/// value glBlitFramebuffer's resolve gives — tests/render/msaa_resolve_test.cpp compares them).
/// WORKAROUND(llvmpipe, Mesa 22): not the blit. llvmpipe keeps a compiled copy of a program's
/// shaders in Mesa's disk cache, while the blitter's own resolve shader is compiled afresh by
/// every process (~45 ms of a 250 ms `rotviz render`). Needs a current GL context, like every gl:: object.

#include <span>
#include <vector>

#include "rotviz/render/gl/covered_region.hpp"
#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/gl_objects.hpp"

namespace rotviz::render::gl {

class MsaaResolve {
 public:
  static constexpr int kSamples = 4;  ///< the sample count resolve.frag averages

  MsaaResolve();
  /// Writes the mean of `from`'s samples into `region` of the framebuffer `to` (same size);
  /// leaves the rest of `to` alone. Changes the bound framebuffer, program, VAO, array buffer,
  /// scissor, depth test, blending, culling and multisampling.
  void operator()(const gl::RenderTarget& from, GLuint to, const WindowRect& region);
  /// The same for the pixels of `rects` (disjoint; covered_cells), drawn as one batch of
  /// rectangles. Leaves the scissor test off.
  void operator()(const gl::RenderTarget& from, GLuint to, std::span<const WindowRect> rects);

 private:
  gl::ShaderProgram program_;
  GLint u_samples_, u_size_;
  gl::VertexArray rects_vao_;
  gl::Buffer rects_;            // the rectangles' corners, in window pixels (shaders/pixel_rects.vert)
  std::vector<float> corners_;  // kept: no allocation per frame
};

}  // namespace rotviz::render::gl
