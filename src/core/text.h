// Making untrusted text safe to print on one terminal line, or to put in XML and HTML.
#pragma once
#include <string>
#include <string_view>

namespace penumbra {

// `s` with control characters escaped (\n, \t, \x1b, ...), bytes that are not valid UTF-8
// escaped as \xNN, and, when the result is longer than maxChars, its middle cut to "...",
// keeping the start (the file) and the end (the problem). Valid UTF-8 is kept as is.
std::string printable(std::string_view s, size_t maxChars = 600);

// `s` with &, <, > and " replaced by their entities: text for XML (SVG) and HTML.
std::string xmlEscape(std::string_view s);

}  // namespace penumbra
