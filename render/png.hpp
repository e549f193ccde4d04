#pragma once
/// PNG encoding and decoding of render::Image, plus text chunks (tEXt / iTXt) that record how a
/// figure was made ("Software" = "rotviz 0.1.0", "rotviz:scene" = the scene TOML).
///
/// Encoding (PngCompression): the default, `fast`, is rotviz's own deflate made for figures:
/// every row filtered with Up, so flat areas and rows that repeat the one above are runs of zero
/// bytes, coded as runs (matches at distance 1) and literals with Huffman codes of each block's
/// own counts — no match search. On the 1280×720 reference animation frames it takes ~4 ms where
/// zlib's deflate at level 1 (filter None) takes ~7 ms and stb_image_write's defaults ~60 ms,
/// for a file ~25 % larger than zlib's (126 KB against 98 KB). `zlib` gives the smaller files
/// of zlib's deflate at a chosen level. Both are lossless and standard (any PNG reader, libpng,
/// ffmpeg); tests/render/png_test.cpp decodes both with libpng and with zlib's inflate.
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

#include "render/image.hpp"

namespace rotviz::render {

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

enum class PngCompression {
  fast,  ///< rotviz's deflate: Up filter, runs and literals, one pass (animation frames, figures)
  zlib,  ///< zlib's deflate at zlib_level, filter None: smaller files, slower
};

struct PngEncodeOptions {
  PngChannels channels = PngChannels::rgb;
  PngCompression compression = PngCompression::fast;
  /// zlib level 1–9 for PngCompression::zlib (checked for both). 1 is the fastest; figures with
  /// flat regions gain little from more.
  int zlib_level = 1;
  /// Written in this order, right after IHDR (before IDAT, so a reader that stops early sees them).
  std::vector<PngText> text;
};

/// Limits checked on the IHDR size before any pixel memory is allocated.
struct PngDecodeLimits {
  int max_width = kMaxImageSide;
  int max_height = kMaxImageSide;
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

/// read_file_bytes + decode_png; errors end with " (<path>)".
Image load_png(const std::filesystem::path& path, const PngDecodeLimits& limits = {});

/// encode_png + write_file_atomically (render/atomic_file.hpp): never leaves a truncated file.
void save_png(const std::filesystem::path& path, const Image& image,
              const PngEncodeOptions& options = {});

}  // namespace rotviz::render
