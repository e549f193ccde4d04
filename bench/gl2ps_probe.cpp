// SPDX-License-Identifier: MIT
// The measurement behind the vector backend's library choice (docs/design/backends.md): the
// same projected scene — a scene file's figure after rotviz/render/vector/from_figure — written
// by gl2ps (its BSP sort, GL2PS_NO_OPENGL_CONTEXT + gl2psAddPolyPrimitive, text through
// gl2psTextOptColorBL) and by rotviz's own BSP + cairo, timed, to OUT_gl2ps.{pdf,svg} and
// OUT_cairo.pdf. Check the files with pdftoppm / pdffonts / pdftotext.
//   gl2ps_probe SCENE.toml OUT_PREFIX
#include <gl2ps.h>

#include <chrono>
#include <cstdio>
#include <fstream>

#include "rotviz/app/scene/scene.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/body.hpp"
#include "rotviz/render/vector/cairo_writer.hpp"
#include "rotviz/render/vector/from_figure.hpp"
#include "rotviz/render/vector/hidden_surface.hpp"

namespace vec = rotviz::render::vector;
using Clock = std::chrono::steady_clock;

static double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

static void gl2ps_write(const vec::VectorScene& scene, const char* path, GLint format, GLint root_option) {
  const rotviz::render::figure::Camera& cam = scene.camera;
  FILE* f = std::fopen(path, "wb");
  GLint viewport[4] = {0, 0, cam.width, cam.height};
  GLint state = GL2PS_OVERFLOW;
  GLint buffer = 1 << 22;
  auto vertex = [&](glm::vec3 w, glm::vec4 c) {
    const glm::vec3 p = cam.to_pixel(w);
    GL2PSvertex v;
    v.xyz[0] = p.x;
    v.xyz[1] = static_cast<float>(cam.height) - p.y;  // gl2ps: y up
    v.xyz[2] = p.z;
    for (int k = 0; k < 4; ++k) v.rgba[k] = c[k];
    return v;
  };
  while (state == GL2PS_OVERFLOW) {
    gl2psBeginPage("probe", "gl2ps_probe", viewport, format, GL2PS_BSP_SORT,
                   GL2PS_NO_OPENGL_CONTEXT | GL2PS_NO_BLENDING | root_option | GL2PS_COMPRESS, GL_RGBA, 0,
                   nullptr, 0, 0, 0, buffer, f, path);
    // gl2ps refuses blending without a GL context ("GL2PS_NO_OPENGL_CONTEXT requires option
    // GL2PS_NO_BLENDING"): D's alpha cannot be asked for.
    for (const vec::Polygon& p : scene.polygons)
      for (std::size_t i = 1; i + 1 < p.points.size(); ++i) {  // gl2ps takes triangles and quads: a fan
        GL2PSvertex v[3] = {vertex(p.points[0], p.color), vertex(p.points[i], p.color), vertex(p.points[i + 1], p.color)};
        gl2psAddPolyPrimitive(GL2PS_TRIANGLE, 3, v, 0, 0.0f, 0.0f, 0xffff, 1, 0.0f, 0, 0, 0);
      }
    for (const vec::Stroke& s : scene.strokes)
      for (std::size_t i = 0; i + 1 < s.points.size(); ++i) {
        GL2PSvertex v[2] = {vertex(s.points[i], s.color), vertex(s.points[i + 1], s.color)};
        gl2psAddPolyPrimitive(GL2PS_LINE, 2, v, 0, 0.0f, 0.0f, 0xffff, 1, s.width_px, GL2PS_LINE_CAP_ROUND,
                              GL2PS_LINE_JOIN_ROUND, 0);
      }
    for (const vec::Label& l : scene.labels) {
      GL2PSrgba c = {l.color.r, l.color.g, l.color.b, l.color.a};
      GL2PSvertex at{{l.origin.x, static_cast<float>(cam.height) - l.origin.y, 0.0f}, {0, 0, 0, 1}};
      gl2psForceRasterPos(&at);
      gl2psTextOptColorBL(l.text.c_str(), "Helvetica", static_cast<GLshort>(l.size_px), GL2PS_TEXT_BL, 0.0f, c, 0, 0);
    }
    state = gl2psEndPage();
    buffer *= 2;
  }
  std::fclose(f);
}

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: gl2ps_probe SCENE.toml OUT_PREFIX\n");
    return 2;
  }
  const rotviz::app::Scene s = rotviz::app::load_scene(argv[1]);
  const auto analysis = rotviz::core::analyze(s.rotation, s.point);
  const rotviz::render::figure::Figure fig = rotviz::render::figure::build_figure(rotviz::render::figure::figure_input(analysis, s.rotation), s.figure,
                                                                  rotviz::render::figure::make_body(s.figure.body));
  const vec::VectorScene scene = vec::vector_scene(fig);
  const std::string out = argv[2];
  std::printf("scene: %zu polygons, %zu strokes, %zu labels\n", scene.polygons.size(), scene.strokes.size(),
              scene.labels.size());
  for (auto [format, ext] : {std::pair{GL2PS_PDF, "pdf"}, std::pair{GL2PS_SVG, "svg"}})
    for (auto [root, name] : {std::pair{GL2PS_BEST_ROOT, "best_root"}, std::pair{0, "first_root"}}) {
      const auto t = Clock::now();
      const std::string path = out + "_gl2ps_" + name + "." + ext;
      gl2ps_write(scene, path.c_str(), format, root);
      std::printf("gl2ps %s (%s): %.0f ms\n", ext, name, ms_since(t));
    }
  const auto t = Clock::now();
  vec::HsrStats stats;
  vec::VectorDocument doc;
  doc.pages.push_back(vec::hidden_surface_removal(scene, &stats));
  const auto bytes = vec::write_pdf(doc);
  std::ofstream(out + "_cairo.pdf", std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                            static_cast<std::streamsize>(bytes.size()));
  std::printf("rotviz BSP + cairo pdf: %.0f ms (%zu faces in, %zu fragments out)\n", ms_since(t), stats.polygons_in,
              stats.fragments_out);
  return 0;
}
