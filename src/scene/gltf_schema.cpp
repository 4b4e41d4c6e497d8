// checkGltfSchema: a hand-written subset of the glTF 2.0 JSON schema (types and required keys).
#include "scene/gltf_schema.h"

#include <cstdint>
#include <cstring>
#include <functional>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_depth.h"
#include "scene/json_keys.h"

namespace penumbra::scene {

namespace {

using json = nlohmann::json;

enum class Kind { kIndex, kUint, kNumber, kString, kBool, kObject, kIndices, kNumbers, kStrings };

class Schema {
 public:
  explicit Schema(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& at, const std::string& what) const {
    throw InputError(path_ + ": " + at + ": " + what);
  }

  // An object with optional "extensions" (an object of objects) and "extras" (anything).
  void object(const json& o, const std::string& at) const {
    if (!o.is_object()) fail(at, "expected a JSON object");
    if (auto it = o.find("extensions"); it != o.end()) {
      if (!it->is_object()) fail(at + ".extensions", "expected a JSON object");
      for (auto e = it->begin(); e != it->end(); ++e)
        if (!e->is_object()) fail(at + ".extensions." + e.key(), "expected a JSON object");
    }
    field(o, "name", Kind::kString, at);
  }

  // Checks o[key] (when present, or always when required) has the given kind; `n` > 0 fixes
  // the length of an array.
  void field(const json& o, const char* key, Kind kind, const std::string& at, bool required = false,
             size_t n = 0) const {
    auto it = o.find(key);
    std::string where = at + "." + key;
    if (it == o.end()) {
      if (required) fail(at, std::string("missing required key \"") + key + "\"");
      return;
    }
    const json& v = *it;
    switch (kind) {
      case Kind::kIndex: if (!isIndex(v)) fail(where, "expected an index (integer >= 0)"); break;
      case Kind::kUint: if (!isUint(v)) fail(where, "expected an integer >= 0"); break;
      case Kind::kNumber: if (!v.is_number()) fail(where, "expected a number"); break;
      case Kind::kString: if (!v.is_string()) fail(where, "expected a string"); break;
      case Kind::kBool: if (!v.is_boolean()) fail(where, "expected true or false"); break;
      case Kind::kObject: object(v, where); break;
      case Kind::kIndices: array(v, where, n, [&](const json& e) { return isIndex(e); }, "indices"); break;
      case Kind::kNumbers: array(v, where, n, [](const json& e) { return e.is_number(); }, "numbers"); break;
      case Kind::kStrings: array(v, where, n, [](const json& e) { return e.is_string(); }, "strings"); break;
    }
  }

  // Calls check(element, "key[i]") for each element of the array o[key], if present.
  void each(const json& o, const char* key, const std::string& at,
            const std::function<void(const json&, const std::string&)>& check) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    std::string where = at.empty() ? std::string(key) : at + "." + key;
    if (!it->is_array()) fail(where, "expected an array");
    for (size_t i = 0; i < it->size(); ++i) check((*it)[i], where + "[" + std::to_string(i) + "]");
  }

  void textureInfo(const json& o, const char* key, const std::string& at, const char* extra) const {
    auto it = o.find(key);
    if (it == o.end()) return;
    std::string where = at + "." + key;
    object(*it, where);
    field(*it, "index", Kind::kIndex, where, true);
    field(*it, "texCoord", Kind::kUint, where);
    if (extra) field(*it, extra, Kind::kNumber, where);
  }

 private:
  static bool isUint(const json& v) {
    return v.is_number_unsigned() || (v.is_number_integer() && v.get<int64_t>() >= 0);
  }
  static bool isIndex(const json& v) { return isUint(v) && v.get<uint64_t>() <= INT32_MAX; }

  void array(const json& v, const std::string& at, size_t n, const std::function<bool(const json&)>& ok,
             const char* what) const {
    std::string expect = n ? "expected an array of " + std::to_string(n) + " " + what
                           : std::string("expected an array of ") + what;
    if (!v.is_array() || (n && v.size() != n)) fail(at, expect);
    for (const json& e : v)
      if (!ok(e)) fail(at, expect);
  }

