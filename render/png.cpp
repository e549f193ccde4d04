#include "render/png.hpp"

#include <png.h>
#include <zlib.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string_view>
#include <utility>

#include "render/atomic_file.hpp"

namespace rotviz::render {

namespace {

constexpr std::uint8_t kSignature[8] = {137, 80, 78, 71, 13, 10, 26, 10};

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

bool is_valid_utf8(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    std::uint32_t cp = 0;
    if (c < 0x80) {
      ++i;
      continue;
    } else if ((c & 0xE0) == 0xC0) {
      extra = 1, cp = c & 0x1F;
    } else if ((c & 0xF0) == 0xE0) {
      extra = 2, cp = c & 0x0F;
    } else if ((c & 0xF8) == 0xF0) {
      extra = 3, cp = c & 0x07;
    } else {
      return false;
    }
    if (i + static_cast<std::size_t>(extra) >= s.size()) return false;
    for (int k = 1; k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      if ((cc & 0xC0) != 0x80) return false;
      cp = (cp << 6) | (cc & 0x3F);
    }
    // Overlong forms, surrogates and values beyond U+10FFFF are not UTF-8.
    static constexpr std::uint32_t kMin[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < kMin[extra] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return false;
    i += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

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

void append_chunk(std::vector<std::uint8_t>& out, const char type[4], const std::vector<std::uint8_t>& data) {
  append_be32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(4 + data.size()));
  append_be32(out, static_cast<std::uint32_t>(crc));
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
    if (chunks.empty() && type != "IHDR") throw PngError("corrupt PNG (first chunk is " + std::string(type) + ", not IHDR)");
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

// ---------------------------------------------------------------------------------------------
// The fast deflate (PngCompression::fast). Every row is filtered with Up (type 2): a figure's
// flat areas, and every row that repeats the one above, become runs of zero bytes. The stream is
// literals and runs (LZ77 matches at distance 1, RFC 1951 §3.2.5) in dynamic-Huffman blocks of up
// to kBlockTokens tokens, with Huffman codes from the block's own symbol counts. No hash chains,
// no match search: one pass over the bytes, then the codes, then the bits.

/// Adler-32 (RFC 1950 §8.2) of the bytes the tokenizer sees, a run of equal bytes in O(1).
class Adler32 {
 public:
  void byte(std::uint8_t v) {
    a_ += v;
    b_ += a_;
    if (++pending_ == kNmax) reduce();
  }
  /// `len` more bytes equal to v: a += len·v, b += len·a + v·len(len+1)/2.
  void run(std::uint8_t v, std::size_t len) {
    if (len == 0) return;
    reduce();
    const std::uint64_t n = len;
    const std::uint64_t b = b_ + n * a_ + std::uint64_t{v} * (n * (n + 1) / 2);
    a_ = static_cast<std::uint32_t>((a_ + n * v) % kMod);
    b_ = static_cast<std::uint32_t>(b % kMod);
  }
  std::uint32_t value() {
    reduce();
    return (b_ << 16) | a_;
  }

 private:
  static constexpr std::uint32_t kMod = 65521;
  static constexpr unsigned kNmax = 5552;  // zlib's NMAX: b stays below 2³² for this many bytes
  void reduce() {
    a_ %= kMod;
    b_ %= kMod;
    pending_ = 0;
  }
  std::uint32_t a_ = 1, b_ = 0;
  unsigned pending_ = 0;
};

/// Bits into a byte vector, least significant bit first (RFC 1951 §3.1.1).
class BitWriter {
 public:
  explicit BitWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void put(std::uint32_t bits, unsigned count) {  // count ≤ 16
    acc_ |= std::uint64_t{bits} << used_;
    used_ += count;
    if (used_ >= 32) {
      const std::size_t at = out_.size();
      out_.resize(at + 4);
      for (int i = 0; i < 4; ++i) out_[at + i] = static_cast<std::uint8_t>(acc_ >> (8 * i));
      acc_ >>= 32;
      used_ -= 32;
    }
  }
  std::vector<std::uint8_t>& out() { return out_; }
  /// Pads the last byte with zero bits.
  void flush() {
    for (; used_ > 0; used_ = used_ > 8 ? used_ - 8 : 0, acc_ >>= 8) out_.push_back(static_cast<std::uint8_t>(acc_));
  }

 private:
  std::vector<std::uint8_t>& out_;
  std::uint64_t acc_ = 0;
  unsigned used_ = 0;
};

/// Code lengths of a Huffman code for `freq`, none longer than max_len (0 for unused symbols).
/// Two symbols at least get a length (a complete code, as inflate requires of every code but a
/// distance code of one symbol): pass freq with two non-zero counts.
template <std::size_t N>
std::array<std::uint8_t, N> huffman_lengths(const std::array<std::uint32_t, N>& freq, int max_len) {
  std::array<std::uint8_t, N> len{};
  std::array<std::uint16_t, N> sym{};
  std::size_t m = 0;
  for (std::size_t i = 0; i < N; ++i)
    if (freq[i] != 0) sym[m++] = static_cast<std::uint16_t>(i);
  if (m == 1) len[sym[0]] = 1;
  if (m <= 1) return len;
  std::stable_sort(sym.begin(), sym.begin() + static_cast<std::ptrdiff_t>(m),
                   [&](std::uint16_t a, std::uint16_t b) { return freq[a] < freq[b]; });
  // Huffman's construction with two queues (leaves sorted by weight, inner nodes in the order
  // made, which is also sorted): node k < m is leaf sym[k]; parent[] gives each node's depth.
  std::array<std::uint64_t, 2 * N> weight{};
  std::array<std::uint16_t, 2 * N> parent{};
  for (std::size_t i = 0; i < m; ++i) weight[i] = freq[sym[i]];
  std::size_t leaf = 0, inner = m, next = m;
  auto lightest = [&] { return (leaf < m && (inner >= next || weight[leaf] <= weight[inner])) ? leaf++ : inner++; };
  for (; next < 2 * m - 1; ++next) {
    const std::size_t a = lightest(), b = lightest();
    weight[next] = weight[a] + weight[b];
    parent[a] = parent[b] = static_cast<std::uint16_t>(next);
  }
  std::array<std::uint8_t, 2 * N> depth{};
  int count[64] = {};
  for (std::size_t i = 2 * m - 2; i-- > 0;) {
    depth[i] = static_cast<std::uint8_t>(std::min(depth[parent[i]] + 1, 63));
    if (i < m) ++count[depth[i]];
  }
  // Limit the lengths (as miniz's tdefl_huffman_enforce_max_code_size): move the too-long codes
  // to max_len, then lengthen shorter codes until the Kraft sum is exactly 1 again.
  for (int i = max_len + 1; i < 64; ++i) count[max_len] += std::exchange(count[i], 0);
  std::uint32_t kraft = 0;
  for (int i = 1; i <= max_len; ++i) kraft += static_cast<std::uint32_t>(count[i]) << (max_len - i);
  for (; kraft > (1u << max_len); --kraft) {
    --count[max_len];
    for (int i = max_len - 1; i > 0; --i)
      if (count[i] != 0) {
        --count[i];
        count[i + 1] += 2;
        break;
      }
  }
  // The rarest symbols (first in sym) get the longest codes.
  std::size_t k = 0;
  for (int l = max_len; l >= 1; --l)
    for (int c = 0; c < count[l]; ++c) len[sym[k++]] = static_cast<std::uint8_t>(l);
  return len;
}

/// Canonical codes for the lengths (RFC 1951 §3.2.2), bit-reversed for BitWriter.
template <std::size_t N>
std::array<std::uint16_t, N> canonical_codes(const std::array<std::uint8_t, N>& len) {
  int bl_count[16] = {};
  for (std::uint8_t l : len) ++bl_count[l];
  bl_count[0] = 0;
  int next[16] = {};
  for (int bits = 1, code = 0; bits < 16; ++bits) next[bits] = code = (code + bl_count[bits - 1]) << 1;
  std::array<std::uint16_t, N> codes{};
  for (std::size_t i = 0; i < N; ++i) {
    if (len[i] == 0) continue;
    unsigned v = static_cast<unsigned>(next[len[i]]++), r = 0;
    for (int b = 0; b < len[i]; ++b, v >>= 1) r = (r << 1) | (v & 1u);
    codes[i] = static_cast<std::uint16_t>(r);
  }
  return codes;
}

/// Match length 3..258 → its length symbol (257..285) and extra bits (RFC 1951 §3.2.5).
struct LengthCode {
  std::uint16_t symbol;
  std::uint8_t extra_bits;
  std::uint8_t extra;
};
const std::array<LengthCode, 259>& length_codes() {
  static const std::array<LengthCode, 259> table = [] {
    static constexpr std::uint16_t base[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                               31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
    static constexpr std::uint8_t extra[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                               2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    std::array<LengthCode, 259> t{};
    for (int l = 3; l <= 258; ++l) {
      int s = 28;
      while (base[s] > l) --s;
      t[l] = {static_cast<std::uint16_t>(257 + s), extra[s], static_cast<std::uint8_t>(l - base[s])};
    }
    return t;
  }();
  return table;
}

/// Literals and runs of `d[0, n)`: each byte v not equal to the one before it is a literal, the
/// run of v after it matches (distance 1, length 3..258) or, left over below 3, literals.
/// tokens: a literal byte (< 256) or kMatch | length. freq: counts of the literal/length symbols.
constexpr std::uint32_t kMatch = 0x10000;
void tokenize(const std::uint8_t* d, std::size_t n, std::vector<std::uint32_t>& tokens,
              std::array<std::uint32_t, 286>& freq, Adler32& adler) {
  const auto& lengths = length_codes();
  std::size_t i = 0;
  while (i < n) {
    const std::uint8_t v = d[i];
    tokens.push_back(v);
    ++freq[v];
    adler.byte(v);
    std::size_t j = i + 1;
    const std::uint64_t pattern = 0x0101010101010101ull * v;
    for (std::uint64_t w; j + 8 <= n; j += 8) {
      std::memcpy(&w, d + j, 8);
      if (w != pattern) break;
    }
    while (j < n && d[j] == v) ++j;
    std::size_t run = j - i - 1;
    adler.run(v, run);
    for (; run >= 3;) {
      const std::size_t l = std::min<std::size_t>(run, 258);
      tokens.push_back(kMatch | static_cast<std::uint32_t>(l));
      ++freq[lengths[l].symbol];
      run -= l;
    }
    for (; run > 0; --run) {
      tokens.push_back(v);
      ++freq[v];
    }
    i = j;
  }
}

/// A zlib stream (RFC 1950) of filtered PNG rows, each `row_bytes` long with its filter byte.
class FastDeflate {
 public:
  static constexpr std::size_t kBlockTokens = std::size_t{1} << 20;  // a block's tokens: 4 MiB at most

  /// `tokens`: scratch memory, reused from call to call (no fresh pages for each frame).
  FastDeflate(std::vector<std::uint8_t>& out, std::size_t row_bytes, std::vector<std::uint32_t>& tokens)
      : bits_(out), tokens_(tokens), row_bytes_(row_bytes) {
    out.push_back(0x78);  // CMF: deflate, 32 KiB window
    out.push_back(0x01);  // FLG: fastest, no dictionary; (0x78 · 256 + 0x01) mod 31 = 0
    tokens_.clear();
    freq_.fill(0);
    // The row of an Up-filtered row equal to the one above: filter byte 2, then zeros.
    std::vector<std::uint8_t> zero(row_bytes, 0);
    zero[0] = 2;
    std::array<std::uint32_t, 286> unused{};
    Adler32 scratch;
    tokenize(zero.data(), zero.size(), zero_row_, unused, scratch);
  }

  /// One filtered row (its filter byte first).
  void add_row(const std::uint8_t* row) {
    tokenize(row, row_bytes_, tokens_, freq_, adler_);
    if (tokens_.size() >= kBlockTokens) write_block(false);
  }
  /// A row that repeats the one above: Up filter, all zeros.
  void add_zero_row() {
    const auto& lengths = length_codes();
    for (const std::uint32_t t : zero_row_) {
      tokens_.push_back(t);
      ++freq_[t < 256 ? t : lengths[t & 0xFFFF].symbol];
    }
    adler_.byte(2);
    adler_.run(0, row_bytes_ - 1);
    if (tokens_.size() >= kBlockTokens) write_block(false);
  }
  /// The last block and the Adler-32 trailer.
  void finish() {
    write_block(true);
    bits_.flush();
    const std::uint32_t a = adler_.value();
    for (int shift = 24; shift >= 0; shift -= 8) bits_.out().push_back(static_cast<std::uint8_t>(a >> shift));
  }

 private:
  void write_block(bool final) {
    std::array<std::uint32_t, 286> freq = freq_;
    freq[256] = 1;  // end of block
    if (std::count_if(freq.begin(), freq.end(), [](std::uint32_t f) { return f != 0; }) < 2) freq[0] = 1;
    const auto lit_len = huffman_lengths(freq, 15);
    const auto lit_code = canonical_codes(lit_len);
    // One distance code, distance 1: a single code of one bit (RFC 1951 §3.2.7).
    constexpr std::uint32_t kDistCode = 0, kDistBits = 1;
    int hlit = 286;
    while (hlit > 257 && lit_len[static_cast<std::size_t>(hlit - 1)] == 0) --hlit;
    // Code lengths of both codes, sent as plain code-length symbols 0..15 (no repeat codes).
    std::array<std::uint32_t, 19> cl_freq{};
    for (int i = 0; i < hlit; ++i) ++cl_freq[lit_len[static_cast<std::size_t>(i)]];
    ++cl_freq[kDistBits];
    if (std::count_if(cl_freq.begin(), cl_freq.end(), [](std::uint32_t f) { return f != 0; }) < 2)
      ++cl_freq[cl_freq[0] != 0 ? 1 : 0];
    const auto cl_len = huffman_lengths(cl_freq, 7);
    const auto cl_code = canonical_codes(cl_len);
    static constexpr std::uint8_t kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
    int hclen = 19;
    while (hclen > 4 && cl_len[kOrder[hclen - 1]] == 0) --hclen;

    bits_.put(final ? 1 : 0, 1);
    bits_.put(2, 2);  // dynamic Huffman codes
    bits_.put(static_cast<std::uint32_t>(hlit - 257), 5);
    bits_.put(0, 5);  // HDIST − 1: one distance code
    bits_.put(static_cast<std::uint32_t>(hclen - 4), 4);
    for (int i = 0; i < hclen; ++i) bits_.put(cl_len[kOrder[i]], 3);
    for (int i = 0; i < hlit; ++i) {
      const std::uint8_t l = lit_len[static_cast<std::size_t>(i)];
      bits_.put(cl_code[l], cl_len[l]);
    }
    bits_.put(cl_code[kDistBits], cl_len[kDistBits]);

    const auto& lengths = length_codes();
    for (const std::uint32_t t : tokens_) {
      if (t < 256) {
        bits_.put(lit_code[t], lit_len[t]);
      } else {
        const LengthCode& c = lengths[t & 0xFFFF];
        bits_.put(lit_code[c.symbol], lit_len[c.symbol]);
        if (c.extra_bits != 0) bits_.put(c.extra, c.extra_bits);
        bits_.put(kDistCode, kDistBits);
      }
    }
    bits_.put(lit_code[256], lit_len[256]);
    tokens_.clear();
    freq_.fill(0);
  }

  BitWriter bits_;
  std::vector<std::uint32_t>& tokens_;
  std::size_t row_bytes_;
  std::array<std::uint32_t, 286> freq_;
  std::vector<std::uint32_t> zero_row_;
  Adler32 adler_;
};

/// A PNG row, filter type 2 (Up: each byte minus the byte above it; the first row's "above" is
/// zeros), from RGBA pixels `cur` and the row `above` (nullptr for the first row), dropping the
/// alpha channel unless `rgba`.
void filter_up(std::uint8_t* out, const std::uint8_t* cur, const std::uint8_t* above, std::size_t w, bool rgba) {
  *out++ = 2;
  if (rgba) {
    if (above)
      for (std::size_t i = 0; i < 4 * w; ++i) out[i] = static_cast<std::uint8_t>(cur[i] - above[i]);
    else
      std::memcpy(out, cur, 4 * w);
    return;
  }
  if (above)
    for (std::size_t x = 0; x < w; ++x, out += 3, cur += 4, above += 4) {
      out[0] = static_cast<std::uint8_t>(cur[0] - above[0]);
      out[1] = static_cast<std::uint8_t>(cur[1] - above[1]);
      out[2] = static_cast<std::uint8_t>(cur[2] - above[2]);
    }
  else
    for (std::size_t x = 0; x < w; ++x, out += 3, cur += 4) out[0] = cur[0], out[1] = cur[1], out[2] = cur[2];
}

/// The same with filter type 0 (None: the bytes as they are), for zlib, whose match search
/// finds what Up would predict in the row above by itself.
void filter_none(std::uint8_t* out, const std::uint8_t* cur, std::size_t w, bool rgba) {
  *out++ = 0;
  if (rgba) {
    std::memcpy(out, cur, 4 * w);
    return;
  }
  for (std::size_t x = 0; x < w; ++x, out += 3, cur += 4) out[0] = cur[0], out[1] = cur[1], out[2] = cur[2];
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

  const bool rgba = options.channels == PngChannels::rgba;
  const auto w = static_cast<std::size_t>(image.width), h = static_cast<std::size_t>(image.height);
  const std::size_t row_bytes = 1 + (rgba ? 4 : 3) * w;  // filter byte + pixels

  std::vector<std::uint8_t> out(kSignature, kSignature + 8);
  out.reserve(std::size_t{1} << 17);
  std::vector<std::uint8_t> ihdr;
  append_be32(ihdr, static_cast<std::uint32_t>(w));
  append_be32(ihdr, static_cast<std::uint32_t>(h));
  ihdr.insert(ihdr.end(), {8, static_cast<std::uint8_t>(rgba ? 6 : 2), 0, 0, 0});  // 8 bits, RGB(A), deflate, no interlace
  append_chunk(out, "IHDR", ihdr);
  out.insert(out.end(), text.begin(), text.end());

  const std::size_t idat_at = out.size();
  append_be32(out, 0);  // the length, known at the end
  out.insert(out.end(), {'I', 'D', 'A', 'T'});
  // Scratch memory of this thread, reused from call to call: no fresh pages for every frame.
  thread_local std::vector<std::uint8_t> row;
  thread_local std::vector<std::uint32_t> tokens;
  row.resize(row_bytes);
  const std::uint8_t* pixels = image.rgba.data();
  const std::size_t stride = 4 * w;
  if (options.compression == PngCompression::fast) {
    FastDeflate deflate(out, row_bytes, tokens);
    for (std::size_t y = 0; y < h; ++y) {
      const std::uint8_t* cur = pixels + y * stride;
      const std::uint8_t* above = y > 0 ? cur - stride : nullptr;
      if (above && std::memcmp(cur, above, stride) == 0) {
        deflate.add_zero_row();
        continue;
      }
      filter_up(row.data(), cur, above, w, rgba);
      deflate.add_row(row.data());
    }
    deflate.finish();
  } else {
    z_stream z{};
    if (deflateInit(&z, options.zlib_level) != Z_OK) throw PngError("PNG encoding failed (zlib: out of memory?)");
    const std::unique_ptr<z_stream, int (*)(z_stream*)> guard(&z, deflateEnd);
    for (std::size_t y = 0; y <= h; ++y) {
      if (y < h) {
        filter_none(row.data(), pixels + y * stride, w, rgba);
        z.next_in = row.data();
        z.avail_in = static_cast<uInt>(row_bytes);
      }
      const int flush = y < h ? Z_NO_FLUSH : Z_FINISH;
      int rc = Z_OK;
      do {
        if (out.capacity() - out.size() < 4096) out.reserve(2 * out.capacity());
        const std::size_t at = out.size();
        out.resize(out.capacity());
        z.next_out = out.data() + at;
        z.avail_out = static_cast<uInt>(out.size() - at);
        rc = deflate(&z, flush);
        out.resize(out.size() - z.avail_out);
        if (rc == Z_STREAM_ERROR) throw PngError("PNG encoding failed (zlib stream error)");
      } while (z.avail_in > 0 || (flush == Z_FINISH && rc != Z_STREAM_END));
    }
  }
  const std::size_t idat_len = out.size() - idat_at - 8;
  if (idat_len > 0x7FFFFFFFu) throw PngError("PNG encoding failed (image data larger than a PNG chunk can hold)");
  for (int i = 0; i < 4; ++i) out[idat_at + i] = static_cast<std::uint8_t>(idat_len >> (24 - 8 * i));
  append_be32(out, static_cast<std::uint32_t>(crc32(crc32(0L, nullptr, 0), out.data() + idat_at + 4,
                                                    static_cast<uInt>(idat_len + 4))));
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
  if (png.width == 0 || png.height == 0) throw PngError("corrupt PNG: zero width or height");
  if (png.width > static_cast<png_uint_32>(limits.max_width) ||
      png.height > static_cast<png_uint_32>(limits.max_height))
    throw PngError("PNG is " + std::to_string(png.width) + "x" + std::to_string(png.height) +
                   ", larger than the limit " + std::to_string(limits.max_width) + "x" +
                   std::to_string(limits.max_height));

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
  const std::vector<std::uint8_t> bytes = read_file_bytes(path);
  try {
    return decode_png(bytes, limits);
  } catch (const PngError& e) {
    throw PngError(std::string(e.what()) + " (" + path.string() + ")");
  }
}

void save_png(const std::filesystem::path& path, const Image& image, const PngEncodeOptions& options) {
  write_file_atomically(path, encode_png(image, options));
}

}  // namespace rotviz::render
