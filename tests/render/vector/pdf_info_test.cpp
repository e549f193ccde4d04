// SPDX-License-Identifier: MIT
/// The incremental update that adds keys to a PDF's document information
/// (rotviz/render/vector/pdf_info.hpp): the new Info object, its cross-reference entry and the
/// trailer that chains to the old one are where their offsets say.

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "rotviz/render/vector/pdf_info.hpp"

namespace rotviz::render::vector {
namespace {

/// A minimal PDF as cairo ends one: an Info object, a classic xref table, trailer, startxref.
std::string minimal_pdf() {
  std::string s = "%PDF-1.5\n";
  const std::size_t info = s.size();
  s += "1 0 obj\n<< /Creator (cairo) /Subject (alt >> text) >>\nendobj\n";
  const std::size_t root = s.size();
  s += "2 0 obj\n<< /Type /Catalog >>\nendobj\n";
  const std::size_t xref = s.size();
  char e1[32], e2[32];
  std::snprintf(e1, sizeof e1, "%010zu 00000 n \n", info);
  std::snprintf(e2, sizeof e2, "%010zu 00000 n \n", root);
  s += std::string("xref\n0 3\n0000000000 65535 f \n") + e1 + e2;
  s += "trailer\n<< /Size 3\n   /Root 2 0 R\n   /Info 1 0 R\n>>\nstartxref\n" + std::to_string(xref) + "\n%%EOF\n";
  return s;
}

std::size_t number_after(const std::string& s, const std::string& key, std::size_t from = 0) {
  const std::size_t at = s.find(key, from);
  EXPECT_NE(at, std::string::npos) << key;
  return std::stoul(s.substr(at + key.size()));
}

TEST(PdfInfo, TheUpdateReplacesTheInfoObjectAndChainsToTheOldTrailer) {
  const std::string old = minimal_pdf();
  std::vector<std::uint8_t> bytes(old.begin(), old.end());
  add_info_keys(bytes, {{"RotvizScene", "φ = 1"}});
  const std::string s(bytes.begin(), bytes.end());
  ASSERT_EQ(s.compare(0, old.size(), old), 0);  // cairo's bytes stay as they were
  const std::string update = s.substr(old.size());
  // The new xref section has one entry, object 1, at the offset of "1 0 obj" in the update.
  const std::size_t xref_at = number_after(update, "startxref\n");
  ASSERT_LT(xref_at, s.size());
  EXPECT_EQ(s.compare(xref_at, 9, "xref\n1 1\n"), 0) << s.substr(xref_at, 40);
  const std::size_t obj_at = std::stoul(s.substr(xref_at + 9, 10));
  EXPECT_EQ(s.compare(obj_at, 7, "1 0 obj"), 0) << s.substr(obj_at, 20);
  // The old keys are kept (a ">>" inside a string does not end the dictionary), the new one is added.
  const std::string object = s.substr(obj_at, s.find("endobj", obj_at) - obj_at);
  EXPECT_NE(object.find("/Creator (cairo) /Subject (alt >> text)"), std::string::npos) << object;
  EXPECT_NE(object.find("/RotvizScene <FEFF03C60020003D00200031>"), std::string::npos) << object;
  // The trailer names the same root and info, and the previous cross-reference section.
  const std::size_t trailer = s.rfind("trailer");
  EXPECT_EQ(number_after(s, "/Prev ", trailer), number_after(old, "startxref\n"));
  EXPECT_NE(s.find("/Root 2 0 R", trailer), std::string::npos);
  EXPECT_NE(s.find("/Info 1 0 R", trailer), std::string::npos);
  EXPECT_EQ(s.substr(s.size() - 6), "%%EOF\n");
}

TEST(PdfInfo, TextStringsAreUtf16BigEndianWithSurrogatePairs) {
  EXPECT_EQ(pdf_text_string("A"), "<FEFF0041>");
  EXPECT_EQ(pdf_text_string("°"), "<FEFF00B0>");
  EXPECT_EQ(pdf_text_string("\xF0\x9D\x9C\x91"), "<FEFFD835DF11>");  // U+1D711 𝜑
  EXPECT_EQ(pdf_text_string("\xFF"), "<FEFFFFFD>");                  // not UTF-8: U+FFFD
}

TEST(PdfInfo, APdfOfAnotherShapeIsRefused) {
  std::vector<std::uint8_t> none{'%', 'P', 'D', 'F'};
  EXPECT_THROW(add_info_keys(none, {{"K", "v"}}), std::runtime_error);
  std::string no_info = minimal_pdf();
  no_info.replace(no_info.find("/Info 1 0 R"), 11, "           ");
  std::vector<std::uint8_t> bytes(no_info.begin(), no_info.end());
  EXPECT_THROW(add_info_keys(bytes, {{"K", "v"}}), std::runtime_error);
}

}  // namespace
}  // namespace rotviz::render::vector
