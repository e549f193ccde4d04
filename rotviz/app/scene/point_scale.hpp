// SPDX-License-Identifier: MIT
#pragma once
/// The one quiet case of a scene's sizes that spoils a figure: a point v₀ far outside the body.
/// The camera frames everything drawn (v₀, v₁, d⁺ up to 2|v₀|), so a body much smaller than |v₀|
/// shrinks to a speck. rotviz warns and says which body.scale would fit, rather than scaling
/// the body itself: the body's size is the lecturer's choice (several figures of one lecture
/// share it), and a silent change would make one figure's body unlike the others'.

#include <optional>
#include <string>

#include "rotviz/app/scene/scene.hpp"

namespace rotviz::app {

/// Past this |v₀| / (body radius), the body spans less than about 1/20 of the figure (~35 px
/// of a 720 px high image): the warning's threshold.
inline constexpr double kFarPointRatio = 10.0;

/// The warning for `scene` when its point lies more than kFarPointRatio body radii from C (the
/// body's radius: its farthest vertex, times body.scale), naming `point_source` ("--point",
/// "point") and the body.scale that would put v₀ at the body's surface; else nullopt. Nothing
/// when the body is not drawn.
std::optional<std::string> far_point_warning(const Scene& scene, const std::string& point_source);

}  // namespace rotviz::app
