// parseSceneFile: every key checked (names, types, ranges, finiteness) before it is used.
#include "scene/scene_file.h"

#include <cfloat>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/json_depth.h"
#include "core/text_file.h"
#include "scene/gltf_loader.h"
#include "scene/json_keys.h"
#include "scene/shapes.h"

namespace penumbra::scene {

namespace {

using json = nlohmann::json;
using Keys = std::initializer_list<const char*>;

std::string sub(const std::string& at, const std::string& key) { return at.empty() ? key : at + "." + key; }

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& at, const std::string& what) const {
    throw InputError(path_ + ": " + (at.empty() ? "" : at + ": ") + what);
  }

  // o must be an object whose keys are all in `allowed`; a key in `elsewhere` is valid in
  // another kind of entry, and the message says so.
  void keys(const json& o, const std::string& at, Keys allowed, Keys elsewhere = {},
            const std::string& kind = "") const {
    object(o, at);
    auto in = [](Keys ks, const std::string& k) {
      for (const char* a : ks)
        if (k == a) return true;
      return false;
    };
    for (auto it = o.begin(); it != o.end(); ++it) {
      if (in(allowed, it.key())) continue;
      if (in(elsewhere, it.key())) fail(at, "key \"" + it.key() + "\" does not apply to " + kind);
      fail(at, "unknown key \"" + it.key() + "\"");
    }
  }

  void object(const json& o, const std::string& at) const {
    if (!o.is_object()) fail(at, std::string("expected a JSON object, got ") + o.type_name());
  }

  const json& require(const json& o, const char* key, const std::string& at) const {
    auto it = o.find(key);
    if (it == o.end()) fail(at, std::string("missing required key \"") + key + "\"");
    return *it;
  }

  float number(const json& v, const std::string& at) const { return static_cast<float>(numberD(v, at)); }
  double numberD(const json& v, const std::string& at) const {
    if (!v.is_number()) fail(at, std::string("expected a number, got ") + v.type_name());
    double d = v.get<double>();
    if (!std::isfinite(d) || std::abs(d) > FLT_MAX) fail(at, "must be a finite number");
    return d;
  }

  // A position in world coordinates (3 numbers), read in double and returned relative to the
  // scene's local origin (Scene::origin), so float keeps its precision near the scene.
  glm::vec3 point(const json& v, const std::string& at) const {
    if (!v.is_array() || v.size() != 3) fail(at, "expected an array of 3 numbers");
    glm::dvec3 w(0.0);
    for (int i = 0; i < 3; ++i) w[i] = numberD(v[i], at + "[" + std::to_string(i) + "]");
    return glm::vec3(w - origin);
  }
  glm::dvec3 origin{0.0};

  template <int N>
  glm::vec<N, float> vec(const json& v, const std::string& at) const {
    if (!v.is_array() || v.size() != N) fail(at, "expected an array of " + std::to_string(N) + " numbers");
    glm::vec<N, float> out;
    for (int i = 0; i < N; ++i) out[i] = number(v[i], at + "[" + std::to_string(i) + "]");
    return out;
  }

  std::string string(const json& v, const std::string& at) const {
    if (!v.is_string()) fail(at, std::string("expected a string, got ") + v.type_name());
    return v.get<std::string>();
  }

  bool boolean(const json& v, const std::string& at) const {
    if (!v.is_boolean()) fail(at, std::string("expected true or false, got ") + v.type_name());
    return v.get<bool>();
  }

  const std::string& path() const { return path_; }

 private:
  const std::string& path_;
};

template <int N>
std::string show(const glm::vec<N, float>& v) {
  std::string s = "[";
  for (int i = 0; i < N; ++i) {
    char b[32];
    std::snprintf(b, sizeof b, "%s%g", i ? ", " : "", v[i]);
    s += b;
  }
  return s + "]";
}

// "line L, column C" of the first occurrence of `token` in `text`, or "" when absent.
std::string positionOf(const std::string& text, const std::string& token) {
  size_t at = token.empty() ? std::string::npos : text.find(token);
  if (at == std::string::npos) return "";
  size_t line = 1 + std::count(text.begin(), text.begin() + at, '\n');
  size_t lineStart = text.rfind('\n', at);
  size_t column = at - (lineStart == std::string::npos ? 0 : lineStart + 1) + 1;
  return "line " + std::to_string(line) + ", column " + std::to_string(column) + ": ";
}

