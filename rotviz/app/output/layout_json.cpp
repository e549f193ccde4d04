// SPDX-License-Identifier: MIT
#include "rotviz/app/output/layout_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

namespace rotviz::app {

namespace {

using json = nlohmann::ordered_json;

/// A box in whole pixels, rounded outwards (x1, y1 exclusive).
json box(const render::figure::Rect& r) {
  return json::array({static_cast<int>(std::floor(r.min.x)), static_cast<int>(std::floor(r.min.y)),
                      static_cast<int>(std::ceil(r.max.x)), static_cast<int>(std::ceil(r.max.y))});
}
/// A pixel position to two decimals.
double px(float v) { return std::round(static_cast<double>(v) * 100.0) / 100.0; }

/// Contrast to two decimals: a ratio, not a measurement to seven digits.
double two_decimals(double v) { return std::round(v * 100.0) / 100.0; }

}  // namespace

std::string layout_json(const render::figure::LayoutReport& r) {
  json out;
  out["width"] = r.width;
  out["height"] = r.height;
  out["content_box"] = box(r.content_box);
  out["panel"] = r.panel ? json{{"box", box(*r.panel)}} : json(nullptr);
  json labels = json::array();
  for (const render::figure::LabelLayoutReport& l : r.labels) {
    json e;
    e["text"] = l.text;
    e["element"] = std::string(render::figure::element_name(l.element));
    e["box"] = l.drawn && !l.box.empty() ? box(l.box) : json(nullptr);
    e["anchor"] = json::array({px(l.anchor.x), px(l.anchor.y)});
    e["anchor_visible"] = l.anchor_visible;
    e["drawn"] = l.drawn;
    e["reason"] = l.reason.empty() ? json(nullptr) : json(l.reason);
    e["leader"] = l.leader ? json{{"from", json::array({px(l.leader->a.x), px(l.leader->a.y)})},
                                  {"to", json::array({px(l.leader->b.x), px(l.leader->b.y)})},
                                  {"length", px(glm::length(l.leader->b - l.leader->a))}}
                           : json(nullptr);
    e["contrast"] = l.contrast ? json(two_decimals(*l.contrast)) : json(nullptr);
    labels.push_back(std::move(e));
  }
  out["labels"] = std::move(labels);
  json elements = json::array();
  for (const render::figure::ElementLayoutReport& e : r.elements)
    elements.push_back({{"element", std::string(render::figure::element_name(e.element))},
                        {"drawn", e.drawn},
                        {"contrast", e.contrast ? json(two_decimals(*e.contrast)) : json(nullptr)}});
  out["elements"] = std::move(elements);
  return out.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace rotviz::app
