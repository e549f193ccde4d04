// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/lighting.hpp"

#include <algorithm>

namespace rotviz::render::figure {

glm::vec3 light_direction(const Camera& cam) {
  static const glm::vec3 in_camera = [] {
    const glm::vec3 l = glm::normalize(glm::vec3(0.8f, -0.3f, 0.6f));
    const glm::vec3 e = view_direction(20.0, 15.0);
    const glm::vec3 r = glm::normalize(glm::cross(glm::vec3(0, 0, 1), e));
    const glm::vec3 u = glm::cross(e, r);
    return glm::vec3(glm::dot(l, r), glm::dot(l, u), glm::dot(l, e));
  }();
  return glm::normalize(in_camera.x * cam.right + in_camera.y * cam.up + in_camera.z * cam.to_eye);
}

glm::vec3 eye_facing_shade(const Camera& cam, glm::vec3 at, glm::vec3 color) {
  const glm::vec3 l = light_direction(cam);
  const glm::vec3 e = cam.perspective ? glm::normalize(cam.eye - at) : cam.to_eye;
  const float lambert = std::max(glm::dot(e, l), 0.0f);
  const float x = std::max(glm::dot(e, glm::normalize(l + e)), 0.0f);
  const float x2 = x * x, x4 = x2 * x2, x8 = x4 * x4, x16 = x8 * x8;  // x^48, as the shader squares it
  const float spec = kSpecular * x16 * x16 * x16;
  return glm::clamp(color * (kAmbient + kDiffuse * lambert) + glm::vec3(spec), 0.0f, 1.0f);
}

}  // namespace rotviz::render::figure
