// RAII handles for GL objects: buffers, textures, framebuffers, vertex arrays (DSA, GL 4.5).
#pragma once
#include <utility>

#include "gpu/gl.h"

namespace penumbra::gpu {

// Owns one GL name; deletes it with Deleter. Move-only.
template <void (*Deleter)(GLuint)>
class Handle {
 public:
  Handle() = default;
  explicit Handle(GLuint id) : id_(id) {}
  Handle(Handle&& o) noexcept : id_(std::exchange(o.id_, 0)) {}
  Handle& operator=(Handle&& o) noexcept {
    if (this != &o) {
      reset();
      id_ = std::exchange(o.id_, 0);
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }
  void reset() {
    if (id_) Deleter(id_);
    id_ = 0;
  }
  GLuint id() const { return id_; }
  explicit operator bool() const { return id_ != 0; }

 private:
  GLuint id_ = 0;
};

void deleteBuffer(GLuint id);
void deleteTexture(GLuint id);
void deleteFramebuffer(GLuint id);
void deleteVertexArray(GLuint id);
void deleteQuery(GLuint id);

using Buffer = Handle<deleteBuffer>;
using Texture = Handle<deleteTexture>;
using Framebuffer = Handle<deleteFramebuffer>;
using VertexArray = Handle<deleteVertexArray>;
using Query = Handle<deleteQuery>;

// An immutable-storage buffer holding `bytes` bytes (data may be null).
Buffer createBuffer(GLsizeiptr bytes, const void* data, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT);
// A 2-D texture (levels 1) or 2-D array (layers > 0) with immutable storage.
Texture createTexture2D(GLenum internalFormat, int width, int height, GLenum filter = GL_NEAREST);
Texture createTexture2DArray(GLenum internalFormat, int width, int height, int layers,
                             GLenum filter = GL_NEAREST);
// A framebuffer; throws InternalError if incomplete after attaching.
void checkFramebuffer(GLuint fbo, const char* what);

}  // namespace penumbra::gpu
