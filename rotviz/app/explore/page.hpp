// SPDX-License-Identifier: MIT
#pragma once
/// The explorer's page, rotviz/app/explore/page.html, embedded at build time by
/// rotviz/app/explore/embed_page.cmake: one HTML file with its CSS and JavaScript, no external URL.
/// The same file serves `rotviz explore` (it talks to the endpoints) and the static export
/// (`--export DIR`: it finds the frames' data in a <script id="rotviz-export"> block).

#include <string_view>

namespace rotviz::app {

extern const std::string_view kExplorePage;

}  // namespace rotviz::app
