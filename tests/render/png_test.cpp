// SPDX-License-Identifier: MIT
// PNG encode/decode, text chunks, and rejection of what is not a valid PNG. No GL needed.
#include "rotviz/render/image/png.hpp"

#include <gtest/gtest.h>
#include <png.h>
#include <zlib.h>

#include <csetjmp>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace {

using rotviz::render::image::decode_png;
using rotviz::render::image::encode_png;
using rotviz::render::image::Image;
using rotviz::render::image::PngChannels;
using rotviz::render::image::PngError;
using rotviz::render::image::PngText;
using rotviz::render::image::read_png_text;

/// Flat regions, hard edges, a smooth gradient and noise: every filter path and the full value
/// range. alpha: 255 everywhere, or a pattern covering 0..255 when with_alpha.
Image test_pattern(int w, int h, bool with_alpha, unsigned seed = 7) {
  Image img(w, h);
  std::mt19937 rng(seed);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.pixel(x, y);
      if (x < w / 3) {  // flat
        p[0] = 240, p[1] = 240, p[2] = 235;
      } else if (x < 2 * w / 3) {  // gradient
        p[0] = static_cast<std::uint8_t>(x * 255 / w);
        p[1] = static_cast<std::uint8_t>(y * 255 / h);
        p[2] = static_cast<std::uint8_t>((x + y) & 255);
      } else {  // noise
        p[0] = static_cast<std::uint8_t>(rng()), p[1] = static_cast<std::uint8_t>(rng());
        p[2] = static_cast<std::uint8_t>(rng());
      }
      p[3] = with_alpha ? static_cast<std::uint8_t>((x * 7 + y * 3) & 255) : 255;
    }
  return img;
}

rotviz::render::image::PngEncodeOptions options(PngChannels channels, int zlib_level = 1,
                                         std::vector<PngText> text = {}) {
  rotviz::render::image::PngEncodeOptions o;
  o.channels = channels;
  o.zlib_level = zlib_level;
  o.text = std::move(text);
  return o;
}

std::uint32_t be32(const std::vector<std::uint8_t>& b, std::size_t at) {
  return (std::uint32_t{b[at]} << 24) | (std::uint32_t{b[at + 1]} << 16) | (std::uint32_t{b[at + 2]} << 8) | b[at + 3];
}

/// An independent chunk walk (not the one in png.cpp): chunk types in order, each CRC checked
/// with zlib's crc32. Fails the test on any structural problem.
std::vector<std::string> chunk_types_checked(const std::vector<std::uint8_t>& png) {
  std::vector<std::string> types;
  static const std::uint8_t sig[8] = {137, 80, 78, 71, 13, 10, 26, 10};
  EXPECT_GE(png.size(), 8u);
  EXPECT_EQ(0, std::memcmp(png.data(), sig, 8));
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const std::uint32_t len = be32(png, at);
    EXPECT_LE(at + 12 + len, png.size());
    if (at + 12 + len > png.size()) break;
    const std::uint32_t crc = static_cast<std::uint32_t>(crc32(0L, png.data() + at + 4, 4 + len));
    EXPECT_EQ(crc, be32(png, at + 8 + len)) << "CRC of chunk " << types.size();
    types.emplace_back(reinterpret_cast<const char*>(png.data() + at + 4), 4);
    at += 12 + len;
  }
  EXPECT_EQ(at, png.size()) << "bytes after the last chunk";
  return types;
}

TEST(Png, RgbRoundTripIsExact) {
  const Image img = test_pattern(97, 61, false);
  const std::vector<std::uint8_t> png = encode_png(img, options(PngChannels::rgb));
  EXPECT_EQ(png[8 + 8 + 9], 2) << "IHDR colour type should be 2 (RGB)";
  EXPECT_EQ(decode_png(png), img);
}

TEST(Png, RgbaRoundTripIsExact) {
  const Image img = test_pattern(97, 61, true);
  for (int level : {1, 6, 9}) {
    const std::vector<std::uint8_t> png = encode_png(img, options(PngChannels::rgba, level));
    EXPECT_EQ(png[8 + 8 + 9], 6) << "IHDR colour type should be 6 (RGBA)";
    EXPECT_EQ(decode_png(png), img) << "zlib level " << level;
  }
}

