// Keys given twice in one JSON object, found by a scan before the parse (nlohmann keeps the last).
#pragma once
#include <string>
#include <string_view>

namespace penumbra::scene {

// Where the first object of `text` that has a key twice is, and the key: "lights" for the top
// level, "models[2].path" inside; "" when there is none or the text is not JSON (the parse
// that follows reports that).
std::string duplicateKey(std::string_view text);

}  // namespace penumbra::scene
