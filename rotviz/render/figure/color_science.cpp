// SPDX-License-Identifier: MIT
#include "rotviz/render/figure/color_science.hpp"

#include <algorithm>
#include <cmath>

#include "rotviz/render/figure/layout.hpp"

namespace rotviz::render::figure {

namespace {

constexpr double kPi = 3.14159265358979323846;
double to_linear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double to_display(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}
double deg(double rad) { return rad * 180.0 / kPi; }
double rad(double deg) { return deg * kPi / 180.0; }

}  // namespace

Lab srgb_to_lab(glm::vec3 c) {
  const double r = to_linear(c.r), g = to_linear(c.g), b = to_linear(c.b);
  // IEC 61966-2-1 primaries, D65 white (Xn, Yn, Zn) = (0.95047, 1, 1.08883).
  const double X = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
  const double Y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
  const double Z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
  auto f = [](double t) { return t > 216.0 / 24389.0 ? std::cbrt(t) : (24389.0 / 27.0 * t + 16.0) / 116.0; };
  return {116.0 * f(Y) - 16.0, 500.0 * (f(X) - f(Y)), 200.0 * (f(Y) - f(Z))};
}

double ciede2000(const Lab& x, const Lab& y) {
  // Sharma et al. (2005), eqs. (2)–(22).
  const double C1 = std::hypot(x.a, x.b), C2 = std::hypot(y.a, y.b);
  const double Cm = 0.5 * (C1 + C2), Cm7 = std::pow(Cm, 7.0);
  const double G = 0.5 * (1.0 - std::sqrt(Cm7 / (Cm7 + std::pow(25.0, 7.0))));
  const double a1 = (1.0 + G) * x.a, a2 = (1.0 + G) * y.a;
  const double c1 = std::hypot(a1, x.b), c2 = std::hypot(a2, y.b);
  auto hue = [](double b, double a) {
    if (a == 0.0 && b == 0.0) return 0.0;
    const double h = deg(std::atan2(b, a));
    return h < 0.0 ? h + 360.0 : h;
  };
  const double h1 = hue(x.b, a1), h2 = hue(y.b, a2);
  const double dL = y.L - x.L, dC = c2 - c1;
  double dh = 0.0;
  if (c1 * c2 != 0.0) {
    dh = h2 - h1;
    if (dh > 180.0) dh -= 360.0;
    else if (dh < -180.0) dh += 360.0;
  }
  const double dH = 2.0 * std::sqrt(c1 * c2) * std::sin(rad(0.5 * dh));
  const double Lm = 0.5 * (x.L + y.L), cm = 0.5 * (c1 + c2);
  double hm = h1 + h2;
  if (c1 * c2 != 0.0) {
    if (std::abs(h1 - h2) <= 180.0) hm = 0.5 * (h1 + h2);
    else hm = h1 + h2 < 360.0 ? 0.5 * (h1 + h2 + 360.0) : 0.5 * (h1 + h2 - 360.0);
  }
  const double T = 1.0 - 0.17 * std::cos(rad(hm - 30.0)) + 0.24 * std::cos(rad(2.0 * hm)) +
                   0.32 * std::cos(rad(3.0 * hm + 6.0)) - 0.20 * std::cos(rad(4.0 * hm - 63.0));
  const double dTheta = 30.0 * std::exp(-std::pow((hm - 275.0) / 25.0, 2.0));
  const double cm7 = std::pow(cm, 7.0);
  const double Rc = 2.0 * std::sqrt(cm7 / (cm7 + std::pow(25.0, 7.0)));
  const double Lm50 = (Lm - 50.0) * (Lm - 50.0);
  const double Sl = 1.0 + 0.015 * Lm50 / std::sqrt(20.0 + Lm50);
  const double Sc = 1.0 + 0.045 * cm, Sh = 1.0 + 0.015 * cm * T;
  const double Rt = -std::sin(rad(2.0 * dTheta)) * Rc;
  const double l = dL / Sl, c = dC / Sc, h = dH / Sh;
  return std::sqrt(l * l + c * c + h * h + Rt * c * h);
}

double ciede2000(glm::vec3 x, glm::vec3 y) { return ciede2000(srgb_to_lab(x), srgb_to_lab(y)); }

glm::vec3 simulate_color_vision(glm::vec3 c, ColorVision kind) {
  // Machado et al. (2009), Table of simulation matrices, severity 1.0 (rows: R', G', B').
  static const double kProtan[3][3] = {
      {0.152286, 1.052583, -0.204868}, {0.114503, 0.786281, 0.099216}, {-0.003882, -0.048116, 1.051998}};
  static const double kDeutan[3][3] = {
      {0.367322, 0.860646, -0.227968}, {0.280085, 0.672501, 0.047413}, {-0.011820, 0.042940, 0.968881}};
  static const double kTritan[3][3] = {
      {1.255528, -0.076749, -0.178779}, {-0.078411, 0.930809, 0.147602}, {0.004733, 0.691367, 0.303900}};
  const auto& m = kind == ColorVision::protanopia ? kProtan : kind == ColorVision::deuteranopia ? kDeutan : kTritan;
  const double v[3] = {to_linear(c.r), to_linear(c.g), to_linear(c.b)};
  glm::vec3 out;
  for (int i = 0; i < 3; ++i)
    out[i] = static_cast<float>(to_display(m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2]));
  return out;
}

glm::vec3 readable_ink(glm::vec3 color, glm::vec3 background, double min_ratio) {
  if (contrast_ratio(color, background) >= min_ratio) return color;
  // Towards black on a light background, towards white on a dark one, mixed in linear light
  // (the hue stays; only lightness and some chroma change): bisect the smallest mix that works.
  const bool light = relative_luminance(background) > 0.18;
  const glm::vec3 target = light ? glm::vec3(0.0f) : glm::vec3(1.0f);
  auto lin = [](glm::vec3 c) { return glm::vec3(to_linear(c.r), to_linear(c.g), to_linear(c.b)); };
  auto disp = [](glm::vec3 c) {
    return glm::vec3(to_display(c.r), to_display(c.g), to_display(c.b));
  };
  const glm::vec3 a = lin(color), b = lin(target);
  float lo = 0.0f, hi = 1.0f;
  for (int i = 0; i < 30; ++i) {
    const float mid = 0.5f * (lo + hi);
    (contrast_ratio(disp(glm::mix(a, b, mid)), background) >= min_ratio ? hi : lo) = mid;
  }
  return disp(glm::mix(a, b, hi));
}

}  // namespace rotviz::render::figure
