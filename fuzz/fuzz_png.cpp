// SPDX-License-Identifier: MIT
/// `rotviz diff`'s PNG reading: rotviz/render/image/png.cpp load_png (read_file_bytes, the chunk walk, libpng
/// with the size limits) on the input written to a file, read_png_text on the same bytes, then
/// what diff does with a decoded image (compare_images, make_diff_image).
/// Bad input must be a PngError with a one-line message; an image that decodes must be inside
/// the limits with a buffer of exactly width × height × 4 bytes. The same bytes go to
/// `rotviz scene`'s reader (rotviz/app/output/recorded_scene.hpp: PNG, SVG, PDF), which must end in a
/// one-line UsageError or a scene.
#include <cstdint>
#include <span>
#include <string>

#include "fuzz/fuzz_support.hpp"
#include "rotviz/app/base/errors.hpp"
#include "rotviz/app/output/recorded_scene.hpp"
#include "rotviz/render/image/compare.hpp"
#include "rotviz/render/image/png.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > (1 << 20)) return -1;
  using namespace rotviz::render;
  using rotviz::fuzz::violated;
  const auto path =
      rotviz::fuzz::write_temp_file("image.png", std::string_view(reinterpret_cast<const char*>(data), size));
  try {
    const image::Image image = image::load_png(path);
    if (image.width < 1 || image.height < 1 || image.width > image::kMaxImageSide || image.height > image::kMaxImageSide)
      violated("load_png: size outside the limits");
    if (image.rgba.size() != image.pixel_count() * 4) violated("load_png: wrong buffer size");
    if (!image::compare_images(image, image).identical) violated("compare_images: an image differs from itself");
    const image::Image diff = image::make_diff_image(image, image, 0);
    if (diff.width != image.width || diff.height != image.height) violated("make_diff_image: wrong size");
  } catch (const image::PngError& e) {
    rotviz::fuzz::check_one_line("load_png", e.what());
  }
  try {
    for (const image::PngText& t : image::read_png_text(std::span(data, size)))
      if (t.key.empty() || t.key.size() > 2 * 79) violated("read_png_text: bad key");
  } catch (const image::PngError& e) {
    rotviz::fuzz::check_one_line("read_png_text", e.what());
  }
  try {
    const auto recorded = rotviz::app::read_recorded_scene(std::span(data, size), "figure");
    if (recorded.format != "PNG" && recorded.format != "SVG" && recorded.format != "PDF") violated("read_recorded_scene: format");
  } catch (const rotviz::app::UsageError& e) {
    rotviz::fuzz::check_one_line("read_recorded_scene", e.what());
  }
  return 0;
}
