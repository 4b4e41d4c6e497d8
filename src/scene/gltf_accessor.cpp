// accessorData: accessor -> bufferView -> buffer validation; AccessorData element reads.
#include "scene/gltf_accessor.h"

#include <algorithm>
#include <cstring>

#include "core/error.h"

namespace penumbra::scene {

namespace {

template <typename T>
T load(const unsigned char* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // glTF data need not be aligned for T
  return v;
}

const char* componentName(int t) {
  switch (t) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: return "BYTE";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return "UNSIGNED_BYTE";
    case TINYGLTF_COMPONENT_TYPE_SHORT: return "SHORT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return "UNSIGNED_SHORT";
    case TINYGLTF_COMPONENT_TYPE_INT: return "INT";
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return "UNSIGNED_INT";
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return "FLOAT";
    case TINYGLTF_COMPONENT_TYPE_DOUBLE: return "DOUBLE";
  }
  return "unknown";
}

const char* typeName(int t) {
  switch (t) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
  }
  return "unknown";
}

}  // namespace

float AccessorData::get(size_t i, int c) const {
  const unsigned char* p = data + i * stride;
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load<float>(p + 4 * c);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      float v = load<uint8_t>(p + c);
      return normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      float v = load<uint16_t>(p + 2 * c);
      return normalized ? v / 65535.0f : v;
    }
    default: break;
  }
  return 0.0f;  // unreachable: accessorData admits only the types above for floats
}

uint32_t AccessorData::index(size_t i) const {
  const unsigned char* p = data + i * stride;
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return load<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return load<uint16_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load<uint32_t>(p);
    default: break;
  }
  return 0;
}

AccessorData accessorData(const tinygltf::Model& model, int accessor, int type,
                          std::initializer_list<int> componentTypes, const std::string& path,
                          const std::string& what) {
  auto fail = [&](const std::string& problem) -> void { throw InputError(path + ": " + what + ": " + problem); };
  if (accessor < 0 || static_cast<size_t>(accessor) >= model.accessors.size())
    fail("accessor " + std::to_string(accessor) + " does not exist (the file has " +
         std::to_string(model.accessors.size()) + ")");
  const tinygltf::Accessor& a = model.accessors[accessor];
  std::string at = "accessors[" + std::to_string(accessor) + "]";
  if (a.type != type) fail(at + " has type " + typeName(a.type) + ", expected " + typeName(type));
  if (std::find(componentTypes.begin(), componentTypes.end(), a.componentType) == componentTypes.end()) {
    std::string allowed;
    for (int t : componentTypes) allowed += std::string(allowed.empty() ? "" : " or ") + componentName(t);
    fail(at + " has component type " + componentName(a.componentType) + ", expected " + allowed);
  }
  if (a.sparse.isSparse) fail(at + " is sparse, which penumbra does not support");
  if (a.bufferView < 0) fail(at + " has no bufferView, which penumbra does not support");
  if (static_cast<size_t>(a.bufferView) >= model.bufferViews.size())
    fail(at + ": bufferView " + std::to_string(a.bufferView) + " does not exist");
  const tinygltf::BufferView& bv = model.bufferViews[a.bufferView];
  std::string bvAt = "bufferViews[" + std::to_string(a.bufferView) + "]";
  if (bv.buffer < 0 || static_cast<size_t>(bv.buffer) >= model.buffers.size())
    fail(bvAt + ": buffer " + std::to_string(bv.buffer) + " does not exist");
  const tinygltf::Buffer& buf = model.buffers[bv.buffer];
  size_t bufSize = buf.data.size();
  if (bv.byteOffset > bufSize || bv.byteLength > bufSize - bv.byteOffset)
    fail(bvAt + " (bytes " + std::to_string(bv.byteOffset) + " + " + std::to_string(bv.byteLength) +
         ") runs past the end of buffer " + std::to_string(bv.buffer) + " (" + std::to_string(bufSize) + " bytes)");

  int componentSize = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
  int components = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
  size_t elementSize = static_cast<size_t>(componentSize) * static_cast<size_t>(components);
  size_t stride = bv.byteStride ? bv.byteStride : elementSize;
  if (stride < elementSize || stride % componentSize != 0)
    fail(bvAt + ": byteStride " + std::to_string(stride) + " does not fit " + std::to_string(elementSize) +
         "-byte elements");
  // Last byte read: byteOffset + (count - 1) * stride + elementSize <= byteLength, without overflow.
  if (a.count > 0) {
    size_t room = bv.byteLength;
    bool fits = a.byteOffset <= room && elementSize <= room - a.byteOffset &&
                (a.count - 1) <= (room - a.byteOffset - elementSize) / stride;
    if (!fits)
      fail(at + " (" + std::to_string(a.count) + " elements of " + std::to_string(elementSize) +
           " bytes, stride " + std::to_string(stride) + ", offset " + std::to_string(a.byteOffset) +
           ") runs past the end of " + bvAt + " (" + std::to_string(bv.byteLength) + " bytes)");
  }
  AccessorData d;
  d.data = buf.data.data() + bv.byteOffset + a.byteOffset;
  d.count = a.count;
  d.stride = stride;
  d.componentType = a.componentType;
  d.components = components;
  d.normalized = a.normalized;
  return d;
}

}  // namespace penumbra::scene
