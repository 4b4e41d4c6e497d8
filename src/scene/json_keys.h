// Keys given twice in one JSON object, found by a scan before the parse (nlohmann keeps the last).
#pragma once
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace penumbra::scene {

// The keys of every open object while a SAX scan walks a JSON text: the scan calls these at
// its events (value() for each scalar); key() returns false at a key its object already has,
// and path() then names where: "lights" for the top level, "models[2].path" inside.
class KeyTracker {
 public:
  void value() { element(); }
  void open(bool object) {
    element();
    stack_.push_back({object, {}, {}, -1});
  }
  void close() { stack_.pop_back(); }
  bool key(const std::string& k);
  std::string path() const;

 private:
  struct Level {
    bool object = false;
    std::set<std::string> keys;
    std::string key;  // object: the current member's key
    long index = -1;  // array: the current element's index
  };
  void element() {  // a value starts: in an array, the next element
    if (!stack_.empty() && !stack_.back().object) ++stack_.back().index;
  }
  std::vector<Level> stack_;
};

// A SAX scan that builds nothing and stops at the first key given twice in one object
// (`duplicate` then holds its KeyTracker::path). A scan that also measures the text derives
// from it and hooks the openings, closings and keys; a hook returning false stops the scan.
class KeyScan : public nlohmann::json_sax<nlohmann::json> {
 public:
  std::string duplicate;

  bool null() override { return value(); }
  bool boolean(bool) override { return value(); }
  bool number_integer(number_integer_t) override { return value(); }
  bool number_unsigned(number_unsigned_t) override { return value(); }
  bool number_float(number_float_t, const string_t&) override { return value(); }
  bool string(string_t&) override { return value(); }
  bool binary(binary_t&) override { return value(); }
  bool start_object(std::size_t) override { return keys_.open(true), opened(); }
  bool start_array(std::size_t) override { return keys_.open(false), opened(); }
  bool end_object() override { return keys_.close(), closed(); }
  bool end_array() override { return keys_.close(), closed(); }
  bool key(string_t& k) override;
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override {
    return false;  // the DOM parse that follows reports it
  }

 protected:
  virtual bool opened() { return true; }  // an object or array has begun
  virtual bool closed() { return true; }  // and ended
  virtual void keyed(const std::string&) {}

 private:
  bool value() {
    keys_.value();
    return true;
  }
  KeyTracker keys_;
};

// Where the first object of `text` that has a key twice is, and the key (KeyTracker::path);
// "" when there is none or the text is not JSON (the parse that follows reports that).
std::string duplicateKey(std::string_view text);

}  // namespace penumbra::scene
