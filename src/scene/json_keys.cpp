// KeyTracker, KeyScan and duplicateKey: a SAX scan keeping, per open object, the keys seen so far.
#include "scene/json_keys.h"

namespace penumbra::scene {

bool KeyTracker::key(const std::string& k) {
  Level& l = stack_.back();
  l.key = k;
  return l.keys.insert(k).second;
}

std::string KeyTracker::path() const {
  std::string p;
  for (const Level& l : stack_) {
    if (l.object) p += (p.empty() ? "" : ".") + l.key;
    else p += "[" + std::to_string(l.index) + "]";
  }
  return p;
}

bool KeyScan::key(string_t& k) {
  keyed(k);
  if (keys_.key(k)) return true;
  duplicate = keys_.path();
  return false;  // stop: one is enough
}

std::string duplicateKey(std::string_view text) {
  KeyScan scan;
  nlohmann::json::sax_parse(text.begin(), text.end(), &scan, nlohmann::detail::input_format_t::json, false);
  return scan.duplicate;
}

}  // namespace penumbra::scene
