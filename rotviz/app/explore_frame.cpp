// SPDX-License-Identifier: MIT
// One explorer view drawn through the renderer's top-level entry points (Renderer + Overlay).
#include "rotviz/app/explore_frame.hpp"

#include "rotviz/app/animation.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/alt_text.hpp"
#include "rotviz/render/gl/overlay.hpp"
#include "rotviz/render/gl/renderer.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/version.hpp"

namespace rotviz::app {

struct ExploreFrameRenderer::Impl {
  render::Renderer renderer;
  render::Overlay overlay;  // after the renderer: its GL objects go before the context
};

ExploreFrameRenderer::ExploreFrameRenderer() : impl_(std::make_unique<Impl>()) {}
ExploreFrameRenderer::~ExploreFrameRenderer() = default;

render::Image ExploreFrameRenderer::draw(const ExploreState& state) {
  const Scene& s = state.scene;
  const auto analysis = core::analyze(s.rotation, s.point);
  if (!state.t) return impl_->renderer.render(analysis, s.figure, s.rotation, impl_->overlay.pass(analysis, s.figure));
  // A frame of the path, as rotviz/app/animate_command.cpp draws one.
  double angle_t = 0;
  const Eigen::Matrix3d pose = explore_pose(state, &angle_t);
  render::FigureInput input = render::figure_input(analysis, pose);
  input.motion = render::FigureMotion{static_cast<float>(angle_t), std::nullopt, ""};
  render::PanelExtras extras;
  if (s.animation.compare) {  // the scene's path comparison: the other path's body at the same t
    ExploreState other = state;
    other.path = state.path == AnimationPath::geodesic ? AnimationPath::cayley : AnimationPath::geodesic;
    double other_angle = 0;
    input.motion->compare_pose = render::to_glm(explore_pose(other, &other_angle));
    input.motion->compare_name = path_title(other.path);
    extras.compare_name = input.motion->compare_name;
    extras.compare_angle_rad = other_angle;
  }
  extras.t = *state.t;
  extras.angle_t_rad = angle_t;
  extras.path_name = path_title(state.path);
  extras.pose = pose;
  extras.progress = *state.t;
  return impl_->renderer.render(input, s.figure, impl_->overlay.pass(analysis, s.figure, extras));
}

std::vector<std::uint8_t> ExploreFrameRenderer::png(const ExploreState& state) {
  const render::Image image = draw(state);
  render::PngEncodeOptions png;
  png.channels = state.scene.figure.style.transparent_background ? render::PngChannels::rgba : render::PngChannels::rgb;
  // The alt text (rotviz/render/figure/alt_text.hpp): the view as a still, or a frame of the path.
  const Scene& s = state.scene;
  const auto analysis = core::analyze(s.rotation, s.point);
  std::string alt;
  if (state.t) {
    render::AnimationAltText path;
    path.path = path_title(state.path);
    render::PanelExtras at;
    at.t = *state.t;
    double angle_t = 0;
    explore_pose(state, &angle_t);
    at.angle_t_rad = angle_t;
    alt = render::frame_alt_text(analysis, s.figure, path, at);
  } else {
    alt = render::figure_alt_text(analysis, s.figure);
  }
  png.text = {{"Software", std::string("rotviz ") + kVersion}, {"Description", alt},
              {"rotviz:scene", explore_scene_toml(state)}};
  return render::encode_png(image, png);
}

}  // namespace rotviz::app
