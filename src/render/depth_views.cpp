// DepthViews: batched depth-only rendering from light samples.
#include "render/depth_views.h"
#include "gpu/bindings.h"

#include <glm/gtc/type_ptr.hpp>

#include "core/error.h"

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
  GLint callerViewport[4];
  glGetIntegerv(GL_VIEWPORT, callerViewport);  // restored below: views change it per size
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);  // reversed Z
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);  // both faces occlude: thin, open and two-sided geometry shadows
  program_.use();
  const GLint loc = program_.location("uViewProj");
  for (int i = 0; i < count; ++i) {
    // A view smaller than the maps uses their lower-left corner (its own texel grid).
    const int r = views[first + i].resolution;
    PENUMBRA_CHECK(r >= 1 && r <= resolution_, "a view's resolution is at most its maps'");
    glViewport(0, 0, r, r);
    glNamedFramebufferTextureLayer(fbo_.id(), GL_DEPTH_ATTACHMENT, maps_.id(), 0, i);
    glClearDepthf(0.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    glProgramUniformMatrix4fv(program_.id(), loc, 1, GL_FALSE, glm::value_ptr(views[first + i].viewProj));
    scene.drawAll();
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(callerViewport[0], callerViewport[1], callerViewport[2], callerViewport[3]);
}

void DepthViews::uploadViews(gpu::Buffer& buffer, const std::vector<shadow::LightView>& views, size_t minCount) {
  std::vector<LightViewGpu> data(std::max<size_t>({views.size(), minCount, 1}), LightViewGpu{});
  for (size_t i = 0; i < views.size(); ++i) data[i] = toGpu(views[i]);
  buffer = gpu::createBuffer(static_cast<GLsizeiptr>(data.size() * sizeof(LightViewGpu)), data.data(), 0);
}

SampleViewsUniforms::SampleViewsUniforms(const std::vector<shadow::LightView>& views, const glm::vec3& centreEye) {
  PENUMBRA_CHECK(!views.empty() && views.size() <= 1024, "1 to 1024 sample views");
  const shadow::LightView& v0 = views[0];
  // The centre's view space: the views' rotation about the light's centre.
  frame_ = v0.view * glm::translate(glm::mat4(1.0f), v0.eye - centreEye);
  proj_ = glm::vec4(v0.proj[0][0], v0.proj[1][1], v0.nearPlane, v0.farPlane);
  resolution_ = static_cast<float>(v0.resolution);
  std::vector<glm::vec4> shear(1024, glm::vec4(0.0f));
  for (size_t i = 0; i < views.size(); ++i) {
    glm::vec3 o = glm::vec3(frame_ * glm::vec4(views[i].eye, 1.0f));
    PENUMBRA_CHECK(std::abs(o.z) <= 1e-4f * (std::abs(o.x) + std::abs(o.y) + proj_.z),
                   "sample views must have their eyes on the light's plane");
    shear[i] = glm::vec4(o.x, o.y, views[i].proj[2][0], views[i].proj[2][1]);
  }
  ubo_ = gpu::createBuffer(static_cast<GLsizeiptr>(shear.size() * sizeof(glm::vec4)), shear.data(), 0);
}

void SampleViewsUniforms::bind(const gpu::Program& p) const {
  glBindBufferBase(GL_UNIFORM_BUFFER, BIND_UBO_SAMPLE_VIEWS, ubo_.id());
  p.set("uSampleFrame", frame_);
  p.set("uSampleProj", proj_);
  p.set("uSampleRes", resolution_);
}

FaceOwners::FaceOwners(const scene::Light& light, const std::vector<shadow::LightFace>& faces)
    : centre_(light.position), faces_(static_cast<int>(faces.size())) {
  PENUMBRA_CHECK(faces.size() <= MAX_LIGHT_FACES, "at most MAX_LIGHT_FACES faces");
  if (faces.size() <= 1) return;  // nothing to choose
  right_ = light.right();
  up_ = light.upOrtho();
  dir_ = light.direction;
  half_ = glm::vec2(light.extentAlong(right_), light.extentAlong(up_));
  for (size_t f = 0; f < faces.size(); ++f) {
    // The order of shadow::FaceKind after kSingle: front, right, left, up, down.
    const int kind = static_cast<int>(faces[f].kind) - static_cast<int>(shadow::FaceKind::kFront);
    PENUMBRA_CHECK(kind >= 0 && kind < 5, "several faces are a hemicube's");
    faceOfKind_[kind] = static_cast<int>(f);
    kindOfFace_[f] = kind;
  }
}

void FaceOwners::apply(const gpu::Program& program) const {
  program.set("uOwnCentre", centre_);
  program.set("uOwnRight", right_);
  program.set("uOwnUp", up_);
  program.set("uOwnDir", dir_);
  program.set("uOwnHalf", half_);
  glProgramUniform1iv(program.id(), program.location("uFaceOfKind"), 5, faceOfKind_);
  glProgramUniform1iv(program.id(), program.location("uKindOfFace"), MAX_LIGHT_FACES, kindOfFace_);
  program.set("uConeFaces", faces_);
}

}  // namespace penumbra::render
