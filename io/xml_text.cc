#include "io/xml_text.h"

#include <cstdio>

#include "core/error.h"

namespace mcsp {
namespace {

// Length of the well-formed UTF-8 sequence at text[i], or 0 if it is not one.
size_t SequenceLength(const std::string& text, size_t i) {
  const auto byte = [&](size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b = byte(i);
  if (b < 0x80) return 1;
  size_t n = 0;
  unsigned char lo = 0x80, hi = 0xbf;  // the allowed range of the second byte
  if (b >= 0xc2 && b <= 0xdf) {
    n = 2;
  } else if (b >= 0xe0 && b <= 0xef) {
    n = 3;
    if (b == 0xe0) lo = 0xa0;  // overlong
    if (b == 0xed) hi = 0x9f;  // surrogates
  } else if (b >= 0xf0 && b <= 0xf4) {
    n = 4;
    if (b == 0xf0) lo = 0x90;  // overlong
    if (b == 0xf4) hi = 0x8f;  // past U+10FFFF
  } else {
    return 0;
  }
  if (i + n > text.size()) return 0;
  if (byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xbf) return 0;
  return n;
}

}  // namespace

void CheckXmlText(const std::string& text, const std::string& source) {
  size_t line = 1, column = 1;
  for (size_t i = 0; i < text.size();) {
    const size_t n = text[i] == '\0' ? 0 : SequenceLength(text, i);
    if (n == 0) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02x", static_cast<unsigned char>(text[i]));
      throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                       ": byte " + hex +
                       (text[i] == '\0' ? " (NUL) in XML text" : " is not UTF-8 text here"));
    }
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += n;
  }
}

void CheckNoPercentOutsideComments(const std::string& text, const std::string& source) {
  size_t line = 1, column = 1;
  bool in_comment = false;
  for (size_t i = 0; i < text.size(); ++i) {
    if (!in_comment && text.compare(i, 4, "<!--") == 0) {
      in_comment = true;
    } else if (in_comment && text.compare(i, 3, "-->") == 0) {
      in_comment = false;
    } else if (!in_comment && text[i] == '%') {
      throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                       ": '%' outside a comment; mcsp does not accept it in URDF text, because "
                       "urdfdom uses some attribute values as printf formats");
    }
    // Columns count characters: continuation bytes of UTF-8 (checked first) do not advance.
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xc0) != 0x80) {
      ++column;
    }
  }
}

}  // namespace mcsp
