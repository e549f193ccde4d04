// SPDX-License-Identifier: MIT
#include "rotviz/render/image/png.hpp"

#include <libdeflate.h>
#include <png.h>
#include <zlib.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <memory>
#include <span>
#include <string_view>

#include "rotviz/render/image/atomic_file.hpp"
#include "rotviz/text/utf8.hpp"

namespace {

/// A chunk type as text for a message: its four bytes, any that is not a letter as \xNN (a
/// corrupt file's bytes must not break the one-line error).
std::string chunk_type_text(std::string_view type) {
  std::string out;
  for (const unsigned char c : type) {
    if ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z')) {
      out += static_cast<char>(c);
    } else {
      static const char* const kHex = "0123456789abcdef";
      out += "\\x";
      out += kHex[c >> 4];
      out += kHex[c & 15];
    }
  }
  return out;
}

/// libdeflate's compressor for one level, kept per thread (allocating it costs more than a small
/// figure's compression): libdeflate compressors are not shareable between threads.
libdeflate_compressor* thread_compressor(int level) {
  struct Deleter {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
  };
  thread_local std::unique_ptr<libdeflate_compressor, Deleter> compressor;
  thread_local int compressor_level = 0;
  if (!compressor || compressor_level != level) {
    compressor.reset(libdeflate_alloc_compressor(level));
    compressor_level = level;
  }
  return compressor.get();
}

}  // namespace

