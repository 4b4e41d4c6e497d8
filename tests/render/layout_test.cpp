// The std430 structs of render/gpu_layouts.h against the driver's own layout of the shaders'
// declarations (shaders/common.glsl, compiled in shaders/layout_probe.comp), and the binding
// points the shaders declare against shaders/bindings.h.
#include <gtest/gtest.h>

#include <cstddef>
#include <utility>

#include "gpu/bindings.h"
#include "gpu/program.h"
#include "render/gpu_layouts.h"
#include "render_fixture.h"

namespace penumbra::render {
namespace {

GLint resourceProperty(GLuint program, GLenum interface, const char* name, GLenum property) {
  GLuint index = glGetProgramResourceIndex(program, interface, name);
  EXPECT_NE(index, GL_INVALID_INDEX) << name;
  if (index == GL_INVALID_INDEX) return -1;
  GLint value = -1;
  glGetProgramResourceiv(program, interface, index, 1, &property, 1, nullptr, &value);
  return value;
}

GLint offsetOf(GLuint p, const char* name) { return resourceProperty(p, GL_BUFFER_VARIABLE, name, GL_OFFSET); }

TEST(GpuLayouts, Std430StructsMatchTheShaders) {
  test::ensureContext();
  gpu::Program probe = gpu::Program::compute("layout_probe.comp");
  const GLuint p = probe.id();
  // Each member's offset in the driver's std430 layout against the C++ struct's.
  const std::pair<const char*, size_t> members[] = {
      {"lights[0].position", offsetof(LightGpu, position)},    {"lights[0].direction", offsetof(LightGpu, direction)},
      {"lights[0].radiance", offsetof(LightGpu, radiance)},    {"lights[0].outline", offsetof(LightGpu, outline)},
      {"lights[0].shade", offsetof(LightGpu, shade)},
      {"views[0].viewProj", offsetof(LightViewGpu, viewProj)}, {"views[0].view", offsetof(LightViewGpu, view)},
      {"views[0].params", offsetof(LightViewGpu, params)},     {"views[0].eye", offsetof(LightViewGpu, eye)}};
  for (const auto& [name, offset] : members) EXPECT_EQ(offsetOf(p, name), static_cast<GLint>(offset)) << name;
  // And the array strides against the structs' sizes.
  EXPECT_EQ(resourceProperty(p, GL_BUFFER_VARIABLE, "lights[0].position", GL_TOP_LEVEL_ARRAY_STRIDE),
            static_cast<GLint>(sizeof(LightGpu)));
  EXPECT_EQ(resourceProperty(p, GL_BUFFER_VARIABLE, "views[0].viewProj", GL_TOP_LEVEL_ARRAY_STRIDE),
            static_cast<GLint>(sizeof(LightViewGpu)));
  // Column-major mat4: 16 bytes between columns, as glm stores them.
  EXPECT_EQ(resourceProperty(p, GL_BUFFER_VARIABLE, "views[0].view", GL_MATRIX_STRIDE), 16);
  // The blocks sit at the binding points the header names.
  EXPECT_EQ(resourceProperty(p, GL_SHADER_STORAGE_BLOCK, "Lights", GL_BUFFER_BINDING), BIND_SSBO_LIGHTS);
  EXPECT_EQ(resourceProperty(p, GL_SHADER_STORAGE_BLOCK, "Views", GL_BUFFER_BINDING), BIND_SSBO_VIEWS);
}

TEST(GpuLayouts, ShadersBindWhereTheHeaderSays) {
  // The shade pass's samplers and buffers, read back from the linked program.
  test::ensureContext();
  gpu::Program shade = gpu::Program::graphics("fullscreen.vert", "shade.frag",
                                              {"SHADOW_TEXTURE", "SHADOW_HARD", "LIGHT_POINT", "LIGHT_RECT", "LIGHT_DISK"});
  const GLuint p = shade.id();
  auto unit = [&](const char* name) {
    GLint loc = glGetUniformLocation(p, name);
    EXPECT_GE(loc, 0) << name;
    GLint v = -1;
    if (loc >= 0) glGetUniformiv(p, loc, &v);
    return v;
  };
  EXPECT_EQ(unit("gPosition"), BIND_TEX_GBUFFER_POSITION);
  EXPECT_EQ(unit("gNormal"), BIND_TEX_GBUFFER_NORMAL);
  EXPECT_EQ(unit("gAlbedo"), BIND_TEX_GBUFFER_ALBEDO);
  EXPECT_EQ(unit("uShadowTexture"), BIND_TEX_SHADOW_INPUT);
  EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "Lights", GL_BUFFER_BINDING), BIND_UBO_LIGHTS);
  EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "Outlines", GL_BUFFER_BINDING), BIND_UBO_OUTLINES);
  // The blocks' std140 layout is the std430 one above (a struct of vec4s), at the declared sizes
  // the renderer uploads.
  auto uniformOffset = [&](const char* name) { return resourceProperty(p, GL_UNIFORM, name, GL_OFFSET); };
  EXPECT_EQ(uniformOffset("lights[0].shade"), static_cast<GLint>(offsetof(LightGpu, shade)));
  EXPECT_EQ(uniformOffset("lights[1].position") - uniformOffset("lights[0].position"),
            static_cast<GLint>(sizeof(LightGpu)));
  EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "Lights", GL_BUFFER_DATA_SIZE),
            static_cast<GLint>(MAX_LIGHTS * sizeof(LightGpu)));
  EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "Outlines", GL_BUFFER_DATA_SIZE),
            static_cast<GLint>(4 * MAX_LIGHTS * sizeof(glm::vec4)));
  // The hard maps' views: a uniform block, or a storage buffer past MAX_HARD_VIEWS.
  EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "HardViews", GL_BUFFER_BINDING), BIND_UBO_HARD_VIEWS);
  EXPECT_EQ(uniformOffset("hardViews[1].eye") - uniformOffset("hardViews[0].eye"), static_cast<GLint>(sizeof(LightViewGpu)));
  EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "HardViews", GL_BUFFER_DATA_SIZE),
            static_cast<GLint>(MAX_HARD_VIEWS * sizeof(LightViewGpu)));
  gpu::Program many = gpu::Program::graphics("fullscreen.vert", "shade.frag",
                                             {"SHADOW_HARD", "LIGHT_POINT", "LIGHT_RECT", "HARD_VIEWS_SSBO"});
  EXPECT_EQ(resourceProperty(many.id(), GL_SHADER_STORAGE_BLOCK, "HardViews", GL_BUFFER_BINDING), BIND_SSBO_HARD_VIEWS);
}

