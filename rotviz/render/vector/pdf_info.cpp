// SPDX-License-Identifier: MIT
#include "rotviz/render/vector/pdf_info.hpp"

#include <cstdio>
#include <stdexcept>
#include <string_view>

namespace rotviz::render::vector {
namespace {

[[noreturn]] void fail(const char* what) {
  throw std::runtime_error(std::string("PDF document information: ") + what + " (not the PDF cairo writes)");
}

/// The unsigned integer at `pos` (after spaces), or fails.
std::size_t number_at(std::string_view s, std::size_t& pos) {
  while (pos < s.size() && (s[pos] == ' ' || s[pos] == '\n' || s[pos] == '\r')) ++pos;
  const std::size_t start = pos;
  std::size_t v = 0;
  while (pos < s.size() && s[pos] >= '0' && s[pos] <= '9') v = 10 * v + static_cast<std::size_t>(s[pos++] - '0');
  if (pos == start) fail("a number is missing");
  return v;
}

}  // namespace

std::string pdf_text_string(const std::string& utf8) {
  std::string out = "<FEFF";
  char hex[8];
  const auto unit = [&](unsigned u) {
    std::snprintf(hex, sizeof hex, "%04X", u);
    out += hex;
  };
  for (std::size_t i = 0; i < utf8.size();) {
    const unsigned char c = static_cast<unsigned char>(utf8[i]);
    std::uint32_t cp = 0xFFFD;
    std::size_t n = 1;
    if (c < 0x80) cp = c;
    else if ((c >> 5) == 0x6) cp = c & 0x1Fu, n = 2;
    else if ((c >> 4) == 0xE) cp = c & 0x0Fu, n = 3;
    else if ((c >> 3) == 0x1E) cp = c & 0x07u, n = 4;
    if (i + n > utf8.size()) n = utf8.size() - i, cp = 0xFFFD;
    for (std::size_t k = 1; k < n; ++k) cp = (cp << 6) | (static_cast<unsigned char>(utf8[i + k]) & 0x3Fu);
    i += n;
    if (cp >= 0x10000) {
      cp -= 0x10000;
      unit(0xD800 + (cp >> 10));
      unit(0xDC00 + (cp & 0x3FF));
    } else {
      unit(cp);
    }
  }
  return out + ">";
}

void add_info_keys(std::vector<std::uint8_t>& pdf, const std::vector<std::pair<std::string, std::string>>& keys) {
  if (keys.empty()) return;
  const std::string_view s(reinterpret_cast<const char*>(pdf.data()), pdf.size());
  // The last trailer: its dictionary, the Info object it names, and the cross-reference offset.
  const std::size_t trailer = s.rfind("trailer");
  if (trailer == std::string_view::npos) fail("no trailer");
  const std::size_t open = s.find("<<", trailer), close = s.find(">>", trailer);
  if (open == std::string_view::npos || close == std::string_view::npos || close < open) fail("no trailer dictionary");
  const std::string_view trailer_dict = s.substr(open + 2, close - open - 2);
  std::size_t pos = trailer_dict.find("/Info");
  if (pos == std::string_view::npos) fail("no /Info in the trailer");
  pos += 5;
  const std::size_t info = number_at(trailer_dict, pos), generation = number_at(trailer_dict, pos);
  std::size_t sx = s.find("startxref", close);
  if (sx == std::string_view::npos) fail("no startxref");
  sx += 9;
  const std::size_t prev = number_at(s, sx);
  // The Info object's dictionary as cairo wrote it; its closing ">>" is the last before endobj
  // (string values cannot end the dictionary: they are (…) or <hex>).
  // Built by append: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string.
  std::string head = "\n";
  head.append(std::to_string(info)).append(" ").append(std::to_string(generation)).append(" obj");
  const std::size_t obj = s.rfind(head);
  if (obj == std::string_view::npos) fail("the Info object is missing");
  const std::size_t end = s.find("endobj", obj);
  if (end == std::string_view::npos) fail("the Info object has no endobj");
  const std::size_t dict_open = s.find("<<", obj), dict_close = s.rfind(">>", end);
  if (dict_open == std::string_view::npos || dict_close == std::string_view::npos || dict_close < dict_open || dict_open > end)
    fail("the Info object is not a dictionary");

  std::string update = "\n";
  const std::size_t offset = pdf.size() + 1;
  update.append(std::to_string(info)).append(" ").append(std::to_string(generation)).append(" obj\n");
  update += std::string(s.substr(dict_open, dict_close - dict_open));
  for (const auto& [key, value] : keys) update.append("   /").append(key).append(" ").append(pdf_text_string(value)).append("\n");
  update += ">>\nendobj\n";
  const std::size_t xref = pdf.size() + update.size();
  char entry[32];
  std::snprintf(entry, sizeof entry, "%010zu %05zu n \n", offset, generation);
  update.append("xref\n").append(std::to_string(info)).append(" 1\n").append(entry);
  update.append("trailer\n<<").append(trailer_dict).append("   /Prev ").append(std::to_string(prev)).append("\n>>\n");
  update.append("startxref\n").append(std::to_string(xref)).append("\n%%EOF\n");
  pdf.insert(pdf.end(), update.begin(), update.end());
}

}  // namespace rotviz::render::vector