namespace rotviz::render::image {

namespace {

constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

/// The PNG row filter of every row: None (0). Measured (callgrind instruction counts and
/// bytes, zlib level 1) on real 1280×720 rotviz figures (light and dark theme, RGB):
///   None 78 KB / 69 M instructions, Up 92 KB / 87 M, Sub ≈ Up, Paeth 92 KB / 2× the work,
///   a per-row search (stb_image_write's default) tries all five filters on every row.
/// A figure is large flat areas and anti-aliased edges; deflate's matches against the row above
/// (5 KB back, well inside its 32 KB window) already capture what Up would predict, and the
/// raw bytes keep long literal runs that filtering breaks up. A lit gradient-heavy test image
/// (bench/png_bench.cpp) gives None and Up within 0.3 % of each other.
constexpr std::uint8_t kRowFilter = 0;

/// The zlib stream's input: each row's filter byte, then its pixels (RGB: the alpha dropped).
/// Written in one pass from the Image into a buffer kept per thread, as is the compressor's
/// output: an animation's writer thread reuses both, so no frame faults in fresh pages.
std::span<const std::uint8_t> scanlines(const Image& image, int comp) {
  thread_local std::vector<std::uint8_t> buffer;
  const auto w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
  const std::size_t row = 1 + w * static_cast<std::size_t>(comp);
  buffer.resize(row * h + 1);  // + 1: the last pixel's 4-byte store below
  const std::uint8_t* s = image.rgba.data();
  std::uint8_t* d = buffer.data();
  for (std::size_t y = 0; y < h; ++y) {
    *d++ = kRowFilter;
    if (comp == 4) {
      std::memcpy(d, s, w * 4);
      d += w * 4;
      s += w * 4;
      continue;
    }
    // Four bytes stored per pixel, three kept: its fourth is overwritten by the next pixel (or
    // the next row's filter byte), one move instead of three byte copies.
    for (std::size_t x = 0; x < w; ++x, s += 4, d += 3) std::memcpy(d, s, 4);
  }
  return {buffer.data(), row * h};
}

std::uint32_t read_be32(const std::uint8_t* p) {
  return (std::uint32_t{p[0]} << 24) | (std::uint32_t{p[1]} << 16) | (std::uint32_t{p[2]} << 8) |
         std::uint32_t{p[3]};
}

void append_be32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

bool is_ascii(std::string_view s) {
  return std::all_of(s.begin(), s.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
}

bool is_valid_utf8(std::string_view s) { return rotviz::text::is_valid_utf8(s); }

std::string latin1_to_utf8(std::string_view s) {
  std::string out;
  out.reserve(s.size());
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x80) {
      out.push_back(ch);
    } else {
      out.push_back(static_cast<char>(0xC0 | (c >> 6)));
      out.push_back(static_cast<char>(0x80 | (c & 0x3F)));
    }
  }
  return out;
}

/// PNG spec §11.3.4.2: 1–79 bytes, printable Latin-1, no leading/trailing/consecutive spaces.
/// rotviz restricts keys to ASCII so they read the same everywhere.
void validate_key(const std::string& key) {
  auto bad = [&](const char* why) {
    throw std::invalid_argument("PNG text key \"" + key + "\" " + why);
  };
  if (key.empty() || key.size() > 79) bad("must have 1 to 79 characters");
  for (char c : key)
    if (c < 32 || c > 126) bad("may only contain printable ASCII characters");
  if (key.front() == ' ' || key.back() == ' ') bad("may not start or end with a space");
  if (key.find("  ") != std::string::npos) bad("may not contain two spaces in a row");
}

void append_chunk(std::vector<std::uint8_t>& out, const char type[4], std::span<const std::uint8_t> data) {
  append_be32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  append_be32(out, libdeflate_crc32(0, out.data() + type_at, 4 + data.size()));
}

std::vector<std::uint8_t> text_chunks(const std::vector<PngText>& texts) {
  std::vector<std::uint8_t> out;
  for (const PngText& t : texts) {
    validate_key(t.key);
    if (t.value.find('\0') != std::string::npos)
      throw std::invalid_argument("PNG text \"" + t.key + "\" contains a NUL byte");
    if (t.value.size() > (std::size_t{1} << 24))
      throw std::invalid_argument("PNG text \"" + t.key + "\" is larger than 16 MiB");
    std::vector<std::uint8_t> data(t.key.begin(), t.key.end());
    data.push_back(0);
    if (is_ascii(t.value)) {
      data.insert(data.end(), t.value.begin(), t.value.end());
      append_chunk(out, "tEXt", data);
    } else {
      if (!is_valid_utf8(t.value))
        throw std::invalid_argument("PNG text \"" + t.key + "\" is neither ASCII nor valid UTF-8");
      // iTXt: keyword NUL, compression flag 0, method 0, language tag NUL, translated keyword NUL.
      data.push_back(0);
      data.push_back(0);
      data.push_back(0);
      data.push_back(0);
      data.insert(data.end(), t.value.begin(), t.value.end());
      append_chunk(out, "iTXt", data);
    }
  }
  return out;
}

struct Chunk {
  std::string_view type;
  std::span<const std::uint8_t> data;
  std::uint32_t stored_crc;
};

/// Walks the chunk list, checking the signature and that every chunk lies inside the buffer,
/// up to and including IEND. Throws PngError naming what is wrong.
std::vector<Chunk> walk_chunks(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) throw PngError("empty file, not a PNG");
  if (bytes.size() < 8 || !std::equal(kSignature, kSignature + 8, bytes.begin())) {
    // A prefix of the signature is a PNG cut short; anything else is another kind of file.
    const std::size_t n = std::min<std::size_t>(bytes.size(), 8);
    if (bytes.size() < 8 && std::equal(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n), kSignature))
      throw PngError("truncated PNG (" + std::to_string(bytes.size()) + " bytes)");
    throw PngError("not a PNG file (no PNG signature)");
  }
  std::vector<Chunk> chunks;
  std::size_t at = 8;
  for (;;) {
    if (bytes.size() - at < 12)
      throw PngError("truncated PNG (ends at byte " + std::to_string(bytes.size()) +
                     (chunks.empty() ? std::string(" before IHDR)")
                                     : " after chunk " + std::string(chunks.back().type) + ", before IEND)"));
    const std::uint32_t length = read_be32(bytes.data() + at);
    const std::string_view type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
    if (!std::all_of(type.begin(), type.end(), [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }))
      throw PngError("corrupt PNG (invalid chunk type at byte " + std::to_string(at + 4) + ")");
    if (length > 0x7FFFFFFFu) throw PngError("corrupt PNG (chunk " + std::string(type) + " has an invalid length)");
    if (bytes.size() - at - 12 < length)
      throw PngError("truncated PNG (chunk " + std::string(type) + " at byte " + std::to_string(at) +
                     " needs " + std::to_string(length + 12) + " bytes, " + std::to_string(bytes.size() - at) +
                     " remain)");
    if (chunks.empty() && type != "IHDR") throw PngError("corrupt PNG (first chunk is " + chunk_type_text(type) + ", not IHDR)");
    chunks.push_back({type, bytes.subspan(at + 8, length), read_be32(bytes.data() + at + 8 + length)});
    at += 12 + std::size_t{length};
    if (type == "IEND") return chunks;
  }
}