// The LAM display passes (lam_shadow.comp, lam_fallback.comp): the LAM, its resident views'
// block and the fallback list where the header and Renderer's offsets say.
TEST(GpuLayouts, TheLamDisplayPassesBindWhereTheHeaderSays) {
  test::ensureContext();
  for (const char* file : {"lam_shadow.comp", "lam_fallback.comp"}) {
    SCOPED_TRACE(file);
    gpu::Program prog = gpu::Program::compute(file, {"LAM_FACES 5"});
    const GLuint p = prog.id();
    EXPECT_GE(glGetUniformLocation(p, "uLamEpsRel"), 0);
    GLint group[3] = {0, 0, 0};  // the sizes the dispatches in render/lam.cpp divide by
    glGetProgramiv(p, GL_COMPUTE_WORK_GROUP_SIZE, group);
    if (std::string(file) == "lam_shadow.comp")
      EXPECT_EQ(std::vector<GLint>(group, group + 3), (std::vector<GLint>{LAM_DISPLAY_GROUP_X, LAM_DISPLAY_GROUP_Y, 1}));
    else
      EXPECT_EQ(std::vector<GLint>(group, group + 3), (std::vector<GLint>{LAM_FALLBACK_GROUP, 1, 1}));
    EXPECT_LT(glGetUniformLocation(p, "uLamFaces"), 0) << "LAM_FACES makes the face count a constant";
    EXPECT_EQ(resourceProperty(p, GL_SHADER_STORAGE_BLOCK, "LamFallbackList", GL_BUFFER_BINDING), BIND_SSBO_LAM_FALLBACK);
    EXPECT_EQ(resourceProperty(p, GL_BUFFER_VARIABLE, "counted", GL_OFFSET), 16);  // Renderer's kLamCountedOffset
    EXPECT_EQ(resourceProperty(p, GL_BUFFER_VARIABLE, "pixels[0]", GL_OFFSET), 20);  // kLamPixelsOffset
    auto uniformOffset = [&](const char* name) { return resourceProperty(p, GL_UNIFORM, name, GL_OFFSET); };
    if (std::string(file) == "lam_fallback.comp") {  // the shader that reads the resident views
      EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "LamResident", GL_BUFFER_BINDING), BIND_UBO_LAM_RESIDENT);
      // LightViewGpu in std140 (mat4s and vec4s: the std430 layout).
      EXPECT_EQ(uniformOffset("lamFallback[0].eye"), static_cast<GLint>(offsetof(LightViewGpu, eye)));
      EXPECT_EQ(uniformOffset("lamFallback[1].viewProj") - uniformOffset("lamFallback[0].viewProj"),
                static_cast<GLint>(sizeof(LightViewGpu)));
      EXPECT_EQ(resourceProperty(p, GL_UNIFORM_BLOCK, "LamResident", GL_BUFFER_DATA_SIZE),
                static_cast<GLint>(MAX_LAM_RESIDENT * sizeof(LightViewGpu)));
    }
  }
}

}  // namespace
}  // namespace penumbra::render