json parseJson(const Reader& r, const std::string& text) {
  checkJsonDepth(r.path(), text);
  try {
    // Keys given twice: nlohmann would keep the last and drop the first without a word.
    if (std::string dup = duplicateKey(text); !dup.empty()) r.fail(dup, "given twice in one object");
    return json::parse(text);
  } catch (const json::exception& e) {
    std::string what = e.what();
    if (auto p = what.find("] "); p != std::string::npos) what = what.substr(p + 2);  // drop "[json.exception..]"
    // Overflow ("number overflow parsing '1e999'") carries no position: find the token.
    std::string where;
    if (auto q = what.find('\''); e.id == 406 && q != std::string::npos)
      where = positionOf(text, what.substr(q + 1, what.find('\'', q + 1) - q - 1));
    r.fail("", "invalid JSON: " + where + what);
  }
}

glm::mat4 readPlacement(const Reader& r, const json& o, const std::string& at) {
  bool trs = o.contains("scale") || o.contains("rotation_deg") || o.contains("translation");
  if (o.contains("matrix")) {
    if (trs) r.fail(at, "has both \"matrix\" and \"scale\"/\"rotation_deg\"/\"translation\": use one or the other");
    const json& v = o["matrix"];
    std::string mat = sub(at, "matrix");
    if (!v.is_array() || v.size() != 16) r.fail(mat, "expected an array of 16 numbers (column-major)");
    float a[16];
    for (int i = 0; i < 16; ++i) {
      double e = r.numberD(v[i], mat + "[" + std::to_string(i) + "]");
      if (i >= 12 && i <= 14) e -= r.origin[i - 12];  // the translation, made local
      a[i] = static_cast<float>(e);
    }
    if (std::abs(a[3]) > 1e-6f || std::abs(a[7]) > 1e-6f || std::abs(a[11]) > 1e-6f || std::abs(a[15] - 1.0f) > 1e-6f)
      r.fail(mat, "must be affine: elements 3, 7 and 11 must be 0 and element 15 must be 1 (column-major: "
                  "the translation is elements 12-14)");
    glm::mat4 m = glm::make_mat4(a);
    float det = glm::determinant(glm::mat3(m));
    if (!(std::abs(det) > 0.0f) || !std::isfinite(det)) r.fail(mat, "is singular");
    return m;
  }
  glm::vec3 scale(1.0f), rot(0.0f), t(0.0f);
  if (auto it = o.find("scale"); it != o.end()) {
    std::string s = sub(at, "scale");
    if (it->is_number()) scale = glm::vec3(r.number(*it, s));
    else if (it->is_array() && it->size() == 3) scale = r.vec<3>(*it, s);
    else r.fail(s, "expected 3 numbers or one number");
    if (scale.x == 0.0f || scale.y == 0.0f || scale.z == 0.0f) r.fail(s, "must be non-zero, got " + show(scale));
  }
  if (auto it = o.find("rotation_deg"); it != o.end()) rot = r.vec<3>(*it, sub(at, "rotation_deg"));
  if (auto it = o.find("translation"); it != o.end()) t = r.point(*it, sub(at, "translation"));
  else t = glm::vec3(-r.origin);
  return placementMatrix(scale, rot, t);
}