bool crc_ok(const Chunk& c) {
  uLong crc = crc32(0L, reinterpret_cast<const Bytef*>(c.type.data()), 4);
  crc = crc32(crc, c.data.data(), static_cast<uInt>(c.data.size()));
  return static_cast<std::uint32_t>(crc) == c.stored_crc;
}

/// Checks the IHDR's size against the limits before any pixel memory is allocated.
void check_size(std::uint32_t width, std::uint32_t height, const PngDecodeLimits& limits) {
  if (width == 0 || height == 0) throw PngError("corrupt PNG: zero width or height");
  if (width > static_cast<std::uint32_t>(limits.max_width) || height > static_cast<std::uint32_t>(limits.max_height))
    throw PngError("PNG is " + std::to_string(width) + "x" + std::to_string(height) + ", larger than the limit " +
                   std::to_string(limits.max_width) + "x" + std::to_string(limits.max_height));
  const std::uint64_t bytes = std::uint64_t{width} * height * 4;
  if (bytes > limits.max_decoded_bytes)
    throw PngError("PNG is " + std::to_string(width) + "x" + std::to_string(height) + ": decoding it needs " +
                   std::to_string(bytes / 1000000) + " MB, more than the " +
                   std::to_string(limits.max_decoded_bytes / 1000000) + " MB " + limits.budget_note);
}

/// The chunk structure of a PNG file, walked by reading the 8-byte chunk headers and seeking over
/// the data: the same checks and messages as walk_chunks, with nothing read into memory.
void walk_file_chunks(std::FILE* f, std::uint64_t size) {
  std::uint8_t head[8];
  std::uint64_t at = 8;
  std::string last;
  for (;;) {
    if (size - at < 12)
      throw PngError("truncated PNG (ends at byte " + std::to_string(size) +
                     (last.empty() ? std::string(" before IHDR)") : " after chunk " + last + ", before IEND)"));
    if (fseeko(f, static_cast<off_t>(at), SEEK_SET) != 0 || std::fread(head, 1, 8, f) != 8)
      throw PngError(std::string("cannot read: ") + std::strerror(errno));
    const std::uint32_t length = read_be32(head);
    const std::string type(reinterpret_cast<const char*>(head + 4), 4);
    if (!std::all_of(type.begin(), type.end(), [](char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }))
      throw PngError("corrupt PNG (invalid chunk type at byte " + std::to_string(at + 4) + ")");
    if (length > 0x7FFFFFFFu) throw PngError("corrupt PNG (chunk " + type + " has an invalid length)");
    if (size - at - 12 < length)
      throw PngError("truncated PNG (chunk " + type + " at byte " + std::to_string(at) + " needs " +
                     std::to_string(std::uint64_t{length} + 12) + " bytes, " + std::to_string(size - at) + " remain)");
    if (last.empty() && type != "IHDR") throw PngError("corrupt PNG (first chunk is " + chunk_type_text(type) + ", not IHDR)");
    last = type;
    at += 12 + std::uint64_t{length};
    if (type == "IEND") return;
  }
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image, const PngEncodeOptions& options) {
  if (image.width <= 0 || image.height <= 0) throw PngError("cannot encode an empty image as PNG");
  if (image.width > kMaxImageSide || image.height > kMaxImageSide)
    throw PngError("cannot encode a " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                   " image: the limit is " + std::to_string(kMaxImageSide) + " on each side");
  if (image.rgba.size() != image.pixel_count() * 4)
    throw std::invalid_argument("encode_png: Image buffer size does not match width * height * 4");
  if (options.zlib_level < 1 || options.zlib_level > 9)
    throw std::invalid_argument("encode_png: zlib_level must be 1..9");
  const std::vector<std::uint8_t> text = text_chunks(options.text);  // validates before the work

  const int comp = options.channels == PngChannels::rgb ? 3 : 4;
  const std::span<const std::uint8_t> raw = scanlines(image, comp);
  libdeflate_compressor* c = thread_compressor(options.zlib_level);
  if (c == nullptr) throw PngError("PNG encoding failed (out of memory?)");
  thread_local std::vector<std::uint8_t> zlib;
  zlib.resize(libdeflate_zlib_compress_bound(c, raw.size()));
  const std::size_t zlen = libdeflate_zlib_compress(c, raw.data(), raw.size(), zlib.data(), zlib.size());
  if (zlen == 0 || zlen > 0x7FFFFFFFu) throw PngError("PNG encoding failed (compressed data too large)");

  // Signature, IHDR, the text chunks, one IDAT, IEND.
  std::vector<std::uint8_t> out(std::begin(kSignature), std::end(kSignature));
  out.reserve(8 + 25 + text.size() + 12 + zlen + 12);
  std::vector<std::uint8_t> ihdr;
  append_be32(ihdr, static_cast<std::uint32_t>(image.width));
  append_be32(ihdr, static_cast<std::uint32_t>(image.height));
  const std::uint8_t colour_type = comp == 3 ? 2 : 6;
  ihdr.insert(ihdr.end(), {8, colour_type, 0, 0, 0});  // 8 bits, deflate, adaptive filtering, no interlace
  append_chunk(out, "IHDR", ihdr);
  out.insert(out.end(), text.begin(), text.end());
  append_chunk(out, "IDAT", {zlib.data(), zlen});
  append_chunk(out, "IEND", {});
  return out;
}

