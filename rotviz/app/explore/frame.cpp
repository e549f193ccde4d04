// SPDX-License-Identifier: MIT
// One explorer view as a FigureRequest, written through rotviz/app/output/write_figure.hpp.
#include "rotviz/app/explore/frame.hpp"

#include "rotviz/app/output/write_figure.hpp"
#include "rotviz/app/scene/animation.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/eigen_glm.hpp"

namespace rotviz::app {

FigureRequest explore_figure(const ExploreState& state, OutputFormat format) {
  const Scene& s = state.scene;
  FigureRequest r = still_request(s, "", format);
  r.record.scene_text = explore_scene_toml(state);
  if (!state.t) return r;
  // A frame of the path at t: the motion and the panel's extras of `rotviz animate`'s frames.
  double angle_t = 0;
  const Eigen::Matrix3d pose = explore_pose(state, &angle_t);
  r.input = render::figure::figure_input(r.analysis, pose);
  r.input.motion = render::figure::FigureMotion{static_cast<float>(angle_t), std::nullopt, ""};
  if (s.animation.compare) {  // the scene's path comparison: the other path's body at the same t
    ExploreState other = state;
    other.path = state.path == AnimationPath::geodesic ? AnimationPath::cayley : AnimationPath::geodesic;
    double other_angle = 0;
    r.input.motion->compare_pose = render::figure::to_glm(explore_pose(other, &other_angle));
    r.input.motion->compare_name = path_title(other.path);
    r.extras.compare_name = r.input.motion->compare_name;
    r.extras.compare_angle_rad = other_angle;
  }
  r.extras.t = *state.t;
  r.extras.angle_t_rad = angle_t;
  r.extras.path_name = path_title(state.path);
  r.extras.pose = pose;
  r.extras.progress = *state.t;
  render::figure::AnimationAltText path;
  path.path = r.extras.path_name;
  r.animation = path;
  return r;
}

std::vector<std::uint8_t> explore_pdf(const ExploreState& state) { return figure_bytes(explore_figure(state, OutputFormat::pdf)); }

std::vector<std::uint8_t> explore_svg(const ExploreState& state) { return figure_bytes(explore_figure(state, OutputFormat::svg)); }

ExploreFrameRenderer::ExploreFrameRenderer() { start_gl(); }

render::image::Image ExploreFrameRenderer::draw(const ExploreState& state) { return draw_figure(explore_figure(state)); }

std::vector<std::uint8_t> ExploreFrameRenderer::png(const ExploreState& state, std::string* alt_text) {
  return figure_bytes(explore_figure(state), alt_text);
}

}  // namespace rotviz::app
