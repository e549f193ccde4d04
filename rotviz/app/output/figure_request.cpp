// SPDX-License-Identifier: MIT
#include "rotviz/app/output/figure_request.hpp"

#include "rotviz/app/scene/animation.hpp"
#include "rotviz/core/path.hpp"
#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/label_layout.hpp"

namespace rotviz::app {
namespace {

/// The parameter of a path comparison's still: half way, where the two bodies are far apart (at
/// t = 1 both are at A, and there is nothing to compare).
constexpr double kComparisonStillT = 0.5;

/// `r` as the view at t = kComparisonStillT along the scene's path with the other path's body
/// beside it, as `animate` draws that moment. Without a Cayley path (a half turn) it stays at A.
void show_both_paths(FigureRequest& r, const Scene& scene) {
  const auto cayley = core::CayleyLinearPath::from_rotation(scene.rotation);
  if (!cayley) return;
  const core::GeodesicPath geodesic(scene.rotation);
  const double t = kComparisonStillT;
  const bool on_geodesic = scene.animation.path == AnimationPath::geodesic;
  const Eigen::Matrix3d pose = on_geodesic ? geodesic.at(t) : cayley->at(t);
  const Eigen::Matrix3d other = on_geodesic ? cayley->at(t) : geodesic.at(t);
  const double angle = on_geodesic ? geodesic.angle_at(t) : cayley->angle_at(t);
  const AnimationPath other_path = on_geodesic ? AnimationPath::cayley : AnimationPath::geodesic;
  r.input = render::figure::figure_input(r.analysis, pose);
  r.input.motion = render::figure::FigureMotion{static_cast<float>(angle), render::figure::to_glm(other), path_title(other_path)};
  r.extras.t = t;
  r.extras.angle_t_rad = angle;
  r.extras.path_name = path_title(scene.animation.path);
  r.extras.pose = pose;
  r.extras.progress = t;
  r.extras.compare_name = path_title(other_path);
  r.extras.compare_angle_rad = on_geodesic ? cayley->angle_at(t) : geodesic.angle_at(t);
  render::figure::AnimationAltText about;
  about.path = r.extras.path_name;
  r.animation = about;
}

}  // namespace

FigureRequest still_request(const Scene& scene, const std::string& flags, OutputFormat format) {
  FigureRequest r;
  r.analysis = core::analyze(scene.rotation, scene.point);
  r.input = render::figure::figure_input(r.analysis, scene.rotation);
  r.options = scene.figure;
  r.format = format;
  r.title = scene.name;
  r.record.scene_text = scene.source_text;
  r.record.flags = flags;
  if (scene.animation.compare) show_both_paths(r, scene);
  return r;
}

std::string request_alt_text(const FigureRequest& r, const render::figure::DrawnFigure& drawn) {
  if (r.animation) return render::figure::frame_alt_text(r.analysis, r.options, *r.animation, r.extras, drawn);
  return render::figure::figure_alt_text(r.analysis, r.options, drawn);
}

render::figure::DrawnFigure drawn_figure(const FigureRequest& r) {
  const render::figure::Figure figure = render::figure::build_figure(r.input, r.options, render::figure::make_body(r.options.body));
  return render::figure::drawn_figure(figure, render::figure::lay_out_labels(figure));
}

std::string request_alt_text(const FigureRequest& r) { return request_alt_text(r, drawn_figure(r)); }

}  // namespace rotviz::app
