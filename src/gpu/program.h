// GLSL programs loaded from shaders/ files, with #include and per-program #defines.
#pragma once
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/gl.h"

namespace penumbra::gpu {

// A linked program. Sources are read from core::shaderDir(); `#include "file"` lines are
// expanded (one level deep is enough here, nesting works too) and `defines` are inserted
// after #version. A compile error throws InternalError with the file, line and driver log.
class Program {
 public:
  Program() = default;
  // Graphics program from a vertex and a fragment shader file name (e.g. "gbuffer.vert").
  static Program graphics(const std::string& vert, const std::string& frag,
                          const std::vector<std::string>& defines = {});
  static Program compute(const std::string& comp, const std::vector<std::string>& defines = {});
  Program(Program&& o) noexcept;
  Program& operator=(Program&& o) noexcept;
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;
  ~Program();

  GLuint id() const { return id_; }
  void use() const { glUseProgram(id_); }
  GLint location(const char* name) const { return glGetUniformLocation(id_, name); }
  void set(const char* name, int v) const { glProgramUniform1i(id_, location(name), v); }
  void set(const char* name, float v) const { glProgramUniform1f(id_, location(name), v); }
  void set(const char* name, const glm::vec2& v) const;
  void set(const char* name, const glm::vec3& v) const;
  void set(const char* name, const glm::vec4& v) const;
  void set(const char* name, const glm::mat3& v) const;
  void set(const char* name, const glm::mat4& v) const;

 private:
  explicit Program(GLuint id) : id_(id) {}
  GLuint id_ = 0;
};

// Reads a shader file with its includes expanded and defines inserted; exposed for tests.
std::string loadShaderSource(const std::string& file, const std::vector<std::string>& defines);

}  // namespace penumbra::gpu
