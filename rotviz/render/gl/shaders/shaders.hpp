// SPDX-License-Identifier: MIT
#pragma once
/// GLSL sources embedded at build time by rotviz/render/gl/shaders/embed.cmake (one constant per file,
/// named <stem>_<extension>).

#include <string_view>

namespace rotviz::render::shaders {

extern const std::string_view mesh_vert;  ///< rotviz/render/gl/shaders/mesh.vert
extern const std::string_view mesh_frag;  ///< rotviz/render/gl/shaders/mesh.frag
extern const std::string_view imgui_vert;  ///< rotviz/render/gl/shaders/imgui.vert (rotviz/render/gl/imgui_backend.cpp)
extern const std::string_view imgui_frag;  ///< rotviz/render/gl/shaders/imgui.frag
extern const std::string_view resolve_vert;  ///< rotviz/render/gl/shaders/resolve.vert (rotviz/render/gl/renderer.cpp)
extern const std::string_view resolve_frag;  ///< rotviz/render/gl/shaders/resolve.frag

}  // namespace rotviz::render::shaders
