// SPDX-License-Identifier: MIT
#include "rotviz/render/vector/panel.hpp"

namespace rotviz::render::vector {

void add_panel(DrawList& list, const figure::Figure& fig, const figure::PanelContent& content) {
  if (!fig.panel_style || !fig.panel_reserve) return;
  figure::PanelLayout l = figure::place_panel(fig, content);
  // The box's 90 % over the page's background, blended here: the figure is framed beside the
  // panel, so nothing else lies under it, and an opaque box keeps EPS (no transparency) vector.
  if (!list.transparent_background && !l.paths.empty()) {
    glm::vec4& bg = l.paths[0].color;
    bg = glm::vec4(glm::mix(list.background, glm::vec3(bg), bg.a), 1.0f);
  }
  for (const figure::PanelPath& p : l.paths) {
    if (p.filled) {
      std::vector<glm::dvec2> ring(p.points.begin(), p.points.end());
      list.panel_items.push_back(Fill{{std::move(ring)}, p.color, 0.0f, 0});
      continue;
    }
    const std::size_t n = p.points.size();
    for (std::size_t i = 0; i + 1 < n + (p.closed ? 1 : 0); ++i)
      list.panel_items.push_back(Line{p.points[i], p.points[(i + 1) % n], p.color, p.width, p.closed || i > 0, p.closed || i + 2 < n});
  }
  const glm::vec2 centre = l.origin + 0.5f * l.size;
  list.panel_pivot = glm::vec2(centre.x > 0.5f * static_cast<float>(list.width) ? 1.0f : 0.0f,
                               centre.y > 0.5f * static_cast<float>(list.height) ? 1.0f : 0.0f);
  list.panel = content;
  list.panel_layout = std::move(l);
}

}  // namespace rotviz::render::vector
