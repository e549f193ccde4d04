// SPDX-License-Identifier: MIT
#pragma once
/// PNG encoding and decoding of render::image::Image, plus text chunks (tEXt / iTXt) that record how a
/// figure was made ("Software" = "rotviz 0.1.0", "rotviz:scene" = the scene TOML).
///
/// Encoding: every row with filter None, compressed by libdeflate's zlib-format compressor at a
/// low level, in one IDAT chunk, written directly (the rows are laid out in one pass from the
/// Image). On the figure-like 1280×720 image of bench/png_bench.cpp stb_image_write's defaults
/// (a per-row search over the five filters, its own deflate) take ~10× the CPU time (11× the
/// instructions) and give a larger file: 126 KB RGBA against 113 KB RGBA / 97 KB RGB here.
///
/// Decoding: libpng's simplified API (checks every CRC and the zlib stream, converts every PNG
/// colour type and bit depth to 8-bit RGBA). The signature and the chunk structure are checked
/// first so that "not a PNG" and "truncated" get their own messages, and the size is checked
/// against the limits before any pixel memory is allocated.
///
/// Thread safety: every function may be called concurrently from several threads.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "rotviz/render/image/image.hpp"

namespace rotviz::render::image {

/// A PNG that cannot be read (not a PNG, truncated, corrupt, too large) or an Image that cannot
/// be written as one. what() is one line; functions taking a path end it with " (<path>)".
class PngError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One text chunk. key: 1–79 printable ASCII characters, no leading, trailing or double spaces
/// (PNG spec §11.3.4.2). value: UTF-8 without NUL. Pure-ASCII values are written as tEXt, others
/// as uncompressed iTXt (tEXt is Latin-1 by the spec, so UTF-8 such as "φ" does not belong there).
struct PngText {
  std::string key;
  std::string value;
  friend bool operator==(const PngText&, const PngText&) = default;
};

enum class PngChannels {
  rgb,   ///< colour type 2: opaque figure; the alpha channel of the Image is ignored.
  rgba,  ///< colour type 6: straight alpha, for a transparent background.
};

struct PngEncodeOptions {
  PngChannels channels = PngChannels::rgb;
  /// zlib level 1–9. 1 is the fastest; figures with flat regions gain little from more.
  int zlib_level = 1;
  /// Written in this order, right after IHDR (before IDAT, so a reader that stops early sees them).
  std::vector<PngText> text;
};

/// Limits checked on the IHDR size before any pixel memory is allocated.
struct PngDecodeLimits {
  int max_width = kMaxImageSide;
  int max_height = kMaxImageSide;
  /// The most memory the decoded RGBA image may take (width × height × 4); larger is a PngError
  /// that ends with `budget_note` (say where the budget comes from and how to raise it).
  std::size_t max_decoded_bytes = SIZE_MAX;
  std::string budget_note;
};

/// Encodes the image. Throws PngError if it is empty or larger than kMaxImageSide on a side,
/// std::invalid_argument for a bad text key/value or zlib level.
std::vector<std::uint8_t> encode_png(const Image& image, const PngEncodeOptions& options = {});

/// Decodes any valid PNG to 8-bit straight-alpha RGBA (opaque images get alpha 255).
/// Throws PngError: "not a PNG file", "truncated PNG …", "corrupt PNG: …", "PNG is W×H, larger
/// than the limit …". Never reads outside `bytes`.
Image decode_png(std::span<const std::uint8_t> bytes, const PngDecodeLimits& limits = {});

/// The tEXt chunks (Latin-1, returned as UTF-8) and uncompressed iTXt chunks (UTF-8), in file
/// order. Compressed zTXt/iTXt chunks are skipped (rotviz never writes them). Throws PngError if
/// the bytes are not a structurally valid PNG or a text chunk is malformed or fails its CRC.
std::vector<PngText> read_png_text(std::span<const std::uint8_t> bytes);

/// The first text chunk with this key, or nullptr.
const PngText* find_png_text(const std::vector<PngText>& text, const std::string& key);

/// Reads a whole file (at most max_bytes). Throws PngError "<what> (<path>)" on failure.
std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path,
                                          std::size_t max_bytes = std::size_t{1} << 30);

/// Decodes the PNG file at `path`, streaming: a regular file only (a FIFO, a device, /dev/zero is
/// refused before anything is read, without blocking), its signature and IHDR checked against
/// `limits` from the first 33 bytes, its chunk structure walked by seeking (not read into memory),
/// then its pixels decoded from the file by libpng. Memory: the decoded image and libpng's rows.
/// Errors are PngErrors ending with " (<path>)".
Image load_png(const std::filesystem::path& path, const PngDecodeLimits& limits = {});

/// encode_png + write_file_atomically (rotviz/render/image/atomic_file.hpp): never leaves a truncated file.
void save_png(const std::filesystem::path& path, const Image& image,
              const PngEncodeOptions& options = {});

}  // namespace rotviz::render::image