void readShape(const Reader& r, const json& o, const std::string& at, const glm::mat4& m, Scene& scene) {
  std::string shape = r.string(o["shape"], sub(at, "shape"));
  if (shape != "plane" && shape != "box")
    r.fail(sub(at, "shape"), "unknown shape \"" + shape + "\" (expected \"plane\" or \"box\")");
  int material = -1;
  if (auto it = o.find("color"); it != o.end()) {
    glm::vec3 c = r.vec<3>(*it, sub(at, "color"));
    if (glm::any(glm::lessThan(c, glm::vec3(0.0f))) || glm::any(glm::greaterThan(c, glm::vec3(1.0f))))
      r.fail(sub(at, "color"), "must be in [0, 1] (linear base colour), got " + show(c));
    material = static_cast<int>(scene.materials.size());
    scene.materials.push_back(Material{glm::vec4(c, 1.0f), -1});
  }
  const json& size = r.require(o, "size", at);
  if (shape == "plane") {
    glm::vec2 s = r.vec<2>(size, sub(at, "size"));
    if (!(s.x > 0.0f && s.y > 0.0f)) r.fail(sub(at, "size"), "must be positive, got " + show(s));
    scene.meshes.push_back(makePlane(s.x, s.y, m, material));
  } else {
    glm::vec3 s = r.vec<3>(size, sub(at, "size"));
    if (!(s.x > 0.0f && s.y > 0.0f && s.z > 0.0f)) r.fail(sub(at, "size"), "must be positive, got " + show(s));
    scene.meshes.push_back(makeBox(s, m, material));
  }
}

void readModel(const Reader& r, const json& o, const std::string& at, Scene& scene) {
  r.object(o, at);
  bool isPath = o.contains("path"), isShape = o.contains("shape");
  if (isPath && isShape) r.fail(at, "has both \"path\" and \"shape\"");
  if (!isPath && !isShape) r.fail(at, "needs \"path\" (a glTF file) or \"shape\" (\"plane\" or \"box\")");
  if (isPath)
    r.keys(o, at, {"path", "matrix", "scale", "rotation_deg", "translation", "double_sided"}, {"size", "color"},
           "a glTF model");
  else
    r.keys(o, at, {"shape", "size", "color", "matrix", "scale", "rotation_deg", "translation", "double_sided"});
  glm::mat4 m = readPlacement(r, o, at);
  size_t first = scene.meshes.size();
  if (isShape) {
    readShape(r, o, at, m, scene);
  } else {
    std::string file = r.string(o["path"], sub(at, "path"));
    if (file.empty()) r.fail(sub(at, "path"), "must not be empty");
    std::filesystem::path p(file);
    std::string resolved = p.is_absolute() ? file : (std::filesystem::path(r.path()).parent_path() / p).string();
    try {
      appendGltf(resolved, m, scene);  // the model's own lights and cameras are not used
    } catch (const InputError& e) {
      throw InputError(std::string(e.what()) + " (" + at + " of " + r.path() + ")");
    }
  }
  // "double_sided" overrides the shapes' default (true) and the glTF materials' doubleSided.
  if (auto it = o.find("double_sided"); it != o.end()) {
    const bool two = r.boolean(*it, sub(at, "double_sided"));
    for (size_t i = first; i < scene.meshes.size(); ++i) scene.meshes[i].doubleSided = two;
  }
  for (size_t i = first; i < scene.meshes.size(); ++i) {
    const Mesh& mesh = scene.meshes[i];
    bool ok = std::all_of(mesh.positions.begin(), mesh.positions.end(), [](auto& v) { return isFinite(v); }) &&
              std::all_of(mesh.normals.begin(), mesh.normals.end(), [](auto& v) { return isFinite(v); });
    if (!ok) r.fail(at, "geometry is not finite after placement");
  }
}

