// Type checks of a glTF file's JSON against the glTF 2.0 schema, before tinygltf reads it.
#pragma once
#include <cstdint>
#include <string>

namespace penumbra::scene {

// Cap on a glTF's size, checked by a scan that allocates nothing, before any parser builds
// the file (docs/scene-format.md, Limits): entries of "nodes", "accessors" and "meshes" each.
inline constexpr uint64_t kMaxGltfElements = 1'000'000;

// tinygltf silently drops properties of the wrong type (a "primitives" object instead of an
// array loses the mesh; a texture index -1 loses the texture), so the JSON is checked first:
// every core property penumbra or tinygltf reads must have its schema type, indices must be
// integers in [0, 2^31), "extensions" values must be objects, and extensionsRequired may name
// only KHR_lights_punctual. `bytes` is the .gltf text or the whole .glb file.
// Throws InputError "<path>: <where>: <problem>".
void checkGltfSchema(const std::string& path, const std::string& bytes, bool binary);

}  // namespace penumbra::scene
