// A nesting-depth limit for JSON (and no NUL bytes), checked by a flat scan before any
// recursive parser sees it.
#pragma once
#include <string>
#include <string_view>

namespace penumbra {

// Deeper than this, a JSON file is hostile: recursive parsers (tinygltf's extras) overflow the stack.
constexpr int kMaxJsonDepth = 256;

// The deepest nesting of arrays and objects in `text` (0 for a scalar), and the byte offset
// where it first goes past `limit` (npos if it never does). Brackets inside strings do not
// count. Does not validate the JSON otherwise.
struct JsonDepth {
  int depth = 0;
  size_t overAt = std::string_view::npos;
};
JsonDepth jsonDepth(std::string_view text, int limit = kMaxJsonDepth);

// Throws InputError "<path>: JSON nested deeper than 256 levels (line L, column C)", or
// "<path>: a NUL byte at line L, column C (JSON text has none)": nlohmann's parser takes a NUL
// for the end of its input, so "{...}\0anything" would parse as the object alone.
void checkJsonDepth(const std::string& path, std::string_view text, int limit = kMaxJsonDepth);

}  // namespace penumbra