Image decode_png(std::span<const std::uint8_t> bytes, const PngDecodeLimits& limits) {
  walk_chunks(bytes);  // signature, structure, truncation: clear messages before libpng runs

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  // Frees libpng's state on every exit path; a no-op after png_image_finish_read succeeded.
  struct Guard {
    png_image* p;
    ~Guard() { png_image_free(p); }
  } guard{&png};

  if (png_image_begin_read_from_memory(&png, bytes.data(), bytes.size()) == 0)
    throw PngError(std::string("corrupt PNG: ") + png.message);
  check_size(png.width, png.height, limits);

  png.format = PNG_FORMAT_RGBA;  // 8-bit sRGB, straight alpha, whatever the file holds
  Image image(static_cast<int>(png.width), static_cast<int>(png.height));
  if (PNG_IMAGE_SIZE(png) != image.rgba.size()) throw PngError("corrupt PNG: unexpected image size");
  if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0)
    throw PngError(std::string("corrupt PNG: ") + png.message);
  return image;
}

std::vector<PngText> read_png_text(std::span<const std::uint8_t> bytes) {
  std::vector<PngText> out;
  for (const Chunk& c : walk_chunks(bytes)) {
    const bool is_text = c.type == "tEXt";
    const bool is_itxt = c.type == "iTXt";
    if (!is_text && !is_itxt) continue;
    if (!crc_ok(c)) throw PngError("corrupt PNG (CRC mismatch in a " + std::string(c.type) + " chunk)");
    const std::string_view data(reinterpret_cast<const char*>(c.data.data()), c.data.size());
    const std::size_t key_end = data.find('\0');
    if (key_end == std::string_view::npos || key_end == 0 || key_end > 79)
      throw PngError("corrupt PNG (" + std::string(c.type) + " chunk without a valid keyword)");
    std::string key = latin1_to_utf8(data.substr(0, key_end));
    if (is_text) {
      out.push_back({std::move(key), latin1_to_utf8(data.substr(key_end + 1))});
      continue;
    }
    // iTXt: flag, method, language NUL, translated keyword NUL, text.
    std::size_t at = key_end + 1;
    if (data.size() < at + 2) throw PngError("corrupt PNG (short iTXt chunk)");
    const bool compressed = data[at] != 0;
    at += 2;
    const std::size_t lang_end = data.find('\0', at);
    if (lang_end == std::string_view::npos) throw PngError("corrupt PNG (iTXt chunk without a language tag)");
    const std::size_t translated_end = data.find('\0', lang_end + 1);
    if (translated_end == std::string_view::npos)
      throw PngError("corrupt PNG (iTXt chunk without a translated keyword)");
    if (compressed) continue;  // rotviz never writes compressed text
    out.push_back({std::move(key), std::string(data.substr(translated_end + 1))});
  }
  return out;
}

const PngText* find_png_text(const std::vector<PngText>& text, const std::string& key) {
  for (const PngText& t : text)
    if (t.key == key) return &t;
  return nullptr;
}

