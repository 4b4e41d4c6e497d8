// duplicateKey: a SAX scan keeping, per open object, the keys seen so far.
#include "scene/json_keys.h"

#include <nlohmann/json.hpp>

#include <set>
#include <vector>

namespace penumbra::scene {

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
  bool start_object(std::size_t) override { return open(true); }
  bool start_array(std::size_t) override { return open(false); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    Level& l = stack_.back();
    l.key = k;
    if (!l.keys.insert(k).second) {
      found = path();
      return false;  // stop: one is enough
    }
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Level {
    bool object = false;
    std::set<std::string> keys;
    std::string key;  // object: the current member's key
    long index = -1;  // array: the current element's index
  };
  // A value starts: in an array, the next element.
  void element() {
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
  }
  bool value() {
    element();
    return true;
  }
  bool open(bool object) {
    element();
    stack_.push_back({object, {}, {}, -1});
    return true;
  }
  bool close() {
    stack_.pop_back();
    return true;
  }
  std::string path() const {
    std::string p;
    for (const Level& l : stack_) {
      if (l.object) p += (p.empty() ? "" : ".") + l.key;
      else p += "[" + std::to_string(l.index) + "]";
    }
    return p;
  }
  std::vector<Level> stack_;
};

}  // namespace

std::string duplicateKey(std::string_view text) {
  KeyScan scan;
  json::sax_parse(text.begin(), text.end(), &scan, nlohmann::detail::input_format_t::json, false);
  return scan.found;
}

}  // namespace penumbra::scene
