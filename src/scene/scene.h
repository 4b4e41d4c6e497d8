// The scene model: triangle meshes in world space (metres, y up), materials, lights, camera.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"
#include "scene/light.h"

namespace penumbra::scene {

// An RGBA8 texture as stored in the file (sRGB-encoded for base colour), row 0 at the top.
struct Texture {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4 bytes
};

// glTF metallic-roughness base colour only: penumbra shades diffuse.
struct Material {
  glm::vec4 baseColorFactor{1.0f};  // linear RGBA
  int baseColorTexture = -1;        // index into Scene::textures, or -1
};

// One glTF primitive flattened into world space. Triangles are indices[3k..3k+2].
// normals and uvs are either empty or one per position.
struct Mesh {
  std::string name;
  std::vector<glm::vec3> positions;  // world space, metres
  std::vector<glm::vec3> normals;    // world space, unit length
  std::vector<glm::vec2> uvs;        // glTF convention: (0, 0) at the texture's top-left
  std::vector<uint32_t> indices;
  int material = -1;  // index into Scene::materials, or -1 for the default material
  // false: the camera sees only the front (counter-clockwise) side, as glTF asks of a material
  // whose doubleSided is false (its default); the rasteriser culls the back faces and camera
  // rays pass through them. Shadows are cast by both sides either way.
  bool doubleSided = true;

  size_t triangleCount() const { return indices.size() / 3; }
};

// A pinhole camera. Pixel (i, j) of a W x H image has its centre at NDC
// x = 2(i + 0.5)/W - 1, y = 1 - 2(j + 0.5)/H (row 0 at the top); aspect W/H.
struct Camera {
  glm::vec3 position{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  float fovY = radians(45.0f);  // vertical field of view, radians

  glm::mat4 view() const { return glm::lookAt(position, target, up); }
  // near/far in metres, from the scene's bounds (see nearFar()).
  glm::mat4 projection(float aspect, float nearPlane, float farPlane) const {
    return glm::perspective(fovY, aspect, nearPlane, farPlane);
  }
};

// A scene farther than this from the world origin (metres) is stored relative to a local
// origin near it (Scene::origin), chosen in double when the file is read.
inline constexpr double kLocalOriginDistance = 1000.0;

// Every position in a Scene (meshes, lights, camera) is local: world = local + origin. The
// origin is zero for scenes near the world origin; for one far from it (a site 20 km out) it
// is the scene's anchor rounded to metres, so that float32 positions, on the CPU and the GPU
// alike, keep their precision (0.1 mm at 1 km) wherever the scene is. Scene files and glTF
// keep world coordinates; nothing the user writes changes.
struct Scene {
  glm::dvec3 origin{0.0};  // metres, world coordinates of the local origin
  std::vector<Mesh> meshes;
  std::vector<Material> materials;
  std::vector<Texture> textures;
  std::vector<Light> lights;  // attenuation outputs show light --light (default 0)
  Camera camera;
  bool hasCamera = false;  // false: camera was framed from the bounds
  glm::vec3 ambient{0.0f}; // ambient irradiance-like term: colour = albedo * ambient + ...
  std::string path;        // the file this scene came from
  std::vector<std::string> files;  // every file read to make it: scene file, glTF, buffers, images

  size_t triangleCount() const;
  // Bounds of every mesh, world space. Valid after load (recomputed on each call).
  Bounds3 bounds() const;
  // A camera looking at the bounds from above and in front, framing them.
  Camera framingCamera() const;
};

// Near and far planes (metres) for a camera at `eye`, covering `bounds` (a scene's bounds())
// with margin.
glm::vec2 nearFar(const Bounds3& bounds, const glm::vec3& eye);

// Limits past which a value is hostile or broken rather than big (docs/scene-format.md).
constexpr double kMaxCoordinate = 1e12;  // metres: |x| of every position, light size and radius
constexpr double kMaxRadiance = 1e30;    // colour * intensity of a light, and ambient
constexpr size_t kMaxLights = 192;        // the shade pass's uniform blocks (shaders/bindings.h MAX_LIGHTS)

// Throws InputError "<path>: <what>: <problem>" when a position, light size, light emission or
// the ambient term is beyond the limits above (so every later product stays finite), or the
// scene has more than kMaxLights lights.
void validateScene(const Scene& s);

}  // namespace penumbra::scene
