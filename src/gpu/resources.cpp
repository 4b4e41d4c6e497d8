// GL object creation and deletion.
#include "gpu/resources.h"

#include <string>

#include "core/error.h"

namespace penumbra::gpu {

void deleteBuffer(GLuint id) { glDeleteBuffers(1, &id); }
void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
void deleteFramebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
void deleteVertexArray(GLuint id) { glDeleteVertexArrays(1, &id); }
void deleteQuery(GLuint id) { glDeleteQueries(1, &id); }

Buffer createBuffer(GLsizeiptr bytes, const void* data, GLbitfield flags) {
  GLuint id = 0;
  glCreateBuffers(1, &id);
  glNamedBufferStorage(id, bytes > 0 ? bytes : 4, data, flags);
  return Buffer(id);
}

static void setSampling(GLuint id, GLenum filter) {
  glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, filter);
  glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, filter);
  glTextureParameteri(id, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTextureParameteri(id, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

Texture createTexture2D(GLenum internalFormat, int width, int height, GLenum filter) {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D, 1, &id);
  glTextureStorage2D(id, 1, internalFormat, width, height);
  setSampling(id, filter);
  return Texture(id);
}

Texture createTexture2DArray(GLenum internalFormat, int width, int height, int layers, GLenum filter) {
  GLuint id = 0;
  glCreateTextures(GL_TEXTURE_2D_ARRAY, 1, &id);
  glTextureStorage3D(id, 1, internalFormat, width, height, layers);
  setSampling(id, filter);
  return Texture(id);
}

void checkFramebuffer(GLuint fbo, const char* what) {
  GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw InternalError(std::string("framebuffer '") + what + "' incomplete: 0x" +
                        std::to_string(status));
}

}  // namespace penumbra::gpu
