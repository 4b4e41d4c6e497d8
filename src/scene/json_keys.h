// Keys given twice in one JSON object, found by a scan before the parse (nlohmann keeps the last).
#pragma once
#include <set>
#include <string>
#include <string_view>
#include <vector>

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

// Where the first object of `text` that has a key twice is, and the key (KeyTracker::path);
// "" when there is none or the text is not JSON (the parse that follows reports that).
std::string duplicateKey(std::string_view text);

}  // namespace penumbra::scene
