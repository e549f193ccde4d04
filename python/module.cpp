// SPDX-License-Identifier: MIT
// rotviz._rotviz: the C++ half of the Python module (python/rotviz/__init__.py is the other).
// analyze, render and animate run the CLI's own code — rotviz/app's flag parsing, scene reading,
// checks, drawing and PNG encoding — so results, pixels and one-line messages are the CLI's.
// Figures go through rotviz/app/output/write_figure.hpp, as the CLI's: one GL context per process; the
// GIL is released while drawing.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <mutex>
#include <nlohmann/json.hpp>

#include "rotviz/app/output/figure_request.hpp"
#include "rotviz/app/output/provenance.hpp"
#include "rotviz/app/output/write_figure.hpp"
#include "rotviz/app/analyze/command.hpp"
#include "rotviz/app/cli/commands.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/flags/figure.hpp"
#include "rotviz/app/flags/recorded.hpp"
#include "rotviz/app/scene/scene.hpp"
#include "rotviz/app/output/format.hpp"
#include "rotviz/app/golden/tolerance_flags.hpp"
#include "rotviz/core/analysis.hpp"
#include "rotviz/render/figure/label_font.hpp"
#include "rotviz/render/gl/font.hpp"
#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/image_rms.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/version.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;
using namespace rotviz;

