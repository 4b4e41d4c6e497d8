// Bounds-checked reads of glTF accessor data (internal to the glTF loader).
#pragma once
#include <cstdint>
#include <initializer_list>
#include <string>

#include <tiny_gltf.h>

namespace penumbra::scene {

// A validated accessor: every element [0, count) lies inside its buffer, so get() needs no
// further checks.
struct AccessorData {
  const unsigned char* data = nullptr;  // first element
  size_t count = 0;
  size_t stride = 0;  // bytes from one element to the next
  int componentType = 0;
  int components = 0;
  bool normalized = false;

  // Component c of element i as a float; normalized unsigned integers map to [0, 1].
  float get(size_t i, int c) const;
  // Element i of a SCALAR integer accessor.
  uint32_t index(size_t i) const;
};

// Resolves model.accessors[accessor] -> bufferView -> buffer, checking the indices, the type
// (TINYGLTF_TYPE_*), the component type (one of `componentTypes`) and that every byte read
// lies inside the buffer view and the buffer. `what` names the use in errors, e.g.
// "meshes[0].primitives[1].POSITION". Throws InputError "<path>: <what>: <problem>".
AccessorData accessorData(const tinygltf::Model& model, int accessor, int type,
                          std::initializer_list<int> componentTypes, const std::string& path,
                          const std::string& what);

}  // namespace penumbra::scene
