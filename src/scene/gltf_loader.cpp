// appendGltf and loadGltfScene: tinygltf reads the file, then a validated walk of its nodes.
#include "scene/gltf_loader.h"

#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cerrno>
#include <cfloat>
#include <climits>
#include <cstring>
#include <filesystem>

#include <glm/gtc/quaternion.hpp>
#include <stb_image.h>
#include <tiny_gltf.h>

#include "core/error.h"
#include "scene/gltf_accessor.h"
#include "scene/gltf_schema.h"
#include "core/text_file.h"

namespace penumbra::scene {

namespace {

// Limits past which a file is broken or hostile rather than big: instanced triangles, node
// instances, and depth of the (recursive) node walk.
constexpr size_t kMaxTriangles = 20'000'000;
constexpr size_t kMaxNodeVisits = 1'000'000;
constexpr int kMaxDepth = 1000;
constexpr int kMaxImageSide = 16384;  // pixels, a texture's width or height (GL's limit on llvmpipe)

std::string oneLine(std::string s) {
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

std::string at(const char* array, size_t i) { return std::string(array) + "[" + std::to_string(i) + "]"; }

bool isFinite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// Finite and representable as float (a double -> float cast out of range is undefined).
bool fitsFloat(const glm::dvec3& v) {
  return std::abs(v.x) <= FLT_MAX && std::abs(v.y) <= FLT_MAX && std::abs(v.z) <= FLT_MAX;
}

// det(m) * inverse-transpose(m): transforms normals, and stays defined when m is singular.
glm::dmat3 cofactor(const glm::dmat3& m) {
  return glm::dmat3(glm::cross(m[1], m[2]), glm::cross(m[2], m[0]), glm::cross(m[0], m[1]));
}

glm::vec3 faceNormal(const Mesh& m, size_t t) {
  const glm::vec3& a = m.positions[m.indices[3 * t]];
  return glm::cross(m.positions[m.indices[3 * t + 1]] - a, m.positions[m.indices[3 * t + 2]] - a);
}

glm::vec3 unitOrUp(const glm::vec3& v) {
  float l = glm::length(v);
  return l > 0.0f && std::isfinite(l) ? v / l : glm::vec3(0.0f, 1.0f, 0.0f);
}

// Normals absent: glTF asks for flat normals, so every triangle gets its own three vertices.
void makeFlat(Mesh& m) {
  Mesh flat;
  for (size_t t = 0; t < m.triangleCount(); ++t) {
    glm::vec3 n = unitOrUp(faceNormal(m, t));
    for (int k = 0; k < 3; ++k) {
      uint32_t v = m.indices[3 * t + k];
      flat.indices.push_back(static_cast<uint32_t>(flat.positions.size()));
      flat.positions.push_back(m.positions[v]);
      flat.normals.push_back(n);
      if (!m.uvs.empty()) flat.uvs.push_back(m.uvs[v]);
    }
  }
  m.positions = std::move(flat.positions);
  m.normals = std::move(flat.normals);
  m.uvs = std::move(flat.uvs);
  m.indices = std::move(flat.indices);
}

// Zero-length normals (BoxBadNormals) become the area-weighted mean of the faces around them.
void repairNormals(Mesh& m, const std::vector<char>& bad) {
  std::vector<glm::vec3> sum(m.positions.size(), glm::vec3(0.0f));
  for (size_t t = 0; t < m.triangleCount(); ++t) {
    glm::vec3 n = faceNormal(m, t);
    for (int k = 0; k < 3; ++k) sum[m.indices[3 * t + k]] += n;
  }
  for (size_t v = 0; v < m.normals.size(); ++v)
    if (bad[v]) m.normals[v] = unitOrUp(sum[v]);
}

class Flattener {
 public:
  Flattener(const tinygltf::Model& model, const std::string& path, Scene& scene)
      : model_(model), path_(path), scene_(scene) {}

  GltfExtras run(const glm::dmat4& placement) {
    onStack_.assign(model_.nodes.size(), 0);
    textured_.assign(model_.materials.size(), -1);
    untextured_.assign(model_.materials.size(), -1);
    images_.assign(model_.images.size(), -1);
    for (int root : roots()) visit(root, placement, 0);
    return extras_;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(path_ + ": " + what); }

  std::vector<int> roots() const {
    if (!model_.scenes.empty()) {
      int s = model_.defaultScene >= 0 ? model_.defaultScene : 0;
      if (static_cast<size_t>(s) >= model_.scenes.size())
        fail("scene " + std::to_string(s) + " does not exist (the file has " +
             std::to_string(model_.scenes.size()) + ")");
      if (model_.scenes[s].nodes.empty()) fail(at("scenes", s) + " has no nodes to draw");
      return model_.scenes[s].nodes;
    }
    if (model_.nodes.empty()) fail("has no nodes to draw");
    // No scenes: draw every root node, i.e. every node that is nobody's child.
    std::vector<char> isChild(model_.nodes.size(), 0);
    for (size_t i = 0; i < model_.nodes.size(); ++i)
      for (int c : model_.nodes[i].children) {
        if (c < 0 || static_cast<size_t>(c) >= model_.nodes.size())
          fail(at("nodes", i) + ": child " + std::to_string(c) + " does not exist");
        isChild[c] = 1;
      }
    std::vector<int> out;
    for (size_t i = 0; i < model_.nodes.size(); ++i)
      if (!isChild[i]) out.push_back(static_cast<int>(i));
    if (out.empty()) fail("has no root nodes to draw (node cycle)");
    return out;
  }

  glm::dmat4 local(int i) const {
    const tinygltf::Node& n = model_.nodes[i];
    bool trs = !n.translation.empty() || !n.rotation.empty() || !n.scale.empty();
    glm::dmat4 m(1.0);
    if (!n.matrix.empty()) {
      if (trs) fail(at("nodes", i) + ": has both matrix and translation/rotation/scale");
      if (n.matrix.size() != 16) fail(at("nodes", i) + ".matrix: expected 16 numbers");
      m = glm::make_mat4(n.matrix.data());  // column-major, as glTF stores it
      // glTF requires a TRS-decomposable (so affine) matrix; the scene file's check, the same words.
      if (std::abs(m[0][3]) > 1e-6 || std::abs(m[1][3]) > 1e-6 || std::abs(m[2][3]) > 1e-6 || std::abs(m[3][3] - 1.0) > 1e-6)
        fail(at("nodes", i) + ".matrix: must be affine: elements 3, 7 and 11 must be 0 and element 15 must be 1 "
                              "(column-major: the translation is elements 12-14)");
    } else {
      if ((!n.translation.empty() && n.translation.size() != 3) ||
          (!n.rotation.empty() && n.rotation.size() != 4) || (!n.scale.empty() && n.scale.size() != 3))
        fail(at("nodes", i) + ": translation/rotation/scale of the wrong length");
      if (!n.translation.empty()) m = glm::translate(m, glm::make_vec3(n.translation.data()));
      if (!n.rotation.empty()) {
        glm::dquat q(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]);  // glTF: x, y, z, w
        double len = glm::length(q);
        if (!(len > 1e-12) || !std::isfinite(len)) fail(at("nodes", i) + ".rotation: not a unit quaternion");
        m *= glm::mat4_cast(q / len);
      }
      if (!n.scale.empty()) m = glm::scale(m, glm::make_vec3(n.scale.data()));
    }
    if (!isFinite(m)) fail(at("nodes", i) + ": transform is not finite");
    return m;
  }

  void visit(int node, const glm::dmat4& parent, int depth) {
    if (node < 0 || static_cast<size_t>(node) >= model_.nodes.size())
      fail("node " + std::to_string(node) + " does not exist (the file has " +
           std::to_string(model_.nodes.size()) + ")");
    if (onStack_[node]) fail("node cycle: " + at("nodes", node) + " is its own ancestor");
    if (depth > kMaxDepth) fail("node hierarchy deeper than " + std::to_string(kMaxDepth));
    if (++visits_ > kMaxNodeVisits) fail("more than " + std::to_string(kMaxNodeVisits) + " node instances");
    onStack_[node] = 1;
    glm::dmat4 world = parent * local(node);
    if (!isFinite(world)) fail(at("nodes", node) + ": world transform is not finite");
    const tinygltf::Node& n = model_.nodes[node];
    if (n.mesh >= 0) {
      if (static_cast<size_t>(n.mesh) >= model_.meshes.size())
        fail(at("nodes", node) + ": mesh " + std::to_string(n.mesh) + " does not exist");
      for (size_t p = 0; p < model_.meshes[n.mesh].primitives.size(); ++p) addPrimitive(n.mesh, p, world);
    }
    if (n.camera >= 0) addCamera(node, world);
    addLight(node, world);
    for (int child : n.children) visit(child, world, depth + 1);
    onStack_[node] = 0;
  }

  void addPrimitive(int meshIndex, size_t p, const glm::dmat4& world) {
    const tinygltf::Primitive& prim = model_.meshes[meshIndex].primitives[p];
    std::string where = at("meshes", meshIndex) + "." + at("primitives", p);
    int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode == TINYGLTF_MODE_POINTS || mode == TINYGLTF_MODE_LINE || mode == TINYGLTF_MODE_LINE_LOOP ||
        mode == TINYGLTF_MODE_LINE_STRIP)
      return;  // nothing to shadow with
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP &&
        mode != TINYGLTF_MODE_TRIANGLE_FAN)
      fail(where + ": unknown mode " + std::to_string(mode));
    auto attribute = [&](const char* name) {
      auto it = prim.attributes.find(name);
      return it == prim.attributes.end() ? -1 : it->second;
    };
    int posIndex = attribute("POSITION");
    if (posIndex < 0) fail(where + ": has no POSITION attribute");
    AccessorData pos = accessorData(model_, posIndex, TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT},
                                    path_, where + ".POSITION");
    AccessorData nrm, uv;
    bool hasNormals = attribute("NORMAL") >= 0, hasUvs = attribute("TEXCOORD_0") >= 0;
    if (hasNormals) {
      nrm = accessorData(model_, attribute("NORMAL"), TINYGLTF_TYPE_VEC3, {TINYGLTF_COMPONENT_TYPE_FLOAT}, path_,
                         where + ".NORMAL");
      if (nrm.count != pos.count) fail(where + ".NORMAL: " + std::to_string(nrm.count) + " normals for " +
                                       std::to_string(pos.count) + " positions");
    }
    if (hasUvs) {
      uv = accessorData(model_, attribute("TEXCOORD_0"), TINYGLTF_TYPE_VEC2,
                        {TINYGLTF_COMPONENT_TYPE_FLOAT, TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE,
                         TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT},
                        path_, where + ".TEXCOORD_0");
      if (uv.componentType != TINYGLTF_COMPONENT_TYPE_FLOAT && !uv.normalized)
        fail(where + ".TEXCOORD_0: integer texture coordinates must be normalized");
      if (uv.count != pos.count) fail(where + ".TEXCOORD_0: " + std::to_string(uv.count) + " uvs for " +
                                      std::to_string(pos.count) + " positions");
    }
    if (pos.count > UINT32_MAX) fail(where + ".POSITION: more than 2^32 vertices");