TEST(Png, RgbDropsAlphaAndDecodesOpaque) {
  Image img = test_pattern(16, 9, true);
  const Image decoded = decode_png(encode_png(img));
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      ASSERT_EQ(0, std::memcmp(decoded.pixel(x, y), img.pixel(x, y), 3));
      ASSERT_EQ(decoded.pixel(x, y)[3], 255);
    }
}

TEST(Png, OnePixelAndOneRowImages) {
  for (auto [w, h] : {std::pair{1, 1}, {1, 40}, {40, 1}}) {
    const Image img = test_pattern(w, h, true);
    EXPECT_EQ(decode_png(encode_png(img, options(PngChannels::rgba))), img) << w << "x" << h;
  }
}

TEST(Png, TextChunksRoundTripAndComeRightAfterIhdr) {
  const std::string scene =
      "# Cayley's rhombus: φ = 120°, ω = (1, 1, 1)/√3\n[rotation]\naxis = [1, 1, 1]\nangle_deg = 120\n";
  const std::vector<PngText> text = {{"Software", "rotviz 0.1.0"}, {"rotviz:scene", scene}, {"Empty", ""}};
  const std::vector<std::uint8_t> png = encode_png(test_pattern(32, 16, false), options(PngChannels::rgb, 1, text));

  EXPECT_EQ(read_png_text(png), text);
  const std::vector<std::string> types = chunk_types_checked(png);
  const std::vector<std::string> expected_types = {"IHDR", "tEXt", "iTXt", "tEXt", "IDAT", "IEND"};
  EXPECT_EQ(types, expected_types) << "ASCII values as tEXt, UTF-8 as iTXt, all before IDAT";
  EXPECT_EQ(decode_png(png), decode_png(encode_png(test_pattern(32, 16, false))));
}

/// libpng, with CRC errors in ancillary chunks made fatal, reads the same text back.
TEST(Png, LibpngReadsTheTextChunks) {
  const std::vector<PngText> text = {{"Software", "rotviz 0.1.0"}, {"rotviz:scene", "angle = \"φ\"\n"}};
  const std::vector<std::uint8_t> bytes = encode_png(test_pattern(8, 8, false), options(PngChannels::rgb, 1, text));

  struct Reader {
    const std::vector<std::uint8_t>* bytes;
    std::size_t at = 0;
  } reader{&bytes};
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  ASSERT_NE(png, nullptr);
  png_infop info = png_create_info_struct(png);
  std::vector<std::pair<std::string, std::string>> got;
  if (setjmp(png_jmpbuf(png)) == 0) {
    png_set_crc_action(png, PNG_CRC_ERROR_QUIT, PNG_CRC_ERROR_QUIT);
    png_set_read_fn(png, &reader, [](png_structp p, png_bytep out, png_size_t n) {
      auto* r = static_cast<Reader*>(png_get_io_ptr(p));
      if (r->at + n > r->bytes->size()) png_error(p, "read past end");
      std::memcpy(out, r->bytes->data() + r->at, n);
      r->at += n;
    });
    png_read_png(png, info, PNG_TRANSFORM_IDENTITY, nullptr);
    png_textp chunks = nullptr;
    const int n = png_get_text(png, info, &chunks, nullptr);
    for (int i = 0; i < n; ++i) got.emplace_back(chunks[i].key, std::string(chunks[i].text, chunks[i].itxt_length ? chunks[i].itxt_length : chunks[i].text_length));
  } else {
    ADD_FAILURE() << "libpng rejected the file";
  }
  png_destroy_read_struct(&png, &info, nullptr);
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0].first, "Software");
  EXPECT_EQ(got[0].second, "rotviz 0.1.0");
  EXPECT_EQ(got[1].first, "rotviz:scene");
  EXPECT_EQ(got[1].second, "angle = \"φ\"\n");
}

