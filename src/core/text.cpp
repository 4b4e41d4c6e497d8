// printable: escape control bytes and invalid UTF-8, then cut long text in the middle.
#include "core/text.h"

#include <cstdio>

namespace penumbra {

namespace {

// Length of the valid UTF-8 sequence starting at s[i], or 0 if it is not one.
size_t utf8Length(std::string_view s, size_t i) {
  auto byte = [&](size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char c = byte(i);
  size_t n = c >= 0xF0 && c <= 0xF4 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 && c < 0xE0 ? 2 : 0;
  if (n == 0 || c > 0xF4 || i + n > s.size()) return 0;
  for (size_t k = 1; k < n; ++k)
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
  unsigned char d = byte(i + 1);
  if ((c == 0xE0 && d < 0xA0) || (c == 0xED && d >= 0xA0) || (c == 0xF0 && d < 0x90) || (c == 0xF4 && d >= 0x90))
    return 0;  // overlong, a surrogate, or past U+10FFFF
  return n;
}

// Where to cut `s` at or before `at` without splitting an escape or a UTF-8 sequence.
size_t safeCut(const std::string& s, size_t at, bool forward) {
  auto continuation = [&](size_t k) { return (static_cast<unsigned char>(s[k]) & 0xC0) == 0x80; };
  while (at > 0 && at < s.size() && continuation(at)) at += forward ? 1 : -1;
  return at;
}

}  // namespace

std::string printable(std::string_view s, size_t maxChars) {
  std::string out;
  out.reserve(s.size());
  for (size_t i = 0; i < s.size();) {
    unsigned char c = static_cast<unsigned char>(s[i]);
    if (c >= 0x20 && c < 0x7F) {
      out += static_cast<char>(c);
      ++i;
      continue;
    }
    if (c >= 0x80) {
      if (size_t n = utf8Length(s, i)) {
        // C1 controls (U+0080..U+009F) are control characters too.
        if (!(c == 0xC2 && static_cast<unsigned char>(s[i + 1]) < 0xA0)) {
          out.append(s.substr(i, n));
          i += n;
          continue;
        }
      }
    }
    switch (c) {
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default: {
        char b[8];
        std::snprintf(b, sizeof b, "\\x%02x", c);
        out += b;
      }
    }
    ++i;
  }
  if (maxChars < 8 || out.size() <= maxChars) return out;
  size_t half = (maxChars - 3) / 2;
  size_t head = safeCut(out, half, false);
  size_t tail = safeCut(out, out.size() - half, true);
  // Do not cut inside an escape like \x1b: back up to before its backslash.
  for (size_t k = head > 4 ? head - 4 : 0; k < head; ++k)
    if (out[k] == '\\') head = k;
  return out.substr(0, head) + "..." + out.substr(tail);
}

std::string xmlEscape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace penumbra
