#pragma once
/// GLSL sources embedded at build time by render/shaders/embed.cmake (one constant per file,
/// named <stem>_<extension>).

#include <string_view>

namespace rotviz::render::shaders {

extern const std::string_view mesh_vert;  ///< render/shaders/mesh.vert
extern const std::string_view mesh_frag;  ///< render/shaders/mesh.frag
extern const std::string_view imgui_vert;  ///< render/shaders/imgui.vert (render/imgui_backend.cpp)
extern const std::string_view imgui_frag;  ///< render/shaders/imgui.frag
extern const std::string_view resolve_vert;  ///< render/shaders/resolve.vert (render/renderer.cpp)
extern const std::string_view resolve_frag;  ///< render/shaders/resolve.frag

}  // namespace rotviz::render::shaders
