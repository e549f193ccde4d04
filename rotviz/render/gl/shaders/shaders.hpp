// SPDX-License-Identifier: MIT
#pragma once
/// GLSL sources embedded at build time by rotviz/render/gl/shaders/embed.cmake (one constant per file,
/// named <stem>_<extension>).

#include <string>
#include <string_view>

namespace rotviz::render::gl::shaders {

extern const std::string_view mesh_vert;  ///< rotviz/render/gl/shaders/mesh.vert
extern const std::string_view mesh_frag;  ///< rotviz/render/gl/shaders/mesh.frag (after shade_glsl)
extern const std::string_view shade_glsl;  ///< rotviz/render/gl/shaders/shade.glsl: shading shared by the mesh programs
extern const std::string_view peel_frag;  ///< rotviz/render/gl/shaders/peel.frag (after shade_glsl): one peeled layer
extern const std::string_view outline_frag;  ///< rotviz/render/gl/shaders/outline.frag (after shade_glsl): hidden lines
extern const std::string_view outline_front_frag;  ///< rotviz/render/gl/shaders/outline_front.frag (after shade_glsl)
extern const std::string_view flat_frag;  ///< rotviz/render/gl/shaders/flat.frag (after a #version line): unlit meshes
extern const std::string_view composite_frag;  ///< rotviz/render/gl/shaders/composite.frag (with resolve_vert)
extern const std::string_view imgui_vert;  ///< rotviz/render/gl/shaders/imgui.vert (rotviz/render/gl/imgui_backend.cpp)
extern const std::string_view imgui_frag;  ///< rotviz/render/gl/shaders/imgui.frag
extern const std::string_view resolve_vert;  ///< rotviz/render/gl/shaders/resolve.vert (rotviz/render/gl/renderer.cpp)
extern const std::string_view resolve_frag;  ///< rotviz/render/gl/shaders/resolve.frag
extern const std::string_view pixel_rects_vert;  ///< rotviz/render/gl/shaders/pixel_rects.vert (with resolve_frag)

/// A mesh fragment shader: `version` ("330 core", or "400 core" for gl_SampleID), shade_glsl
/// (the inputs, the lighting uniforms and shade()), then `fragment` (its own uniforms and main).
inline std::string lit_fragment(std::string_view version, std::string_view fragment) {
  std::string s = "#version ";
  s.append(version).append("\n").append(shade_glsl).append(fragment);
  return s;
}

}  // namespace rotviz::render::gl::shaders
