// SPDX-License-Identifier: MIT
#pragma once
/// Which parts of a body's outline a body surface hides, decided exactly on the CPU from the
/// figure model (rotviz/render/figure/hidden_lines.hpp, the rule the vector backend applies),
/// so that the raster backend draws plain tubes with the visible and the hidden pens instead of
/// reading the body surfaces' depth per sample in a shader (shaders/outline.frag).
///
/// Every Surface triangle (opaque or translucent) is an occluder. Each straight piece of an
/// outline is cut where it crosses a triangle's projected edges or passes through one; a part
/// lying behind one by more than twice its pen's width is hidden — the vector backend's rule and
/// tolerance, so the PNG and the PDF hide the same parts. Its hidden pen is laid onto the plane of the surface
/// that hides it (along the view rays: the same pixels), a hair in front of it, so that it is
/// drawn over that surface and under anything in front of it, as the shader drew it.

#include <vector>

#include <glm/glm.hpp>

#include "rotviz/render/figure/figure.hpp"
#include "rotviz/render/figure/hidden_lines.hpp"

namespace rotviz::render::gl {

/// The hidden-line shader's tolerance (window depth): twice the widest outline pen's radius (an
/// edge lying on its face is in front of it by up to its tube's radius).
float outline_depth_bias(const figure::Figure& figure);

class OutlineVisibility {
 public:
  /// From every Surface of `figure` (opaque or translucent) and its camera.
  explicit OutlineVisibility(const figure::Figure& figure);
  /// False when a body vertex lies behind the eye (window space does not hold it): the
  /// caller then leaves the outlines to the per-sample shader.
  bool usable() const { return usable_; }

  /// A part of a world segment: its ends and the plane of the surface hiding it (−1: seen).
  /// Coplanar triangles (a face's two) share a plane, so a part runs across them whole.
  struct Part {
    glm::vec3 a, b;
    int plane = -1;
  };
  /// a–b, stroked `width` wide (world), in parts, in order from a.
  std::vector<Part> split(glm::vec3 a, glm::vec3 b, float width) const;
  /// `world` moved along its view ray onto plane `plane`, a hair towards the eye.
  glm::vec3 onto(int plane, glm::vec3 world) const;

 private:
  const figure::Camera& camera_;
  glm::mat4 view_projection_;
  bool usable_ = true;
  std::vector<figure::LineOccluder> occluders_;
  std::vector<int> plane_of_;  ///< per occluder: its index in planes_
  struct WorldPlane {
    glm::vec3 n;
    float d;
  };
  std::vector<WorldPlane> planes_;
};

}  // namespace rotviz::render::gl