std::vector<std::uint8_t> read_file_bytes(const std::filesystem::path& path, std::size_t max_bytes) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw PngError("is a directory, not a file (" + path.string() + ")");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw PngError(std::string("cannot open: ") + std::strerror(errno) + " (" + path.string() + ")");
  std::unique_ptr<std::FILE, decltype(&std::fclose)> closer(f, &std::fclose);
  std::vector<std::uint8_t> bytes;
  std::uint8_t buffer[1 << 16];
  for (;;) {
    const std::size_t n = std::fread(buffer, 1, sizeof buffer, f);
    if (n > 0) {
      if (bytes.size() + n > max_bytes)
        throw PngError("file is larger than " + std::to_string(max_bytes) + " bytes (" + path.string() + ")");
      bytes.insert(bytes.end(), buffer, buffer + n);
    }
    if (n < sizeof buffer) {
      if (std::ferror(f)) throw PngError(std::string("cannot read: ") + std::strerror(errno) + " (" + path.string() + ")");
      return bytes;
    }
  }
}

Image load_png(const std::filesystem::path& path, const PngDecodeLimits& limits) {
  const auto fail = [&](const std::string& what) { return PngError(what + " (" + path.string() + ")"); };
  // O_NONBLOCK: opening a FIFO without a writer must not hang; cleared for the reads.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | O_NONBLOCK);
  if (fd < 0) throw fail(std::string("cannot open: ") + std::strerror(errno));
  std::FILE* f = ::fdopen(fd, "rb");
  if (f == nullptr) {
    ::close(fd);
    throw fail(std::string("cannot open: ") + std::strerror(errno));
  }
  std::unique_ptr<std::FILE, decltype(&std::fclose)> closer(f, &std::fclose);
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw fail(std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw fail("is a directory, not a file");
  if (!S_ISREG(st.st_mode)) {
    throw fail(std::string("is not a regular file (") +
               (S_ISFIFO(st.st_mode) ? "a FIFO" : S_ISCHR(st.st_mode) ? "a character device" : "a special file") +
               "); give a PNG file");
  }
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size > (std::uint64_t{1} << 30)) throw fail("file is larger than " + std::to_string(std::uint64_t{1} << 30) + " bytes");
  try {
    // The signature and IHDR (8 + 25 bytes) first: "not a PNG" and a too large one cost nothing.
    std::uint8_t head[33];
    const std::size_t got = std::fread(head, 1, sizeof head, f);
    if (std::ferror(f)) throw PngError(std::string("cannot read: ") + std::strerror(errno));
    if (got < 8 || !std::equal(kSignature, kSignature + 8, head)) walk_chunks(std::span<const std::uint8_t>(head, got));
    if (got < sizeof head) throw PngError("truncated PNG (ends at byte " + std::to_string(got) + " before IHDR)");
    const std::uint8_t* ihdr = head + 8;
    if (std::memcmp(ihdr + 4, "IHDR", 4) != 0) {
      throw PngError("corrupt PNG (first chunk is " +
                     chunk_type_text(std::string_view(reinterpret_cast<const char*>(ihdr + 4), 4)) + ", not IHDR)");
    }
    if (read_be32(ihdr) != 13) throw PngError("corrupt PNG (IHDR has the wrong length)");
    check_size(read_be32(ihdr + 8), read_be32(ihdr + 12), limits);
    walk_file_chunks(f, size);
    if (fseeko(f, 0, SEEK_SET) != 0) throw PngError(std::string("cannot read: ") + std::strerror(errno));

    png_image png{};
    png.version = PNG_IMAGE_VERSION;
    struct Guard {
      png_image* p;
      ~Guard() { png_image_free(p); }
    } guard{&png};
    if (png_image_begin_read_from_stdio(&png, f) == 0) throw PngError(std::string("corrupt PNG: ") + png.message);
    check_size(png.width, png.height, limits);
    png.format = PNG_FORMAT_RGBA;
    Image image(static_cast<int>(png.width), static_cast<int>(png.height));
    if (PNG_IMAGE_SIZE(png) != image.rgba.size()) throw PngError("corrupt PNG: unexpected image size");
    if (png_image_finish_read(&png, nullptr, image.rgba.data(), 0, nullptr) == 0)
      throw PngError(std::string("corrupt PNG: ") + png.message);
    return image;
  } catch (const PngError& e) {
    throw fail(e.what());
  }
}

void save_png(const std::filesystem::path& path, const Image& image, const PngEncodeOptions& options) {
  write_file_atomically(path, encode_png(image, options));
}

}  // namespace rotviz::render::image
