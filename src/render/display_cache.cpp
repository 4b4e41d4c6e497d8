// DisplayCache: one RGBA8 colour attachment and a blit.
#include "render/display_cache.h"

namespace penumbra::render {

bool DisplayCache::bind(int width, int height) {
  const bool realloc = !sized(width, height);
  if (realloc) {
    colour_ = gpu::createTexture2D(GL_RGBA8, width, height);
    GLuint fbo = 0;
    glCreateFramebuffers(1, &fbo);
    fbo_ = gpu::Framebuffer(fbo);
    glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, colour_.id(), 0);
    gpu::checkFramebuffer(fbo, "display cache");
    width_ = width;
    height_ = height;
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  return realloc;
}

void DisplayCache::blitToWindow() const { blitToWindow(width_, height_); }

void DisplayCache::blitToWindow(int windowWidth, int windowHeight) const {
  const GLenum filter = windowWidth == width_ && windowHeight == height_ ? GL_NEAREST : GL_LINEAR;
  glBlitNamedFramebuffer(fbo_.id(), 0, 0, 0, width_, height_, 0, 0, windowWidth, windowHeight, GL_COLOR_BUFFER_BIT,
                         filter);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace penumbra::render
