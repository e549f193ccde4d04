// SPDX-License-Identifier: MIT
#include "rotviz/app/output/provenance.hpp"
#include "rotviz/app/output/recorded_scene.hpp"

#include <cctype>
#include <charconv>
#include <string_view>
#include <vector>

#include "rotviz/app/base/errors.hpp"
#include "rotviz/render/image/png.hpp"
#include "rotviz/text/utf8.hpp"

namespace rotviz::app {
namespace {

void append_utf8(std::string& out, std::uint32_t c) { rotviz::text::append_utf8(out, static_cast<char32_t>(c)); }

/// The character of a reference "#N" or "#xN" (without & and ;), when it is one of Unicode's.
std::optional<std::uint32_t> character_reference(std::string_view e) {
  if (e.size() < 2 || e[0] != '#') return std::nullopt;
  const bool hex = e[1] == 'x' || e[1] == 'X';
  const std::string_view digits = e.substr(hex ? 2 : 1);
  std::uint32_t c = 0;
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), c, hex ? 16 : 10);
  if (digits.empty() || ec != std::errc() || end != digits.data() + digits.size() || c > 0x10FFFF) return std::nullopt;
  return c;
}

/// XML text or an attribute value with its five named entities and &#N; / &#xN; references resolved.
std::string xml_unescaped(std::string_view s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '&') {
      out += s[i];
      continue;
    }
    const auto end = s.find(';', i);
    if (end == std::string_view::npos || end - i > 10) {
      out += s[i];
      continue;
    }
    const std::string_view e = s.substr(i + 1, end - i - 1);
    if (e == "amp") out += '&';
    else if (e == "lt") out += '<';
    else if (e == "gt") out += '>';
    else if (e == "quot") out += '"';
    else if (e == "apos") out += '\'';
    else if (const auto c = character_reference(e)) append_utf8(out, *c);
    else out += s.substr(i, end - i + 1);  // not a reference: kept as written
    i = end;
  }
  return out;
}

RecordedScene read_svg(std::string_view text, const std::string& name) {
  const auto tag = text.find("<rotviz ");
  const auto metadata = text.find("<metadata>");
  if (tag == std::string_view::npos || metadata == std::string_view::npos || tag < metadata) {
    throw UsageError(name + ": holds no rotviz scene in its <metadata> (it was not drawn by rotviz render)");
  }
  const auto tag_end = text.find('>', tag);
  const auto open = text.find("<scene>", tag);
  const auto close = text.find("</scene>", tag);
  if (tag_end == std::string_view::npos || open == std::string_view::npos || close == std::string_view::npos || close < open) {
    throw UsageError(name + ": its <metadata><rotviz> element is incomplete (no <scene>…</scene>)");
  }
  RecordedScene r{"SVG", xml_unescaped(text.substr(open + 7, close - open - 7)), std::nullopt, false};
  const std::string_view attributes = text.substr(tag, tag_end - tag);
  if (const auto f = attributes.find(" flags=\""); f != std::string_view::npos) {
    const auto end = attributes.find('"', f + 8);
    if (end != std::string_view::npos) r.flags = xml_unescaped(attributes.substr(f + 8, end - f - 8));
  }
  return r;
}

