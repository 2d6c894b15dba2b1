#include "rattle_core/utf8.h"

#include <cstdint>
#include <cstdio>

namespace rattle {

namespace {

bool YamlPrintable(std::uint32_t code) {
  return code == 0x09 || code == 0x0A || code == 0x0D || (code >= 0x20 && code <= 0x7E) || code == 0x85 ||
         (code >= 0xA0 && code <= 0xD7FF) || (code >= 0xE000 && code <= 0xFFFD) ||
         (code >= 0x10000 && code <= 0x10FFFF);
}

}  // namespace

TextProblem FirstTextProblem(const std::string& text) {
  using Kind = TextProblem::Kind;
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    int length = 1;
    std::uint32_t code = c;
    unsigned char lo = 0x80, hi = 0xBF;  // the allowed range of the second byte
    if (c < 0x80) {
      // one byte
    } else if (c >= 0xC2 && c <= 0xDF) {
      length = 2;
      code = c & 0x1F;
    } else if (c >= 0xE0 && c <= 0xEF) {
      length = 3;
      code = c & 0x0F;
      if (c == 0xE0) lo = 0xA0;  // overlong below U+0800
      if (c == 0xED) hi = 0x9F;  // UTF-16 surrogates
    } else if (c >= 0xF0 && c <= 0xF4) {
      length = 4;
      code = c & 0x07;
      if (c == 0xF0) lo = 0x90;  // overlong below U+10000
      if (c == 0xF4) hi = 0x8F;  // above U+10FFFF
    } else {
      return {Kind::kInvalidUtf8, i};  // a continuation byte with no lead, 0xC0/0xC1 (overlong) or 0xF5..0xFF
    }
    for (int k = 1; k < length; ++k) {
      if (i + k >= n) return {Kind::kInvalidUtf8, i + k};
      const unsigned char b = static_cast<unsigned char>(text[i + k]);
      if (b < (k == 1 ? lo : 0x80) || b > (k == 1 ? hi : 0xBF)) return {Kind::kInvalidUtf8, i + k};
      code = (code << 6) | (b & 0x3F);
    }
    if (!YamlPrintable(code)) return {Kind::kNonPrintable, i};
    i += length;
  }
  return {};
}

std::string DescribeByteAt(const std::string& text, std::size_t offset) {
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  char byte[8] = "end";
  if (offset < text.size()) std::snprintf(byte, sizeof(byte), "0x%02X", static_cast<unsigned char>(text[offset]));
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + " (byte " + byte + ")";
}

}  // namespace rattle