    bool indexed = prim.indices >= 0;
    AccessorData ind;
    if (indexed)
      ind = accessorData(model_, prim.indices, TINYGLTF_TYPE_SCALAR,
                         {TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE, TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT,
                          TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT},
                         path_, where + ".indices");
    size_t n = indexed ? ind.count : pos.count;
    if (mode == TINYGLTF_MODE_TRIANGLES && n % 3 != 0)
      fail(where + ": " + std::to_string(n) + (indexed ? " indices" : " vertices") +
           " do not make whole triangles (not a multiple of 3)");
    size_t tris = mode == TINYGLTF_MODE_TRIANGLES ? n / 3 : (n >= 3 ? n - 2 : 0);
    if (tris == 0) return;
    triangles_ += tris;
    if (triangles_ > kMaxTriangles) fail("more than " + std::to_string(kMaxTriangles) + " triangles");

    // Triangle corners as vertex indices (strips alternate winding; fans pivot on vertex 0).
    auto corner = [&](size_t k) { return indexed ? ind.index(k) : static_cast<uint32_t>(k); };
    std::vector<uint32_t> corners;
    corners.reserve(3 * tris);
    for (size_t t = 0; t < tris; ++t) {
      size_t a = 3 * t, b = 3 * t + 1, c = 3 * t + 2;
      if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
        a = t % 2 ? t + 1 : t, b = t % 2 ? t : t + 1, c = t + 2;
      } else if (mode == TINYGLTF_MODE_TRIANGLE_FAN) {
        a = 0, b = t + 1, c = t + 2;
      }
      for (size_t k : {a, b, c}) {
        uint32_t v = corner(k);
        if (v >= pos.count)
          fail(where + ".indices: index " + std::to_string(v) + " at " + std::to_string(k) +
               " is out of range (" + std::to_string(pos.count) + " vertices)");
        corners.push_back(v);
      }
    }
    // Keep only the vertices triangles use: bounds and memory follow what is drawn.
    std::vector<uint32_t> remap(pos.count, UINT32_MAX), used;
    for (uint32_t& v : corners) {
      if (remap[v] == UINT32_MAX) {
        remap[v] = static_cast<uint32_t>(used.size());
        used.push_back(v);
      }
      v = remap[v];
    }

    Mesh mesh;
    const std::string& name = model_.meshes[meshIndex].name;
    mesh.name = (name.empty() ? at("meshes", meshIndex) : name) + "/" + std::to_string(p);
    glm::dmat3 linear(world);
    double det = glm::determinant(linear);
    // Every element must be finite, used or not: a NaN anywhere means a broken file.
    for (size_t v = 0; v < pos.count; ++v) {
      if (!penumbra::isFinite(glm::vec3(pos.get(v, 0), pos.get(v, 1), pos.get(v, 2))))
        fail(where + ".POSITION: vertex " + std::to_string(v) + " is not finite");
      if (hasNormals && !penumbra::isFinite(glm::vec3(nrm.get(v, 0), nrm.get(v, 1), nrm.get(v, 2))))
        fail(where + ".NORMAL: vertex " + std::to_string(v) + " is not finite");
      if (hasUvs && !penumbra::isFinite(glm::vec2(uv.get(v, 0), uv.get(v, 1))))
        fail(where + ".TEXCOORD_0: vertex " + std::to_string(v) + " is not finite");
    }
    for (uint32_t v : used) {
      glm::dvec3 w(world * glm::dvec4(pos.get(v, 0), pos.get(v, 1), pos.get(v, 2), 1.0));
      if (!fitsFloat(w)) fail(where + ": vertex " + std::to_string(v) + " is not finite once transformed");
      mesh.positions.push_back(glm::vec3(w));
    }
    if (hasUvs)
      for (uint32_t v : used) mesh.uvs.push_back(glm::vec2(uv.get(v, 0), uv.get(v, 1)));
    mesh.indices = std::move(corners);
    if (det < 0.0)  // a mirroring transform flips winding; keep counter-clockwise from outside
      for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
    if (hasNormals) {
      glm::dmat3 normalMatrix = cofactor(linear) * (det < 0.0 ? -1.0 : 1.0);
      std::vector<char> bad(used.size(), 0);
      bool anyBad = false;
      for (size_t i = 0; i < used.size(); ++i) {
        glm::vec3 q(nrm.get(used[i], 0), nrm.get(used[i], 1), nrm.get(used[i], 2));
        glm::dvec3 w = normalMatrix * glm::dvec3(q);
        double len = glm::length(w);
        bad[i] = !(glm::length(q) > 1e-6f) || !(len > 1e-30) || !std::isfinite(len);
        anyBad = anyBad || bad[i];
        mesh.normals.push_back(bad[i] ? glm::vec3(0.0f) : glm::vec3(w / len));
      }
      if (anyBad) repairNormals(mesh, bad);
    } else {
      makeFlat(mesh);
    }
    mesh.material = material(prim.material, hasUvs);
    // glTF's default material (no material given) is single-sided too.
    mesh.doubleSided = prim.material >= 0 && model_.materials[prim.material].doubleSided;
    scene_.meshes.push_back(std::move(mesh));
  }

  // Scene material for glTF material g; a textured one used without TEXCOORD_0 (or whose
  // texture reads another uv set) gets an untextured twin, so a textured material always has uvs.
  int material(int g, bool hasUvs) {
    if (g < 0) return -1;
    if (static_cast<size_t>(g) >= model_.materials.size())
      fail("material " + std::to_string(g) + " does not exist (the file has " +
           std::to_string(model_.materials.size()) + ")");
    const tinygltf::PbrMetallicRoughness& pbr = model_.materials[g].pbrMetallicRoughness;
    std::string where = at("materials", g) + ".pbrMetallicRoughness";
    int source = pbr.baseColorTexture.index >= 0 ? image(pbr.baseColorTexture.index, where + ".baseColorTexture") : -1;
    bool textured = source >= 0 && pbr.baseColorTexture.texCoord == 0 && hasUvs;
    std::vector<int>& cache = textured ? textured_ : untextured_;
    if (cache[g] >= 0) return cache[g];
    Material out;
    if (pbr.baseColorFactor.size() != 4) fail(where + ".baseColorFactor: expected 4 numbers");
    for (int c = 0; c < 4; ++c) {
      double f = pbr.baseColorFactor[c];
      if (!std::isfinite(f)) fail(where + ".baseColorFactor: not finite");
      out.baseColorFactor[c] = static_cast<float>(std::clamp(f, 0.0, 1.0));
    }
    if (textured) out.baseColorTexture = texture(source);
    cache[g] = static_cast<int>(scene_.materials.size());
    scene_.materials.push_back(out);
    return cache[g];
  }

  // The image index of glTF texture t, its sampler and source checked.
  int image(int t, const std::string& where) const {
    if (static_cast<size_t>(t) >= model_.textures.size())
      fail(where + ": texture " + std::to_string(t) + " does not exist");
    const tinygltf::Texture& tex = model_.textures[t];
    if (tex.sampler >= 0 && static_cast<size_t>(tex.sampler) >= model_.samplers.size())
      fail(at("textures", t) + ": sampler " + std::to_string(tex.sampler) + " does not exist");
    if (tex.source < 0) fail(at("textures", t) + ": has no source image (extension images are not supported)");
    if (static_cast<size_t>(tex.source) >= model_.images.size())
      fail(at("textures", t) + ": image " + std::to_string(tex.source) + " does not exist");
    return tex.source;
  }

  // Scene texture for glTF image i: tinygltf's decoded pixels as RGBA8.
  int texture(int i) {
    if (images_[i] >= 0) return images_[i];
    const tinygltf::Image& im = model_.images[i];
    std::string where = at("images", i);
    if (im.width <= 0 || im.height <= 0 || im.image.empty()) fail(where + ": could not be decoded");
    if (im.component < 1 || im.component > 4) fail(where + ": has " + std::to_string(im.component) + " channels");
    if (im.bits != 8 && im.bits != 16) fail(where + ": has " + std::to_string(im.bits) + "-bit channels");
    size_t pixels = static_cast<size_t>(im.width) * static_cast<size_t>(im.height);
    size_t bytes = pixels * im.component * (im.bits / 8);
    if (im.image.size() != bytes) fail(where + ": holds " + std::to_string(im.image.size()) + " bytes, expected " +
                                       std::to_string(bytes));
    Texture tex;
    tex.width = im.width;
    tex.height = im.height;
    tex.rgba.resize(pixels * 4);
    auto value = [&](size_t k) -> uint8_t {
      if (im.bits == 8) return im.image[k];
      unsigned v = im.image[2 * k] | (im.image[2 * k + 1] << 8);  // stb gives native (little) endian
      return static_cast<uint8_t>((v * 255u + 32767u) / 65535u);
    };
    for (size_t p = 0; p < pixels; ++p) {
      size_t k = p * im.component;
      uint8_t* o = &tex.rgba[4 * p];
      bool grey = im.component <= 2;
      o[0] = value(k);
      o[1] = grey ? o[0] : value(k + 1);
      o[2] = grey ? o[0] : value(k + 2);
      o[3] = im.component == 2 ? value(k + 1) : im.component == 4 ? value(k + 3) : 255;
    }
    images_[i] = static_cast<int>(scene_.textures.size());
    scene_.textures.push_back(std::move(tex));
    return images_[i];
  }

  void addCamera(int node, const glm::dmat4& world) {
    int c = model_.nodes[node].camera;
    if (static_cast<size_t>(c) >= model_.cameras.size())
      fail(at("nodes", node) + ": camera " + std::to_string(c) + " does not exist");
    const tinygltf::Camera& cam = model_.cameras[c];
    if (cam.type != "perspective" || extras_.hasCamera) return;  // orthographic cameras are skipped
    double yfov = cam.perspective.yfov;
    if (!(yfov > 0.0 && yfov < kPi)) fail(at("cameras", c) + ".perspective.yfov: must be in (0, pi) radians");
    glm::dvec3 fwd = glm::dmat3(world) * glm::dvec3(0, 0, -1), up = glm::dmat3(world) * glm::dvec3(0, 1, 0);
    fwd /= glm::length(fwd);
    up -= glm::dot(up, fwd) * fwd;
    up /= glm::length(up);
    if (!penumbra::isFinite(glm::vec3(fwd)) || !penumbra::isFinite(glm::vec3(up)))
      fail(at("nodes", node) + ": camera transform is degenerate");
    if (!fitsFloat(glm::dvec3(world[3]))) fail(at("nodes", node) + ": camera position is not finite");
    extras_.hasCamera = true;
    extras_.cameraPosition = glm::vec3(world[3]);
    extras_.cameraForward = glm::vec3(fwd);
    extras_.cameraUp = glm::vec3(up);
    extras_.cameraFovY = static_cast<float>(yfov);
  }

  void addLight(int node, const glm::dmat4& world) {
    const tinygltf::Node& n = model_.nodes[node];
    auto it = n.extensions.find("KHR_lights_punctual");
    if (it == n.extensions.end() || !it->second.IsObject() || !it->second.Has("light")) return;
    std::string where = at("nodes", node) + ".extensions.KHR_lights_punctual";
    int index = it->second.Get("light").GetNumberAsInt();
    if (index < 0 || static_cast<size_t>(index) >= model_.lights.size())
      fail(where + ": light " + std::to_string(index) + " does not exist");
    const tinygltf::Light& l = model_.lights[index];
    std::string lat = "extensions.KHR_lights_punctual." + at("lights", index);
    GltfLight g;
    g.type = l.type;
    if (g.type != "point" && g.type != "spot" && g.type != "directional")
      fail(lat + ": unknown type \"" + l.type + "\"");
    if (!l.color.empty()) {
      if (l.color.size() != 3) fail(lat + ".color: expected 3 numbers");
      g.color = glm::vec3(l.color[0], l.color[1], l.color[2]);
    }
    g.intensity = static_cast<float>(l.intensity);
    if (!penumbra::isFinite(g.color) || glm::any(glm::lessThan(g.color, glm::vec3(0.0f))))
      fail(lat + ".color: must be finite and >= 0");
    if (!std::isfinite(g.intensity) || g.intensity < 0.0f) fail(lat + ".intensity: must be finite and >= 0");
    if (!fitsFloat(glm::dvec3(world[3]))) fail(where + ": light position is not finite");
    g.position = glm::vec3(world[3]);
    glm::dvec3 d = glm::dmat3(world) * glm::dvec3(0, 0, -1);  // lights shine down their -Z
    g.direction = glm::vec3(d / glm::length(d));
    if (!penumbra::isFinite(g.direction)) {
      if (g.type != "point") fail(where + ": light transform is degenerate");
      g.direction = {0.0f, -1.0f, 0.0f};  // a point light has no direction to lose
    }
    extras_.lights.push_back(g);
  }

  const tinygltf::Model& model_;
  const std::string& path_;
  Scene& scene_;
  GltfExtras extras_;
  std::vector<char> onStack_;  // nodes on the current root-to-node path: cycle detection
  size_t visits_ = 0, triangles_ = 0;
  std::vector<int> textured_, untextured_;  // glTF material -> scene material, -1 until made
  std::vector<int> images_;                 // glTF image -> scene texture, -1 until made
};