TEST(Png, InvalidTextIsRejectedBeforeEncoding) {
  const Image img = test_pattern(4, 4, false);
  for (const PngText& bad : std::vector<PngText>{{"", "x"},
                                                 {std::string(80, 'k'), "x"},
                                                 {" lead", "x"},
                                                 {"trail ", "x"},
                                                 {"two  spaces", "x"},
                                                 {"tab\tkey", "x"},
                                                 {"ключ", "x"},
                                                 {"nul", std::string("a\0b", 3)},
                                                 {"utf8", "\xC3\x28"},
                                                 {"overlong", "\xC0\xAF"},
                                                 {"cut", "ab\xE2\x82"}})
    EXPECT_THROW(encode_png(img, options(PngChannels::rgb, 1, {bad})), std::invalid_argument) << '"' << bad.key << '"';
  EXPECT_NO_THROW(encode_png(img, options(PngChannels::rgb, 1, {{std::string(79, 'k'), "ok"}, {"a b", "ok"}})));
}

TEST(Png, RejectsBadEncodeArguments) {
  EXPECT_THROW(encode_png(Image{}), PngError);
  EXPECT_THROW(encode_png(test_pattern(4, 4, false), options(PngChannels::rgb, 0)), std::invalid_argument);
  EXPECT_THROW(encode_png(test_pattern(4, 4, false), options(PngChannels::rgb, 10)), std::invalid_argument);
  Image too_wide;
  too_wide.width = rotviz::render::image::kMaxImageSide + 1;
  too_wide.height = 1;
  EXPECT_THROW(encode_png(too_wide), PngError);
}

