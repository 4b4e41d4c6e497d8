// KeyTracker and duplicateKey: a SAX scan keeping, per open object, the keys seen so far.
#include "scene/json_keys.h"

#include <nlohmann/json.hpp>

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

namespace {

using json = nlohmann::json;

class KeyScan : public nlohmann::json_sax<json> {
 public:
  std::string found;  // the path of the repeated key

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return keys_.open(true), true; }
  bool start_array(std::size_t) override { return keys_.open(false), true; }
  bool end_object() override { return keys_.close(), true; }
  bool end_array() override { return keys_.close(), true; }
  bool key(string_t& k) override {
    if (keys_.key(k)) return true;
    found = keys_.path();
    return false;  // stop: one is enough
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  bool value() {
    keys_.value();
    return true;
  }
  KeyTracker keys_;
};

}  // namespace

std::string duplicateKey(std::string_view text) {
  KeyScan scan;
  json::sax_parse(text.begin(), text.end(), &scan, nlohmann::detail::input_format_t::json, false);
  return scan.found;
}

}  // namespace penumbra::scene
