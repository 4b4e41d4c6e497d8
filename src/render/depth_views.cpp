// DepthViews: batched depth-only rendering from light samples.
#include "render/depth_views.h"

#include <glm/gtc/type_ptr.hpp>

namespace penumbra::render {

LightViewGpu toGpu(const shadow::LightView& v) {
  return {v.viewProj, v.view, glm::vec4(v.nearPlane, v.farPlane, v.texelAngle, float(v.resolution)),
          glm::vec4(v.eye, 1.0f)};
}

DepthViews::DepthViews(int resolution, int capacity)
    : resolution_(resolution), capacity_(capacity) {
  maps_ = gpu::createTexture2DArray(GL_DEPTH_COMPONENT32F, resolution, resolution, capacity, GL_NEAREST);
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  fbo_ = gpu::Framebuffer(fbo);
  glNamedFramebufferDrawBuffer(fbo, GL_NONE);
  glNamedFramebufferReadBuffer(fbo, GL_NONE);
  program_ = gpu::Program::graphics("depth.vert", "depth.frag");
}

void DepthViews::render(const GpuScene& scene, const std::vector<shadow::LightView>& views, int first,
                        int count) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, resolution_, resolution_);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // reversed Z
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // both faces occlude: thin, open and two-sided geometry shadows
  program_.use();
  const GLint loc = program_.location("uViewProj");
  for (int i = 0; i < count; ++i) {
    glNamedFramebufferTextureLayer(fbo_.id(), GL_DEPTH_ATTACHMENT, maps_.id(), 0, i);
    glClearDepthf(0.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    glProgramUniformMatrix4fv(program_.id(), loc, 1, GL_FALSE, glm::value_ptr(views[first + i].viewProj));
    scene.drawDepth();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void DepthViews::uploadViews(gpu::Buffer& ssbo, const std::vector<shadow::LightView>& views) {
  std::vector<LightViewGpu> data;
  data.reserve(views.size());
  for (const auto& v : views) data.push_back(toGpu(v));
  ssbo = gpu::createBuffer(static_cast<GLsizeiptr>(std::max<size_t>(data.size(), 1) * sizeof(LightViewGpu)),
                           data.empty() ? nullptr : data.data(), 0);
}

}  // namespace penumbra::render