/// A PDF string object at `pos` (after the key and blanks): a literal (…) with its escapes, or
/// <hex>; text that starts with the byte-order mark FE FF is UTF-16BE, converted to UTF-8.
std::optional<std::string> pdf_string(std::string_view pdf, std::size_t pos) {
  while (pos < pdf.size() && (pdf[pos] == ' ' || pdf[pos] == '\r' || pdf[pos] == '\n')) ++pos;
  if (pos >= pdf.size()) return std::nullopt;
  std::string bytes;
  if (pdf[pos] == '(') {
    int depth = 1;
    for (std::size_t i = pos + 1; i < pdf.size(); ++i) {
      const char c = pdf[i];
      if (c == '\\' && i + 1 < pdf.size()) {
        const char n = pdf[++i];
        switch (n) {
          case 'n': bytes += '\n'; break;
          case 'r': bytes += '\r'; break;
          case 't': bytes += '\t'; break;
          case 'b': bytes += '\b'; break;
          case 'f': bytes += '\f'; break;
          case '\r': if (i + 1 < pdf.size() && pdf[i + 1] == '\n') ++i; break;  // a line continuation
          case '\n': break;
          default:
            if (n >= '0' && n <= '7') {
              int v = n - '0';
              for (int k = 0; k < 2 && i + 1 < pdf.size() && pdf[i + 1] >= '0' && pdf[i + 1] <= '7'; ++k) v = 8 * v + (pdf[++i] - '0');
              bytes += static_cast<char>(v);
            } else {
              bytes += n;
            }
        }
      } else if (c == '(') {
        ++depth;
        bytes += c;
      } else if (c == ')') {
        if (--depth == 0) break;
        bytes += c;
      } else {
        bytes += c;
      }
    }
  } else if (pdf[pos] == '<') {
    const auto end = pdf.find('>', pos);
    if (end == std::string_view::npos) return std::nullopt;
    std::string digits;
    for (const char c : pdf.substr(pos + 1, end - pos - 1)) {
      if (std::isxdigit(static_cast<unsigned char>(c))) digits += c;
    }
    if (digits.size() % 2) digits += '0';
    for (std::size_t i = 0; i < digits.size(); i += 2) bytes += static_cast<char>(std::stoi(digits.substr(i, 2), nullptr, 16));
  } else {
    return std::nullopt;
  }
  if (bytes.size() >= 2 && static_cast<unsigned char>(bytes[0]) == 0xFE && static_cast<unsigned char>(bytes[1]) == 0xFF) {
    std::string out;
    for (std::size_t i = 2; i + 1 < bytes.size(); i += 2) {
      std::uint32_t u = (static_cast<unsigned char>(bytes[i]) << 8) | static_cast<unsigned char>(bytes[i + 1]);
      if (u >= 0xD800 && u < 0xE000) {  // a surrogate: with its low half one character, alone U+FFFD
        const std::uint32_t low = i + 3 < bytes.size()
                                      ? (static_cast<unsigned char>(bytes[i + 2]) << 8) | static_cast<unsigned char>(bytes[i + 3])
                                      : 0;
        if (u < 0xDC00 && low >= 0xDC00 && low < 0xE000) {
          u = 0x10000 + ((u - 0xD800) << 10) + (low - 0xDC00);
          i += 2;
        } else {
          u = 0xFFFD;
        }
      }
      append_utf8(out, u);
    }
    return out;
  }
  return bytes;
}

RecordedScene read_pdf(std::string_view pdf, const std::string& name) {
  // The last document information wins (an incrementally updated PDF appends a newer one). The
  // scene is in /RotvizScene (the Subject holds the alt text); older rotviz versions put it in
  // the Subject, which is read when there is no /RotvizScene.
  const auto key = pdf.rfind("/RotvizScene");
  const auto subject = pdf.rfind("/Subject");
  const auto scene = key != std::string_view::npos ? pdf_string(pdf, key + 12)
                     : subject == std::string_view::npos ? std::nullopt
                                                         : pdf_string(pdf, subject + 8);
  if (!scene) throw UsageError(name + ": holds no rotviz scene in its document information (it was not drawn by rotviz render)");
  RecordedScene r{"PDF", *scene, std::nullopt, false};
  if (const auto keywords = pdf.rfind("/Keywords"); keywords != std::string_view::npos) r.flags = pdf_string(pdf, keywords + 9);
  return r;
}

}  // namespace

RecordedScene read_recorded_scene(std::span<const std::uint8_t> bytes, const std::string& name) {
  const std::string_view text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (text.rfind("%PDF-", 0) == 0) return read_pdf(text, name);
  if (text.rfind("\x89PNG", 0) != 0) {
    const std::string_view head = text.substr(0, 4096);
    if (head.find("<svg") != std::string_view::npos) return read_svg(text, name);
    throw UsageError(name + ": not a PNG, SVG or PDF file (rotviz scene reads the figures rotviz render writes)");
  }
  std::vector<render::image::PngText> chunks;
  try {
    chunks = render::image::read_png_text(bytes);
  } catch (const render::image::PngError& e) {
    throw UsageError(name + ": " + e.what());
  }
  const auto* scene = render::image::find_png_text(chunks, provenance::kScene);
  if (!scene) throw UsageError(name + ": holds no rotviz:scene text chunk (it was not drawn by rotviz render)");
  RecordedScene r{"PNG", scene->value, std::nullopt, render::image::find_png_text(chunks, provenance::kFrame) != nullptr};
  if (const auto* flags = render::image::find_png_text(chunks, provenance::kFlags)) r.flags = flags->value;
  return r;
}

}  // namespace rotviz::app