namespace {

/// JSON → Python: null, bool, int, float, str, list, dict (in the JSON's key order). A NaN or an
/// infinity becomes None, as `rotviz analyze --json` prints it (JSON has neither).
py::object to_python(const nlohmann::ordered_json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: {
      const double v = j.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case nlohmann::json::value_t::string: return py::str(j.get<std::string>());
    case nlohmann::json::value_t::array: {
      py::list list;
      for (const auto& e : j) list.append(to_python(e));
      return list;
    }
    case nlohmann::json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    default: throw std::logic_error("unexpected JSON value");
  }
}

/// The figure flags of `args` ("--width=640", …) as `rotviz render` parses them.
app::FigureFlags parse_figure_flags(const std::vector<std::string>& args) {
  app::FigureFlags flags;
  CLI::App parser{"rotviz.render"};
  app::add_figure_flags(parser, flags);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses a reversed vector
  try {
    parser.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw app::UsageError(e.what());
  }
  return flags;
}

/// An image as a (height, width, channels) uint8 array, owning a copy of the pixels.
py::array_t<std::uint8_t> to_array(const render::image::Image& image, int channels) {
  py::array_t<std::uint8_t> out({image.height, image.width, channels});
  std::uint8_t* dst = out.mutable_data();
  const std::size_t n = image.pixel_count();
  if (channels == 4) {
    std::copy(image.rgba.begin(), image.rgba.end(), dst);
  } else {
    for (std::size_t i = 0; i < n; ++i) std::copy_n(image.rgba.data() + 4 * i, 3, dst + 3 * i);
  }
  return out;
}

render::image::Image from_array(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& a) {
  if (a.ndim() != 3 || (a.shape(2) != 3 && a.shape(2) != 4)) {
    throw app::UsageError("expected an array of shape (height, width, 3) or (height, width, 4)");
  }
  render::image::Image image(static_cast<int>(a.shape(1)), static_cast<int>(a.shape(0)));
  const auto channels = static_cast<std::size_t>(a.shape(2));
  const std::uint8_t* src = a.data();
  for (std::size_t i = 0; i < image.pixel_count(); ++i) {
    std::uint8_t* p = image.rgba.data() + 4 * i;
    std::copy_n(src + channels * i, channels, p);
    if (channels == 3) p[3] = 255;
  }
  return image;
}

py::dict analyze_product(const std::map<std::string, std::string>& forms,
                         const std::vector<std::vector<std::string>>& then_factors, bool nearest_rotation) {
  app::AnalyzeOptions o;
  const auto get = [&](const char* key) -> std::optional<std::string> {
    const auto it = forms.find(key);
    return it == forms.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
  o.rotation = {get("matrix"), get("axis"), get("angle"), get("gibbs"), get("quaternion"), get("rotvec"), get("euler")};
  o.point = get("point");
  o.tolerance = get("tolerance");
  o.nearest_rotation = nearest_rotation;
  return to_python(app::analysis_json_for(o, then_factors));
}

/// analyze(): one rotation (the dict `rotviz analyze --json` prints).
py::dict analyze(const std::map<std::string, std::string>& forms, bool nearest_rotation) {
  return analyze_product(forms, {}, nearest_rotation);
}

/// The scene render() draws, with the flags applied and checked. `kind` says what `scene` is:
/// "default", "path", "text".
app::Scene prepared_scene(const std::string& kind, const std::string& scene_arg, const std::vector<std::string>& args) {
  const app::FigureFlags flags = parse_figure_flags(args);
  const auto allowed = app::allowed_folders(flags);
  app::Scene scene = kind == "path"   ? app::load_scene(scene_arg, allowed)
                     : kind == "text" ? app::parse_scene(scene_arg, "<string>", ".", allowed)
                                      : app::default_scene();
  if (kind == "text") scene.name = "scene";
  app::prepare_still(scene, flags);
  return scene;
}

/// render(): (pixels, scene text, recorded flags, alt text).
py::tuple render_figure(const std::string& kind, const std::string& scene_arg, const std::vector<std::string>& args) {
  const app::FigureRequest request = app::still_request(prepared_scene(kind, scene_arg, args), app::record_flags(args));
  render::image::Image image;
  std::string alt_text;  // of what was drawn
  {
    py::gil_scoped_release release;  // other Python threads run while this one draws
    image = app::draw_figure(request, &alt_text);
  }
  const int channels = request.options.style.transparent_background ? 4 : 3;
  return py::make_tuple(to_array(image, channels), request.record.scene_text, request.record.flags, alt_text);
}

/// render(format="pdf" | "svg" | "eps"): (the file's bytes, alt text), as `rotviz render -o fig.pdf`
/// writes them (the vector backend: no GL context).
py::tuple render_vector(const std::string& kind, const std::string& scene_arg, const std::vector<std::string>& args,
                        const std::string& format_name) {
  const app::OutputFormat format = app::parse_format(format_name);
  if (format == app::OutputFormat::png) throw app::UsageError("format: png is drawn by render(), not as bytes");
  const app::FigureRequest request = app::still_request(prepared_scene(kind, scene_arg, args), app::record_flags(args), format);
  std::vector<std::uint8_t> bytes;
  std::string alt_text;
  {
    py::gil_scoped_release release;
    bytes = app::figure_bytes(request, &alt_text);
  }
  return py::make_tuple(py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size()), alt_text);
}

/// compare(): what `rotviz diff EXPECTED ACTUAL --json` prints, for two images (arrays).
py::dict compare(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& expected_pixels,
                 const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& actual_pixels,
                 const std::string& max_delta, const std::string& max_pixels, const std::optional<std::string>& max_rms) {
  const app::DiffTolerance tolerance = app::parse_tolerance(max_delta, max_pixels, max_rms);
  const render::image::Image expected = from_array(expected_pixels), actual = from_array(actual_pixels);
  render::image::CompareResult r;
  double rms = 0;
  try {
    py::gil_scoped_release release;
    r = render::image::compare_images(expected, actual, {tolerance.max_delta, tolerance.max_share});
    rms = r.identical ? 0.0 : render::image::rms_difference(expected, actual);
  } catch (const render::image::ImageSizeMismatch& e) {
    throw app::UsageError(e.what());
  }
  if (tolerance.max_rms && rms > *tolerance.max_rms) r.within_tolerance = false;
  py::dict d;
  d["identical"] = r.identical;
  d["within_tolerance"] = r.within_tolerance;
  d["max_delta"] = r.max_delta_seen;
  d["pixels_over"] = r.pixels_over;
  d["share"] = r.share;
  d["rms"] = rms;
  d["width"] = r.width;
  d["height"] = r.height;
  return d;
}

/// The PNG `rotviz render` would write for these pixels, scene text, flags and alt text.
py::bytes encode_png(const py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>& pixels,
                     const std::string& scene_text, const std::string& flags_text, const std::string& alt_text) {
  const render::image::Image image = from_array(pixels);
  render::image::PngEncodeOptions png;
  png.channels = pixels.shape(2) == 4 ? render::image::PngChannels::rgba : render::image::PngChannels::rgb;
  png.text = app::provenance::png_text({scene_text, flags_text, alt_text, "", ""});
  std::vector<std::uint8_t> bytes;
  {
    py::gil_scoped_release release;
    bytes = render::image::encode_png(image, png);
  }
  return py::bytes(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

/// A PNG file as an (H, W, 4) array: straight RGBA, opaque images with alpha 255 (as rotviz diff reads them).
py::array_t<std::uint8_t> load_png(const std::string& path) {
  render::image::Image image;
  try {
    image = render::image::load_png(path);
  } catch (const render::image::PngError& e) {
    throw app::UsageError(path + ": " + e.what());
  }
  return to_array(image, 4);
}

/// animate(): runs `rotviz animate ARGS` in this process (the CLI's code, its frames, manifest and
/// video) and returns its exit code. SIGINT stops it between frames as in the CLI (130); Python's
/// own handlers are put back afterwards.
int animate(const std::vector<std::string>& args) {
  CLI::App root{"rotviz"};
  app::Action action;
  app::register_animate(root, action);
  std::vector<std::string> reversed(args.rbegin(), args.rend());
  reversed.push_back("animate");
  try {
    root.parse(reversed);
  } catch (const CLI::ParseError& e) {
    throw app::UsageError(e.what());
  }
  struct sigaction old_int {}, old_term {};
  sigaction(SIGINT, nullptr, &old_int);
  sigaction(SIGTERM, nullptr, &old_term);
  int code = 0;
  std::exception_ptr error;
  {
    py::gil_scoped_release release;
    try {
      code = action();
    } catch (...) {
      error = std::current_exception();
    }
    sigaction(SIGINT, &old_int, nullptr);
    sigaction(SIGTERM, &old_term, nullptr);
  }
  if (error) std::rethrow_exception(error);
  return code;
}

}  // namespace

PYBIND11_MODULE(_rotviz, m) {
  m.doc() = "rotviz's C++ core for Python; use the rotviz package (python/rotviz/__init__.py).";
  m.attr("__version__") = kVersion;
  static py::exception<app::UsageError> usage_error(m, "UsageError", PyExc_ValueError);
  static py::exception<app::EnvironmentError> environment_error(m, "EnvironmentError", PyExc_OSError);
  // The CLI's one line (rotviz: error: <this>), without the prefix: a Python exception has its own.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const app::UsageError& e) {
      usage_error(app::one_line(e.what()).c_str());
    } catch (const app::EnvironmentError& e) {
      environment_error(app::one_line(e.what()).c_str());
    } catch (const render::image::FileWriteError& e) {
      environment_error(app::one_line(e.what()).c_str());
    } catch (const render::figure::LabelFontError& e) {  // exit 1 in the CLI: a font this machine cannot use
      environment_error(app::one_line(e.what()).c_str());
    } catch (const render::gl::font::FontError& e) {
      environment_error(app::one_line(e.what()).c_str());
    }
  });
  m.def("analyze", &analyze, py::arg("forms"), py::arg("nearest_rotation"));
  m.def("analyze_product", &analyze_product, py::arg("forms"), py::arg("then_factors"), py::arg("nearest_rotation"));
  m.def("render", &render_figure, py::arg("kind"), py::arg("scene"), py::arg("args"));
  m.def("render_vector", &render_vector, py::arg("kind"), py::arg("scene"), py::arg("args"), py::arg("format"));
  m.def("compare", &compare, py::arg("expected"), py::arg("actual"), py::arg("max_delta"), py::arg("max_pixels"),
        py::arg("max_rms"));
  m.def("encode_png", &encode_png, py::arg("pixels"), py::arg("scene_text"), py::arg("flags_text"), py::arg("alt_text") = "");
  m.def("load_png", &load_png, py::arg("path"));
  m.def("animate", &animate, py::arg("args"));
}