Light readLight(const Reader& r, const json& o, const std::string& at) {
  r.object(o, at);
  std::string type = r.string(r.require(o, "type", at), sub(at, "type"));
  Light l;
  Keys all = {"type", "position", "direction", "up", "size", "radius", "color", "intensity", "shadows", "shadow_mode"};
  if (type == "rect") {
    l.type = LightType::kRect;
    r.keys(o, at, {"type", "position", "direction", "up", "size", "color", "intensity", "shadows", "shadow_mode"}, all,
           "a rect light");
  } else if (type == "disk") {
    l.type = LightType::kDisk;
    r.keys(o, at, {"type", "position", "direction", "radius", "color", "intensity", "shadows", "shadow_mode"}, all,
           "a disk light");
  } else if (type == "point") {
    l.type = LightType::kPoint;
    r.keys(o, at, {"type", "position", "color", "intensity", "shadows", "shadow_mode"}, all, "a point light");
  } else {
    r.fail(sub(at, "type"), "unknown light type \"" + type + "\" (expected \"rect\", \"disk\" or \"point\")");
  }
  l.position = r.point(r.require(o, "position", at), sub(at, "position"));
  if (l.isArea()) {
    l.direction = r.vec<3>(r.require(o, "direction", at), sub(at, "direction"));
    if (!(glm::length(l.direction) > 0.0f)) r.fail(sub(at, "direction"), "must be non-zero");
  }
  if (l.type == LightType::kRect) {
    l.up = r.vec<3>(r.require(o, "up", at), sub(at, "up"));
    if (!(glm::length(l.up) > 0.0f)) r.fail(sub(at, "up"), "must be non-zero");
    l.size = r.vec<2>(r.require(o, "size", at), sub(at, "size"));
    if (!(l.size.x > 0.0f && l.size.y > 0.0f)) r.fail(sub(at, "size"), "must be positive, got " + show(l.size));
  } else if (l.type == LightType::kDisk) {
    l.radius = r.number(r.require(o, "radius", at), sub(at, "radius"));
    if (!(l.radius > 0.0f)) r.fail(sub(at, "radius"), "must be positive");
    // A disk's in-plane orientation is free: pick an up that is not parallel to its axis.
    glm::vec3 d = glm::normalize(l.direction);
    l.up = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
  }
  if (auto it = o.find("color"); it != o.end()) {
    l.color = r.vec<3>(*it, sub(at, "color"));
    if (glm::any(glm::lessThan(l.color, glm::vec3(0.0f)))) r.fail(sub(at, "color"), "must be >= 0");
  }
  if (auto it = o.find("intensity"); it != o.end()) {
    l.intensity = r.number(*it, sub(at, "intensity"));
    if (l.intensity < 0.0f) r.fail(sub(at, "intensity"), "must be >= 0");
  }
  if (auto it = o.find("shadows"); it != o.end()) l.shadows = r.boolean(*it, sub(at, "shadows"));
  if (auto it = o.find("shadow_mode"); it != o.end()) {
    std::string m = r.string(*it, sub(at, "shadow_mode"));
    std::optional<ShadowMode> mode = parseShadowMode(m);
    if (!mode) r.fail(sub(at, "shadow_mode"), "unknown mode \"" + m + "\" (expected auto, soft, hard or off)");
    l.shadowMode = *mode;
  }
  if (!l.orthonormalize()) r.fail(sub(at, "up"), "must not be parallel to direction");
  return l;
}

Camera readCamera(const Reader& r, const json& o) {
  const std::string at = "camera";
  r.keys(o, at, {"position", "target", "up", "fov_y_deg"});
  Camera c;
  c.position = r.point(r.require(o, "position", at), sub(at, "position"));
  c.target = r.point(r.require(o, "target", at), sub(at, "target"));
  if (auto it = o.find("up"); it != o.end()) c.up = r.vec<3>(*it, sub(at, "up"));
  float fov = 45.0f;
  if (auto it = o.find("fov_y_deg"); it != o.end()) fov = r.number(*it, sub(at, "fov_y_deg"));
  if (!(fov > 0.0f && fov < 180.0f)) r.fail(sub(at, "fov_y_deg"), "must be in (0, 180) degrees");
  c.fovY = radians(fov);
  // In double: far-apart points must not overflow into "equal" (validateScene rejects them).
  glm::dvec3 view = glm::dvec3(c.target) - glm::dvec3(c.position);
  if (!(glm::length(view) > 1e-6 * std::max(1.0, glm::length(glm::dvec3(c.position)))))
    r.fail(at, "position equals target");
  if (!(glm::length(c.up) > 0.0f)) r.fail(sub(at, "up"), "must be non-zero");
  c.up = glm::normalize(c.up);
  if (!(glm::length(glm::cross(glm::normalize(view), glm::dvec3(c.up))) > 1e-6))
    r.fail(sub(at, "up"), "is parallel to the view direction");
  return c;
}

