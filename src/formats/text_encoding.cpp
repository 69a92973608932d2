#include "sideslip/formats/text_encoding.hpp"

#include <cstdint>

namespace sideslip {

bool is_valid_utf8(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto b0 = static_cast<unsigned char>(text[i]);
    if (b0 < 0x80) {
      ++i;
      continue;
    }
    // RFC 3629 table: lead byte → length and the code point's lower bound (overlong forms rejected).
    std::size_t length = 0;
    std::uint32_t code = 0, minimum = 0;
    if ((b0 & 0xE0) == 0xC0) {
      length = 2, code = b0 & 0x1F, minimum = 0x80;
    } else if ((b0 & 0xF0) == 0xE0) {
      length = 3, code = b0 & 0x0F, minimum = 0x800;
    } else if ((b0 & 0xF8) == 0xF0) {
      length = 4, code = b0 & 0x07, minimum = 0x10000;
    } else {
      return false;
    }
    if (i + length > text.size()) return false;
    for (std::size_t k = 1; k < length; ++k) {
      const auto b = static_cast<unsigned char>(text[i + k]);
      if ((b & 0xC0) != 0x80) return false;
      code = (code << 6) | (b & 0x3F);
    }
    if (code < minimum || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
    i += length;
  }
  return true;
}

std::string_view wide_unicode_encoding(std::string_view text) {
  const auto byte = [&](std::size_t i) {
    return i < text.size() ? static_cast<unsigned char>(text[i]) : 0x100u;
  };
  const unsigned b0 = byte(0), b1 = byte(1), b2 = byte(2), b3 = byte(3);
  // Byte-order marks (U+FEFF); UTF-32 LE's mark begins with UTF-16 LE's, so it is tested first.
  if (b0 == 0x00 && b1 == 0x00 && b2 == 0xFE && b3 == 0xFF) return "UTF-32 (big-endian)";
  if (b0 == 0xFF && b1 == 0xFE && b2 == 0x00 && b3 == 0x00) return "UTF-32 (little-endian)";
  if (b0 == 0xFE && b1 == 0xFF) return "UTF-16 (big-endian)";
  if (b0 == 0xFF && b1 == 0xFE) return "UTF-16 (little-endian)";
  // No mark: an ASCII first character '<' is 00 00 00 3C, 3C 00 00 00, 00 3C 00 ??, 3C 00 ?? 00.
  const auto nul = [](unsigned b) { return b == 0x00; };
  const auto ascii = [](unsigned b) { return b > 0x00 && b < 0x80; };
  if (nul(b0) && nul(b1) && nul(b2) && ascii(b3)) return "UTF-32 (big-endian)";
  if (ascii(b0) && nul(b1) && nul(b2) && nul(b3)) return "UTF-32 (little-endian)";
  if (nul(b0) && ascii(b1) && nul(b2) && b3 != 0x100u) return "UTF-16 (big-endian)";
  if (ascii(b0) && nul(b1) && b2 != 0x100u && nul(b3)) return "UTF-16 (little-endian)";
  return "";
}

std::string utf8_from_utf8_or_latin1(std::string_view text) {
  if (is_valid_utf8(text)) return std::string(text);
  std::string out;
  out.reserve(text.size() * 2);
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte < 0x80) {
      out += c;
    } else {  // U+0080..U+00FF: two bytes 110000xx 10xxxxxx
      out += static_cast<char>(0xC0 | (byte >> 6));
      out += static_cast<char>(0x80 | (byte & 0x3F));
    }
  }
  return out;
}

}  // namespace sideslip