// tinygltf's file access for buffer and image uris, through readInputFile: only regular files
// are read (a FIFO would block its fopen), and the first failure is kept word for word.
struct UriReads {
  const std::string& gltf;  // the file whose uris these are
  std::string error;        // the first failure, one line naming the file
  std::vector<std::string> files;
};

bool uriExists(const std::string& path, void*) {
  struct stat st {};
  // Anything but "not there" counts as there, so that reading it reports what is wrong.
  return ::stat(path.c_str(), &st) == 0 || (errno != ENOENT && errno != ENOTDIR);
}

std::string uriExpand(const std::string& path, void*) { return path; }

bool uriRead(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
  auto* reads = static_cast<UriReads*>(user);
  try {
    std::string bytes = readInputFile(path);
    out->assign(bytes.begin(), bytes.end());
    reads->files.push_back(path);
    return true;
  } catch (const InputError& e) {
    if (reads->error.empty()) reads->error = std::string(e.what()) + " (a uri of " + reads->gltf + ")";
    if (err) *err += e.what();
    return false;
  }
}

// Width and height from an image's header: PNG's IHDR read here (stb refuses to even look at
// a huge one), other formats through stb; false if neither knows the format.
bool imageSize(const unsigned char* bytes, int size, int& w, int& h) {
  static const unsigned char kPng[] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (size >= 24 && std::memcmp(bytes, kPng, 8) == 0 && std::memcmp(bytes + 12, "IHDR", 4) == 0) {
    auto be32 = [&](int at) {
      return (uint32_t(bytes[at]) << 24) | (uint32_t(bytes[at + 1]) << 16) | (uint32_t(bytes[at + 2]) << 8) | bytes[at + 3];
    };
    w = static_cast<int>(std::min<uint32_t>(be32(16), INT_MAX));
    h = static_cast<int>(std::min<uint32_t>(be32(20), INT_MAX));
    return true;
  }
  int c = 0;
  return stbi_info_from_memory(bytes, size, &w, &h, &c) != 0;
}

