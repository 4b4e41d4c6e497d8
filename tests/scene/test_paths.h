// Paths of the test data the scene tests read: assimp's glTF models and the repo's scenes/.
#pragma once
#include <string>

namespace penumbra::scene::test {

// A file under /usr/share/assimp/models/glTF2 (Debian package assimp-testmodels).
inline std::string assimpModel(const std::string& rel) { return "/usr/share/assimp/models/glTF2/" + rel; }
inline std::string enginePath() { return assimpModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb"); }
inline std::string boxTexturedPath() { return assimpModel("BoxTextured-glTF/BoxTextured.gltf"); }
inline std::string sceneFile(const std::string& name) { return std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + name; }

}  // namespace penumbra::scene::test