  const std::string& path_;
};

void checkRoot(const Schema& s, const json& root) {
  if (!root.is_object()) s.fail("top level", "expected a JSON object");
  // glTF 1.0 files fail many checks below; say what they are instead.
  if (auto a = root.find("asset"); a != root.end() && a->is_object() && a->contains("version")) {
    const json& v = (*a)["version"];
    if (v.is_number() || (v.is_string() && !v.get<std::string>().starts_with("2")))
      s.fail("asset.version", "is " + (v.is_string() ? v.get<std::string>() : v.dump()) +
                                  ": penumbra reads glTF 2.0 only");
  }
  s.object(root, "glTF");
  s.field(root, "asset", Kind::kObject, "glTF", true);
  s.field(root["asset"], "version", Kind::kString, "asset", true);
  s.field(root, "scene", Kind::kIndex, "glTF");
  s.field(root, "extensionsUsed", Kind::kStrings, "glTF");
  s.field(root, "extensionsRequired", Kind::kStrings, "glTF");
  if (auto it = root.find("extensionsRequired"); it != root.end())
    for (const json& e : *it)
      if (e.get<std::string>() != "KHR_lights_punctual")
        s.fail("extensionsRequired", "requires " + e.get<std::string>() + ", which penumbra does not support");

  s.each(root, "scenes", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "nodes", Kind::kIndices, at);
  });
  s.each(root, "nodes", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    for (const char* k : {"camera", "mesh", "skin"}) s.field(o, k, Kind::kIndex, at);
    s.field(o, "children", Kind::kIndices, at);
    s.field(o, "matrix", Kind::kNumbers, at, false, 16);
    s.field(o, "rotation", Kind::kNumbers, at, false, 4);
    s.field(o, "scale", Kind::kNumbers, at, false, 3);
    s.field(o, "translation", Kind::kNumbers, at, false, 3);
    s.field(o, "weights", Kind::kNumbers, at);
    if (o.contains("matrix") && (o.contains("translation") || o.contains("rotation") || o.contains("scale")))
      s.fail(at, "has both matrix and translation/rotation/scale");
    if (o.contains("extensions") && o["extensions"].contains("KHR_lights_punctual"))
      s.field(o["extensions"]["KHR_lights_punctual"], "light", Kind::kIndex,
              at + ".extensions.KHR_lights_punctual", true);
  });
  s.each(root, "meshes", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "weights", Kind::kNumbers, at);
    if (!o.contains("primitives")) s.fail(at, "missing required key \"primitives\"");
    s.each(o, "primitives", at, [&](const json& p, const std::string& pat) {
      s.object(p, pat);
      s.field(p, "attributes", Kind::kObject, pat, true);
      for (auto a = p["attributes"].begin(); a != p["attributes"].end(); ++a)
        if (!a->is_number_unsigned() || a->get<uint64_t>() > INT32_MAX)
          s.fail(pat + ".attributes." + a.key(), "expected an index (integer >= 0)");
      for (const char* k : {"indices", "material"}) s.field(p, k, Kind::kIndex, pat);
      s.field(p, "mode", Kind::kUint, pat);
      s.each(p, "targets", pat, [&](const json& t, const std::string& tat) { s.object(t, tat); });
    });
  });
  s.each(root, "accessors", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "bufferView", Kind::kIndex, at);
    s.field(o, "byteOffset", Kind::kUint, at);
    s.field(o, "componentType", Kind::kUint, at, true);
    s.field(o, "normalized", Kind::kBool, at);
    s.field(o, "count", Kind::kUint, at, true);
    s.field(o, "type", Kind::kString, at, true);
    s.field(o, "max", Kind::kNumbers, at);
    s.field(o, "min", Kind::kNumbers, at);
    s.field(o, "sparse", Kind::kObject, at);
  });
  s.each(root, "bufferViews", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "buffer", Kind::kIndex, at, true);
    s.field(o, "byteLength", Kind::kUint, at, true);
    for (const char* k : {"byteOffset", "byteStride", "target"}) s.field(o, k, Kind::kUint, at);
  });
  s.each(root, "buffers", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "uri", Kind::kString, at);
    s.field(o, "byteLength", Kind::kUint, at, true);
  });
  s.each(root, "materials", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "pbrMetallicRoughness", Kind::kObject, at);
    if (auto it = o.find("pbrMetallicRoughness"); it != o.end()) {
      std::string pat = at + ".pbrMetallicRoughness";
      s.field(*it, "baseColorFactor", Kind::kNumbers, pat, false, 4);
      s.field(*it, "metallicFactor", Kind::kNumber, pat);
      s.field(*it, "roughnessFactor", Kind::kNumber, pat);
      s.textureInfo(*it, "baseColorTexture", pat, nullptr);
      s.textureInfo(*it, "metallicRoughnessTexture", pat, nullptr);
    }
    s.textureInfo(o, "normalTexture", at, "scale");
    s.textureInfo(o, "occlusionTexture", at, "strength");
    s.textureInfo(o, "emissiveTexture", at, nullptr);
    s.field(o, "emissiveFactor", Kind::kNumbers, at, false, 3);
    s.field(o, "alphaMode", Kind::kString, at);
    s.field(o, "alphaCutoff", Kind::kNumber, at);
    s.field(o, "doubleSided", Kind::kBool, at);
  });
  s.each(root, "textures", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "sampler", Kind::kIndex, at);
    s.field(o, "source", Kind::kIndex, at);
  });
  s.each(root, "images", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "uri", Kind::kString, at);
    s.field(o, "mimeType", Kind::kString, at);
    s.field(o, "bufferView", Kind::kIndex, at);
  });
  s.each(root, "samplers", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    for (const char* k : {"magFilter", "minFilter", "wrapS", "wrapT"}) s.field(o, k, Kind::kUint, at);
  });
  s.each(root, "cameras", "", [&](const json& o, const std::string& at) {
    s.object(o, at);
    s.field(o, "type", Kind::kString, at, true);
    for (const char* k : {"perspective", "orthographic"}) {
      s.field(o, k, Kind::kObject, at);
      if (auto it = o.find(k); it != o.end())
        for (const char* n : {"aspectRatio", "yfov", "xmag", "ymag", "zfar", "znear"})
          s.field(*it, n, Kind::kNumber, at + "." + k);
    }
  });
  for (const char* k : {"skins", "animations"})
    s.each(root, k, "", [&](const json& o, const std::string& at) { s.object(o, at); });
  if (root.contains("extensions") && root["extensions"].contains("KHR_lights_punctual")) {
    const json& ext = root["extensions"]["KHR_lights_punctual"];
    s.each(ext, "lights", "extensions.KHR_lights_punctual", [&](const json& o, const std::string& at) {
      s.object(o, at);
      s.field(o, "type", Kind::kString, at, true);
      s.field(o, "color", Kind::kNumbers, at, false, 3);
      s.field(o, "intensity", Kind::kNumber, at);
      s.field(o, "range", Kind::kNumber, at);
      s.field(o, "spot", Kind::kObject, at);
    });
  }
}