// Where the scene is: the camera's target, else the first light's position, else the first
// model's translation, in double (malformed values are reported later, by the readers).
std::optional<glm::dvec3> sceneAnchor(const json& root) {
  auto at = [](const json& o, const char* key) -> const json* {
    if (!o.is_object()) return nullptr;
    auto it = o.find(key);
    return it == o.end() ? nullptr : &*it;
  };
  auto asPoint = [](const json* v) -> std::optional<glm::dvec3> {
    if (!v || !v->is_array() || v->size() != 3) return std::nullopt;
    glm::dvec3 p(0.0);
    for (int i = 0; i < 3; ++i) {
      if (!(*v)[i].is_number()) return std::nullopt;
      p[i] = (*v)[i].get<double>();
      if (!std::isfinite(p[i]) || std::abs(p[i]) > FLT_MAX) return std::nullopt;
    }
    return p;
  };
  if (const json* c = at(root, "camera")) return asPoint(at(*c, "target"));
  if (const json* l = at(root, "lights"); l && l->is_array() && !l->empty()) return asPoint(at((*l)[0], "position"));
  if (const json* m = at(root, "models"); m && m->is_array() && !m->empty()) return asPoint(at((*m)[0], "translation"));
  return std::nullopt;
}

// The local origin: zero for a scene within kLocalOriginDistance of the world origin (float
// is then precise to 0.1 mm everywhere in it), else its anchor rounded to whole metres.
glm::dvec3 localOrigin(const json& root) {
  std::optional<glm::dvec3> a = sceneAnchor(root);
  // Beyond the coordinate limit nothing is shifted: validateScene names the value as written.
  if (!a || glm::length(*a) <= kLocalOriginDistance || glm::length(*a) > kMaxCoordinate) return glm::dvec3(0.0);
  return glm::round(*a);
}

// The array root[key], required and non-empty.
const json& entries(const Reader& r, const json& root, const char* key) {
  const json& v = r.require(root, key, "");
  if (!v.is_array()) r.fail(key, std::string("expected an array, got ") + v.type_name());
  if (v.empty()) r.fail(key, "must have at least one entry");
  return v;
}

}  // namespace

glm::mat4 placementMatrix(const glm::vec3& scale, const glm::vec3& rotationDeg, const glm::vec3& translation) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), translation);  // glm::rotate/scale post-multiply
  m = glm::rotate(m, radians(rotationDeg.z), glm::vec3(0, 0, 1));
  m = glm::rotate(m, radians(rotationDeg.y), glm::vec3(0, 1, 0));
  m = glm::rotate(m, radians(rotationDeg.x), glm::vec3(1, 0, 0));
  return glm::scale(m, scale);
}

Scene parseSceneFile(const std::string& text, const std::string& path) {
  Reader r(path);
  json root = parseJson(r, text);
  if (!root.is_object()) r.fail("", std::string("the top level must be a JSON object, got ") + root.type_name());
  r.keys(root, "", {"models", "lights", "camera", "ambient"});
  Scene scene;
  scene.path = path;
  scene.files.push_back(path);
  r.origin = scene.origin = localOrigin(root);
  const json& models = entries(r, root, "models");
  const json& lights = entries(r, root, "lights");
  for (size_t i = 0; i < lights.size(); ++i)
    scene.lights.push_back(readLight(r, lights[i], "lights[" + std::to_string(i) + "]"));
  if (auto it = root.find("camera"); it != root.end()) {
    scene.camera = readCamera(r, *it);
    scene.hasCamera = true;
  }
  if (auto it = root.find("ambient"); it != root.end()) {
    scene.ambient = r.vec<3>(*it, "ambient");
    if (glm::any(glm::lessThan(scene.ambient, glm::vec3(0.0f)))) r.fail("ambient", "must be >= 0");
  }
  // Models last: the cheap checks above fail fast before any glTF file is read.
  for (size_t i = 0; i < models.size(); ++i) readModel(r, models[i], "models[" + std::to_string(i) + "]", scene);
  if (!scene.hasCamera) scene.camera = scene.framingCamera();
  validateScene(scene);
  return scene;
}

Scene loadSceneFile(const std::string& path) { return parseSceneFile(readInputFile(path), path); }

}  // namespace penumbra::scene
