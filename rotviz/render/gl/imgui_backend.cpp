// SPDX-License-Identifier: MIT
#include "rotviz/render/gl/imgui_backend.hpp"

#include <cstddef>
#include <cstdint>

#include <imgui.h>

#include "rotviz/render/gl/gl.hpp"
#include "rotviz/render/gl/gl_objects.hpp"
#include "rotviz/render/gl/shaders/shaders.hpp"

namespace rotviz::render::gl {

static_assert(sizeof(ImDrawIdx) == 2 || sizeof(ImDrawIdx) == 4, "ImDrawIdx is 16 or 32 bits");

struct ImGuiGlRenderer::Gl {
  gl::ShaderProgram program{"imgui", shaders::imgui_vert, shaders::imgui_frag};
  GLint u_projection = program.uniform("u_projection");
  GLint u_atlas = program.uniform("u_atlas");
  gl::VertexArray vao;
  gl::Buffer vbo, ibo;
  std::size_t vbo_bytes = 0, ibo_bytes = 0;
  gl::Texture atlas;
};

ImGuiGlRenderer::ImGuiGlRenderer() : gl_(std::make_unique<Gl>()) {
  glBindVertexArray(gl_->vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, gl_->vbo.id());
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gl_->ibo.id());
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glEnableVertexAttribArray(2);
  const auto stride = static_cast<GLsizei>(sizeof(ImDrawVert));
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, pos)));
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, uv)));
  glVertexAttribPointer(2, 4, GL_UNSIGNED_BYTE, GL_TRUE, stride, reinterpret_cast<void*>(offsetof(ImDrawVert, col)));
  glBindVertexArray(0);
  gl::check("creating the ImGui vertex array");
}

ImGuiGlRenderer::~ImGuiGlRenderer() = default;

void* ImGuiGlRenderer::upload_atlas(const unsigned char* alpha8, int width, int height) {
  gl_->atlas = gl::Texture{};  // a fresh name: the old texture is deleted
  glBindTexture(GL_TEXTURE_2D, gl_->atlas.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ROW_LENGTH, 0);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, width, height, 0, GL_RED, GL_UNSIGNED_BYTE, alpha8);
  glBindTexture(GL_TEXTURE_2D, 0);
  gl::check("uploading the font atlas");
  return reinterpret_cast<void*>(static_cast<std::uintptr_t>(gl_->atlas.id()));
}

namespace {

/// The state ImGui's lists are drawn in, and the projection: ImGui pixels (x right, y down,
/// from DisplayPos) → clip space.
void set_state(const ImDrawData& data, int fb_width, int fb_height, GLint u_projection, GLint u_atlas) {
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_FUNC_ADD);
  glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA);  // the shader premultiplies
  glEnable(GL_SCISSOR_TEST);
  glViewport(0, 0, fb_width, fb_height);
  const float l = data.DisplayPos.x, r = data.DisplayPos.x + data.DisplaySize.x;
  const float t = data.DisplayPos.y, b = data.DisplayPos.y + data.DisplaySize.y;
  const float projection[16] = {2.0f / (r - l),    0, 0, 0, 0, 2.0f / (t - b), 0, 0, 0, 0, -1, 0,
                                (r + l) / (l - r), (t + b) / (b - t), 0, 1};
  glUniformMatrix4fv(u_projection, 1, GL_FALSE, projection);
  glUniform1i(u_atlas, 0);
  glActiveTexture(GL_TEXTURE0);
}

/// Each command of `list`: its clip rectangle as the scissor (GL's origin is the bottom-left
/// corner), its texture, its triangles.
void draw_commands(const ImDrawList& list, const ImDrawData& data, int fb_height) {
  const GLenum index_type = sizeof(ImDrawIdx) == 2 ? GL_UNSIGNED_SHORT : GL_UNSIGNED_INT;
  const ImVec2 clip_off = data.DisplayPos, clip_scale = data.FramebufferScale;
  for (int c = 0; c < list.CmdBuffer.Size; ++c) {
    const ImDrawCmd& cmd = list.CmdBuffer[c];
    if (cmd.UserCallback != nullptr) continue;  // rotviz registers none
    const float x0 = (cmd.ClipRect.x - clip_off.x) * clip_scale.x, y0 = (cmd.ClipRect.y - clip_off.y) * clip_scale.y;
    const float x1 = (cmd.ClipRect.z - clip_off.x) * clip_scale.x, y1 = (cmd.ClipRect.w - clip_off.y) * clip_scale.y;
    if (x1 <= x0 || y1 <= y0) continue;
    glScissor(static_cast<GLint>(x0), static_cast<GLint>(static_cast<float>(fb_height) - y1),
              static_cast<GLsizei>(x1 - x0), static_cast<GLsizei>(y1 - y0));
    glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(cmd.GetTexID())));
    glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(cmd.ElemCount), index_type,
                             reinterpret_cast<void*>(static_cast<std::uintptr_t>(cmd.IdxOffset) * sizeof(ImDrawIdx)),
                             static_cast<GLint>(cmd.VtxOffset));
  }
}

}  // namespace

/// `list`'s vertices and indices into the bound buffers: grow-only, one allocation for the run,
/// sub-data uploads after that.
void ImGuiGlRenderer::upload(const ImDrawList& list) {
  const std::size_t vbytes = static_cast<std::size_t>(list.VtxBuffer.Size) * sizeof(ImDrawVert);
  const std::size_t ibytes = static_cast<std::size_t>(list.IdxBuffer.Size) * sizeof(ImDrawIdx);
  if (vbytes > gl_->vbo_bytes) {
    gl_->vbo_bytes = vbytes * 2;
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(gl_->vbo_bytes), nullptr, GL_STREAM_DRAW);
  }
  if (ibytes > gl_->ibo_bytes) {
    gl_->ibo_bytes = ibytes * 2;
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(gl_->ibo_bytes), nullptr, GL_STREAM_DRAW);
  }
  glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(vbytes), list.VtxBuffer.Data);
  glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(ibytes), list.IdxBuffer.Data);
}

void ImGuiGlRenderer::render(const ImDrawData& data, int fb_width, int fb_height) {
  if (data.CmdListsCount == 0 || fb_width <= 0 || fb_height <= 0) return;
  gl_->program.use();
  set_state(data, fb_width, fb_height, gl_->u_projection, gl_->u_atlas);
  glBindVertexArray(gl_->vao.id());
  glBindBuffer(GL_ARRAY_BUFFER, gl_->vbo.id());
  for (int n = 0; n < data.CmdListsCount; ++n) {
    upload(*data.CmdLists[n]);
    draw_commands(*data.CmdLists[n], data, fb_height);
  }
  glDisable(GL_SCISSOR_TEST);
  glBindVertexArray(0);
  glBindTexture(GL_TEXTURE_2D, 0);
  gl::check("drawing the ImGui overlay");
}

}  // namespace rotviz::render::gl