// The JSON chunk of a GLB container (glTF 2.0 spec, section "Binary glTF Layout").
std::string glbJson(const Schema& s, const std::string& bytes) {
  auto u32 = [&](size_t at) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + at, 4);
    return v;
  };
  if (bytes.size() < 20 || bytes.compare(0, 4, "glTF") != 0) s.fail("GLB header", "not a binary glTF file");
  if (u32(4) != 2) s.fail("GLB header", "version " + std::to_string(u32(4)) + ": penumbra reads glTF 2.0 only");
  uint32_t length = u32(12);
  if (u32(16) != 0x4E4F534Au) s.fail("GLB header", "first chunk is not JSON");
  if (length > bytes.size() - 20) s.fail("GLB header", "JSON chunk runs past the end of the file");
  return bytes.substr(20, length);
}

// A glTF's sizes, counted by a SAX scan that builds nothing and stops at the first cap passed:
// the lengths of the top-level arrays whose entries parsers allocate one by one, so that a
// file of 10^7 unused nodes is refused before any parser holds it. (What an accessor's
// "count" would allocate is bounded later by its buffer view, whose buffer is a file read.)
// The same scan finds a key given twice in one object (KeyTracker), so the text is walked once.
class CapScan : public KeyScan {
 public:
  std::string over;  // which cap was passed: "<what>: <value> ..."

 private:
  void keyed(const std::string& k) override {
    if (depth_ == 1) top_ = k;
  }
  // Entering an object or array: an element of a top-level array when at depth 2.
  bool opened() override {
    if (++depth_ == 3 && (top_ == "nodes" || top_ == "accessors" || top_ == "meshes")) {
      size_t& n = top_ == "nodes" ? nodes_ : top_ == "accessors" ? accessors_ : meshes_;
      if (++n > kMaxGltfElements) return pass(top_, n, kMaxGltfElements, "entries");
    }
    return true;
  }
  bool closed() override {
    --depth_;
    return true;
  }
  bool pass(const std::string& what, uint64_t value, uint64_t cap, const char* unit) {
    over = what + ": more than " + std::to_string(cap) + " " + unit + " (" + std::to_string(value) + " so far)";
    return false;
  }
  int depth_ = 0;
  std::string top_;
  size_t nodes_ = 0, accessors_ = 0, meshes_ = 0;
};

}  // namespace

void checkGltfSchema(const std::string& path, const std::string& bytes, bool binary) {
  Schema s(path);
  json root;
  std::string chunk;
  std::string_view text = binary ? std::string_view(chunk = glbJson(s, bytes)) : std::string_view(bytes);
  checkJsonDepth(path, text);  // before nlohmann, and before tinygltf converts extras recursively
  CapScan caps;
  json::sax_parse(text.begin(), text.end(), &caps, nlohmann::detail::input_format_t::json, false);
  if (!caps.over.empty()) throw InputError(path + ": " + caps.over + ", past the limit on glTF sizes");
  if (!caps.duplicate.empty()) throw InputError(path + ": " + caps.duplicate + ": given twice in one object");
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);
    s.fail("invalid JSON", what);
  }
  checkRoot(s, root);
}

}  // namespace penumbra::scene