// tinygltf's image decoder, after a look at the header: past kMaxImageSide, refused by name.
bool imageLoad(tinygltf::Image* image, const int index, std::string* err, std::string* warn, int reqWidth,
               int reqHeight, const unsigned char* bytes, int size, void* user) {
  auto* reads = static_cast<UriReads*>(user);
  int w = 0, h = 0;
  if (imageSize(bytes, size, w, h) && (w > kMaxImageSide || h > kMaxImageSide)) {
    std::string what = reads->gltf + ": " + at("images", index) + ": " + std::to_string(w) + " x " + std::to_string(h) +
                       " pixels, past the " + std::to_string(kMaxImageSide) + " x " + std::to_string(kMaxImageSide) +
                       " limit on textures";
    if (reads->error.empty()) reads->error = what;
    if (err) *err += what;
    return false;
  }
  // No user data: the decoder's defaults, as tinygltf's own call gives them (channels to RGBA).
  return tinygltf::LoadImageData(image, index, err, warn, reqWidth, reqHeight, bytes, size, nullptr);
}

bool uriWrite(std::string*, const std::string&, const std::vector<unsigned char>&, void*) { return false; }

}  // namespace

GltfExtras appendGltf(const std::string& path, const glm::mat4& placement, Scene& scene) {
  std::string bytes = readInputFile(path);
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".gltf" && ext != ".glb") throw InputError(path + ": not a glTF file (expected .gltf or .glb)");
  bool binary = ext == ".glb";
  checkGltfSchema(path, bytes, binary);
  if (bytes.size() > UINT_MAX) throw InputError(path + ": larger than 4 GiB");
  tinygltf::TinyGLTF loader;
  UriReads reads{path, {}, {}};
  loader.SetFsCallbacks({uriExists, uriExpand, uriRead, uriWrite, &reads});
  loader.SetImageLoader(imageLoad, &reads);
  tinygltf::Model model;
  std::string err, warn;
  std::string base = std::filesystem::path(path).parent_path().string();
  auto size = static_cast<unsigned int>(bytes.size());
  bool ok = binary ? loader.LoadBinaryFromMemory(&model, &err, &warn,
                                                 reinterpret_cast<const unsigned char*>(bytes.data()), size, base)
                   : loader.LoadASCIIFromString(&model, &err, &warn, bytes.data(), size, base);
  if (!reads.error.empty()) throw InputError(reads.error);
  // tinygltf can report an error yet return true (a texture info without "index"): fail then too.
  if (!ok || !err.empty()) throw InputError(path + ": " + oneLine(err.empty() ? "could not be read" : err));
  scene.files.push_back(path);
  scene.files.insert(scene.files.end(), reads.files.begin(), reads.files.end());
  size_t before = scene.triangleCount();
  GltfExtras extras = Flattener(model, path, scene).run(glm::dmat4(placement));
  if (scene.triangleCount() == before) throw InputError(path + ": has no triangles to draw");
  return extras;
}

}  // namespace penumbra::scene
