// jsonDepth: one pass over the bytes, counting brackets outside strings.
#include "core/json_depth.h"

#include <algorithm>

#include "core/error.h"

namespace penumbra {

JsonDepth jsonDepth(std::string_view text, int limit) {
  JsonDepth r;
  int depth = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (inString) {
      if (c == '\\') ++i;  // the escaped character cannot end the string
      else if (c == '"') inString = false;
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      r.depth = std::max(r.depth, ++depth);
      if (depth > limit && r.overAt == std::string_view::npos) r.overAt = i;
    } else if (c == ']' || c == '}') {
      depth = std::max(depth - 1, 0);
    }
  }
  return r;
}

void checkJsonDepth(const std::string& path, std::string_view text, int limit) {
  auto where = [&](size_t at) {
    size_t line = 1 + std::count(text.begin(), text.begin() + at, '\n');
    size_t lineStart = text.rfind('\n', at);
    size_t column = at - (lineStart == std::string_view::npos ? 0 : lineStart + 1) + 1;
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
  };
  if (size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw InputError(path + ": a NUL byte at " + where(nul) + " (JSON text has none)");
  JsonDepth d = jsonDepth(text, limit);
  if (d.overAt == std::string_view::npos) return;
  throw InputError(path + ": JSON nested deeper than " + std::to_string(limit) + " levels (" + where(d.overAt) + ")");
}

}  // namespace penumbra
