// SPDX-License-Identifier: MIT
#pragma once
/// The names of the figure options' enums (figure_options.hpp), one table each: the scene file,
/// the flags (--theme, --projection, --body), the explorer's requests and the TOML it writes all
/// read and write them here (rotviz/text/name_table.hpp). Apart from figure_options.hpp so that
/// the backends, which never spell a name, do not depend on them.

#include "rotviz/render/figure/figure_options.hpp"
#include "rotviz/text/name_table.hpp"

namespace rotviz::render::figure {

/// [style] theme, --theme.
inline constexpr text::Named<Theme> kThemeNames[] = {{"light", Theme::light}, {"dark", Theme::dark}};
/// [camera] projection, --projection.
inline constexpr text::Named<Projection> kProjectionNames[] = {{"orthographic", Projection::orthographic},
                                                                {"perspective", Projection::perspective}};
/// [body] kind, --body (a mesh is named by body.mesh, not by a kind).
inline constexpr text::Named<BodyKind> kBodyKindNames[] = {{"standard", BodyKind::standard},
                                                           {"reference_box", BodyKind::reference_box}};
/// [overlay] corner.
inline constexpr text::Named<Corner> kCornerNames[] = {{"top-left", Corner::top_left},
                                                       {"top-right", Corner::top_right},
                                                       {"bottom-left", Corner::bottom_left},
                                                       {"bottom-right", Corner::bottom_right}};

}  // namespace rotviz::render::figure
