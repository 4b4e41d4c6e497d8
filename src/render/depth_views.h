// Depth views from light samples rendered into a DEPTH32F 2-D array, a batch at a time,
// and the views' parameters in an SSBO (shaders/common.glsl LightViewGpu).
#pragma once
#include <vector>

#include "gpu/bindings.h"
#include "gpu/program.h"
#include "gpu/resources.h"
#include "render/gpu_layouts.h"
#include "render/gpu_scene.h"
#include "shadow/light_view.h"

namespace penumbra::render {

// The std430 image of a view (render/gpu_layouts.h).
LightViewGpu toGpu(const shadow::LightView& v);

class DepthViews {
 public:
  // Room for `capacity` views of resolution x resolution texels.
  DepthViews(int resolution, int capacity);

  // Renders views[first .. first+count) into slots 0 .. count-1 (count <= capacity), each into
  // the lower-left resolution^2 texels of its slot (a view's resolution <= the maps').
  void render(const GpuScene& scene, const std::vector<shadow::LightView>& views, int first, int count);
  // Uploads every view's parameters to the SSBO at binding `binding` (shader index = view index).
  // Into a new buffer of max(views.size(), minCount) LightViewGpu, zero past the views (a
  // uniform block must be backed to its declared size).
  static void uploadViews(gpu::Buffer& buffer, const std::vector<shadow::LightView>& views, size_t minCount = 1);

  GLuint texture() const { return maps_.id(); }
  int resolution() const { return resolution_; }
  int capacity() const { return capacity_; }
  size_t bytes() const { return static_cast<size_t>(resolution_) * resolution_ * capacity_ * 4; }

 private:
  int resolution_;
  int capacity_;
  gpu::Texture maps_;
  gpu::Framebuffer fbo_;
  gpu::Program program_;
};

// A light's sample views (shadow::fitLightViews) in the shared-frame form read by
// shaders/sample_views.glsl: one rotation, one projection size, a per-view eye offset and
// shear in a uniform buffer (binding 1), at most 1024 views.
class SampleViewsUniforms {
 public:
  SampleViewsUniforms(const std::vector<shadow::LightView>& views, const glm::vec3& centreEye);
  // Binds the buffer and sets the uniforms on `program`.
  void bind(const gpu::Program& program) const;

 private:
  gpu::Buffer ubo_;
  glm::mat4 frame_{1.0f};
  glm::vec4 proj_{0.0f};
  float resolution_ = 0.0f;
};

// Which of a light's hemicube faces takes a light point's vote for a point, as the vote passes
// read it (shaders/light_views.glsl votesFor, mayHold, surelyHolds): the light's centre, frame
// and half extents, and the plan's index of each face kind. At most MAX_LIGHT_FACES faces.
class FaceOwners {
 public:
  FaceOwners() = default;
  FaceOwners(const scene::Light& light, const std::vector<shadow::LightFace>& faces);
  // Sets the uOwn* uniforms, uFaceOfKind, uKindOfFace and uConeFaces on `program`.
  void apply(const gpu::Program& program) const;

 private:
  glm::vec3 centre_{0.0f}, right_{1, 0, 0}, up_{0, 1, 0}, dir_{0, 0, 1};
  glm::vec2 half_{0.0f};
  int faceOfKind_[5] = {-1, -1, -1, -1, -1};
  int kindOfFace_[MAX_LIGHT_FACES] = {};
  int faces_ = 0;
};

}  // namespace penumbra::render
