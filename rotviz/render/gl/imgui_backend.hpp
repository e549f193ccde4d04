// SPDX-License-Identifier: MIT
#pragma once
/// A minimal OpenGL 3.3 core renderer for Dear ImGui's ImDrawData: one shader, one vertex
/// array with one VBO and one IBO (reused and grown across frames), a scissor rectangle per
/// draw command, and the font atlas as a single-channel texture.
///
/// WORKAROUND(imgui 1.86, OSMesa): not Debian's imgui_impl_opengl3, whose built-in loader
/// dlopens libGL and fails under OSMesa ("Failed to initialize OpenGL loader!",
/// shared/DESIGN.md). This one calls GL through rotviz/render/gl/gl.hpp like the rest of render/.
///
/// Expects the state the Renderer leaves for an overlay pass (rotviz/render/gl/renderer.hpp: the
/// single-sample framebuffer bound, premultiplied blending); sets what it needs itself (program,
/// blending, scissor, no depth test, no culling) and leaves the scissor test off.
/// Construct and destroy with the GL context current.

#include <memory>

struct ImDrawData;
struct ImDrawList;

namespace rotviz::render::gl {

class ImGuiGlRenderer {
 public:
  ImGuiGlRenderer();  ///< compiles the shader; throws gl::GlError with the info log
  ~ImGuiGlRenderer();
  ImGuiGlRenderer(const ImGuiGlRenderer&) = delete;
  ImGuiGlRenderer& operator=(const ImGuiGlRenderer&) = delete;

  /// Uploads a coverage-only atlas (ImFontAtlas::GetTexDataAsAlpha8), replacing the previous
  /// one. Returns the value to store in ImFontAtlas::TexID.
  void* upload_atlas(const unsigned char* alpha8, int width, int height);

  /// Draws `data` into the bound framebuffer of `fb_width` × `fb_height` pixels (ImGui's
  /// DisplaySize, y down from the top).
  void render(const ImDrawData& data, int fb_width, int fb_height);

 private:
  void upload(const ImDrawList& list);
  struct Gl;
  std::unique_ptr<Gl> gl_;
};

}  // namespace rotviz::render::gl
