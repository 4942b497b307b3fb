#include "fabplan/core/printable.hpp"

#include <cstddef>

namespace fabplan {
namespace {

// The length of the valid UTF-8 sequence at text[k] that is no control character, or 0.
std::size_t printable_sequence(std::string_view text, std::size_t k) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(k);
  if (lead >= 0x20 && lead < 0x7f) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80;  // the second byte's range, narrowed against overlong forms and surrogates
  unsigned char high = 0xbf;
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;
    if (lead == 0xed) high = 0x9f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;
    if (lead == 0xf4) high = 0x8f;
  } else {
    return 0;
  }
  if (k + length > text.size()) return 0;
  if (byte(k + 1) < low || byte(k + 1) > high) return 0;
  for (std::size_t i = 2; i < length; ++i)
    if (byte(k + i) < 0x80 || byte(k + i) > 0xbf) return 0;
  if (lead == 0xc2 && byte(k + 1) <= 0x9f) return 0;  // U+0080 to U+009F: the C1 controls
  return length;
}

}  // namespace

std::string printable(std::string_view text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size();) {
    if (const std::size_t n = printable_sequence(text, k); n > 0) {
      out.append(text.substr(k, n));
      k += n;
      continue;
    }
    const auto c = static_cast<unsigned char>(text[k++]);
    if (c == '\n') {
      out += "\\n";
    } else {
      out += "\\x";
      out += kHex[c >> 4U];
      out += kHex[c & 0xfU];
    }
  }
  return out;
}

}  // namespace fabplan
