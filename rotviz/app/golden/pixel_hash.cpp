// SPDX-License-Identifier: MIT
// SHA-256 of decoded pixels through OpenSSL's EVP digest interface (see pixel_hash.hpp).
#include "rotviz/app/golden/pixel_hash.hpp"

#include <openssl/evp.h>

#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string_view>

namespace rotviz::app {
namespace {

struct MdCtxFree {
  void operator()(EVP_MD_CTX* c) const { EVP_MD_CTX_free(c); }
};

void update(EVP_MD_CTX* ctx, const void* data, std::size_t size) {
  if (EVP_DigestUpdate(ctx, data, size) != 1) throw std::runtime_error("SHA-256 (OpenSSL EVP_DigestUpdate) failed");
}

}  // namespace

std::string pixel_sha256(const render::image::Image& image) {
  std::unique_ptr<EVP_MD_CTX, MdCtxFree> ctx(EVP_MD_CTX_new());
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("SHA-256 (OpenSSL EVP_DigestInit_ex) failed");
  constexpr std::string_view kDomain = "rotviz-pixels-v1\n";
  update(ctx.get(), kDomain.data(), kDomain.size());
  std::array<std::uint8_t, 8> size{};
  for (int i = 0; i < 4; ++i) {
    size[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(static_cast<std::uint32_t>(image.width) >> (24 - 8 * i));
    size[static_cast<std::size_t>(4 + i)] =
        static_cast<std::uint8_t>(static_cast<std::uint32_t>(image.height) >> (24 - 8 * i));
  }
  update(ctx.get(), size.data(), size.size());
  // One row at a time, transparent pixels' colour cleared, so that no copy of the image is made.
  std::vector<std::uint8_t> row(static_cast<std::size_t>(image.width) * 4);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src = image.pixel(0, y);
    for (std::size_t i = 0; i < row.size(); i += 4) {
      const bool clear = src[i + 3] == 0;
      row[i] = clear ? 0 : src[i];
      row[i + 1] = clear ? 0 : src[i + 1];
      row[i + 2] = clear ? 0 : src[i + 2];
      row[i + 3] = src[i + 3];
    }
    update(ctx.get(), row.data(), row.size());
  }
  std::array<unsigned char, EVP_MAX_MD_SIZE> digest{};
  unsigned int length = 0;
  if (EVP_DigestFinal_ex(ctx.get(), digest.data(), &length) != 1)
    throw std::runtime_error("SHA-256 (OpenSSL EVP_DigestFinal_ex) failed");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < length; ++i) {
    hex += kHex[digest[i] >> 4];
    hex += kHex[digest[i] & 15];
  }
  return hex;
}

}  // namespace rotviz::app