std::string decode_error(const std::vector<std::uint8_t>& bytes) {
  try {
    decode_png(bytes);
  } catch (const PngError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(Png, RejectsInputThatIsNotAPng) {
  const std::string gif = "GIF89a\x01\x00\x01\x00";
  const std::string text = "[rotation]\naxis = [0, 0, 1]\n";
  EXPECT_EQ(decode_error({}), "empty file, not a PNG");
  EXPECT_EQ(decode_error({gif.begin(), gif.end()}), "not a PNG file (no PNG signature)");
  EXPECT_EQ(decode_error({text.begin(), text.end()}), "not a PNG file (no PNG signature)");
  EXPECT_THROW(read_png_text(std::vector<std::uint8_t>(gif.begin(), gif.end())), PngError);
}

TEST(Png, RejectsEveryTruncation) {
  const std::vector<std::uint8_t> png =
      encode_png(test_pattern(40, 30, true), options(PngChannels::rgba, 1, {{"Software", "rotviz"}}));
  for (std::size_t n = 0; n < png.size(); ++n) {
    const std::vector<std::uint8_t> cut(png.begin(), png.begin() + static_cast<std::ptrdiff_t>(n));
    const std::string what = decode_error(cut);
    ASSERT_NE(what, "(no error)") << "a PNG cut to " << n << " of " << png.size() << " bytes was accepted";
    if (n > 0) {
      EXPECT_NE(what.find("truncated"), std::string::npos) << n << ": " << what;
    }
  }
}

TEST(Png, RejectsCorruptPixelData) {
  std::vector<std::uint8_t> png = encode_png(test_pattern(40, 30, false));
  const std::vector<std::string> types = chunk_types_checked(png);
  ASSERT_EQ(types[1], "IDAT");
  png[8 + 25 + 8 + 20] ^= 0x55;  // inside IDAT's data: its CRC no longer matches
  EXPECT_NE(decode_error(png).find("corrupt PNG"), std::string::npos) << decode_error(png);
}

TEST(Png, RejectsImagesOverTheLimitBeforeDecoding) {
  const std::vector<std::uint8_t> png = encode_png(test_pattern(40, 30, false));
  EXPECT_NO_THROW(decode_png(png, {.max_width = 40, .max_height = 30}));
  try {
    decode_png(png, {.max_width = 39, .max_height = 30});
    FAIL() << "accepted a 40x30 PNG with a 39-pixel limit";
  } catch (const PngError& e) {
    EXPECT_STREQ(e.what(), "PNG is 40x30, larger than the limit 39x30");
  }
}

/// The animation pipeline encodes on another thread than it renders: concurrent encodes with
/// different levels must each get their own level (the zlib hook reads a thread_local).
TEST(Png, ConcurrentEncodesAreIndependent) {
  const Image img = test_pattern(200, 120, true);
  std::vector<std::vector<std::uint8_t>> alone;
  for (int level = 1; level <= 9; ++level) alone.push_back(encode_png(img, options(PngChannels::rgba, level)));
  ASSERT_NE(alone[0].size(), alone[8].size()) << "the levels should give different files";
  std::vector<std::vector<std::uint8_t>> together(9);
  std::vector<std::thread> threads;
  for (int level = 1; level <= 9; ++level)
    threads.emplace_back([&, level] {
      for (int rep = 0; rep < 5; ++rep) together[level - 1] = encode_png(img, options(PngChannels::rgba, level));
    });
  for (std::thread& t : threads) t.join();
  for (int level = 1; level <= 9; ++level) EXPECT_EQ(together[level - 1], alone[level - 1]) << "level " << level;
}

/// A cheap stand-in for the fuzzer of issue 5: random byte changes anywhere in a valid file
/// either still decode (to an image within the limits) or raise PngError; nothing else escapes.
TEST(Png, MutatedFilesDecodeOrRaisePngError) {
  const std::vector<std::uint8_t> png =
      encode_png(test_pattern(24, 16, true), options(PngChannels::rgba, 1, {{"Software", "rotviz"}}));
  std::mt19937 rng(2024);
  int rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::uint8_t> bad = png;
    const int changes = 1 + static_cast<int>(rng() % 4);
    for (int c = 0; c < changes; ++c) bad[rng() % bad.size()] = static_cast<std::uint8_t>(rng());
    try {
      const Image img = decode_png(bad, {.max_width = 64, .max_height = 64});
      ASSERT_EQ(img.rgba.size(), img.pixel_count() * 4);
      (void)read_png_text(bad);
    } catch (const PngError&) {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 2000) << "CRCs should catch almost every change";
}

/// Other colour types decode to RGBA too (here 8-bit grey, written by libpng itself).
TEST(Png, DecodesGreyscaleToRgba) {
  png_image w{};
  w.version = PNG_IMAGE_VERSION;
  w.width = 3;
  w.height = 2;
  w.format = PNG_FORMAT_GRAY;
  const std::uint8_t grey[6] = {0, 100, 255, 7, 8, 9};
  png_alloc_size_t size = 0;
  ASSERT_NE(png_image_write_to_memory(&w, nullptr, &size, 0, grey, 0, nullptr), 0);
  std::vector<std::uint8_t> bytes(size);
  ASSERT_NE(png_image_write_to_memory(&w, bytes.data(), &size, 0, grey, 0, nullptr), 0);
  bytes.resize(size);
  const Image img = decode_png(bytes);
  ASSERT_EQ(img.width, 3);
  ASSERT_EQ(img.height, 2);
  for (int i = 0; i < 6; ++i) {
    const std::uint8_t* p = img.pixel(i % 3, i / 3);
    EXPECT_EQ(p[0], grey[i]);
    EXPECT_EQ(p[1], grey[i]);
    EXPECT_EQ(p[2], grey[i]);
    EXPECT_EQ(p[3], 255);
  }
}

TEST(Png, FileHelpersNameThePath) {
  const std::filesystem::path dir = std::filesystem::path(testing::TempDir()) / "rotviz_png_test";
  std::filesystem::create_directories(dir);
  const Image img = test_pattern(20, 10, true);
  rotviz::render::image::save_png(dir / "a.png", img, options(PngChannels::rgba));
  EXPECT_EQ(rotviz::render::image::load_png(dir / "a.png"), img);
  try {
    rotviz::render::image::load_png(dir / "missing.png");
    FAIL();
  } catch (const PngError& e) {
    EXPECT_NE(std::string(e.what()).find("missing.png"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
