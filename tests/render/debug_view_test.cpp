// The previewer's LAM debug views: every mode compiles and draws, and the layer-count view
// tells a texel under the occluder (occluder + floor: 2 layers) from open floor (1 layer).
#include "render/debug_view.h"

#include <gtest/gtest.h>

#include "render_fixture.h"
#include "scene/shapes.h"

namespace penumbra::test {

TEST(DebugView, LayerCountSeparatesOccludedFromOpenFloor) {
  ensureContext();
  scene::Scene s;
  s.meshes.push_back(groundPlane(6.0f));
  s.meshes.push_back(scene::makePlane(1.0f, 1.0f, glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0))));
  s.lights.push_back(downRectLight(2.0f, 3.0f));
  // Straight below the light, so the floor's pixels map to the LAM texels above them.
  s.camera = topDownCamera(2.9f, 1.5f);
  render::Renderer r(s);
  shadow::ShadowSettings st;
  st.lightSamples = 16;
  st.lamSize = 256;
  r.setSettings(st);
  const int w = 96, h = 96;
  r.renderFrame(s.camera, w, h);
  Image pos = r.readPositions();

  gpu::Texture target = gpu::createTexture2D(GL_RGBA8, w, h);
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  glNamedFramebufferTexture(fbo, GL_COLOR_ATTACHMENT0, target.id(), 0);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  render::DebugView view;
  for (int mode = 0; mode <= 4; ++mode) {
    view.drawLam(r, static_cast<render::DebugMode>(mode), 0, 0, 0, w, h);
    ASSERT_EQ(glGetError(), static_cast<GLenum>(GL_NO_ERROR)) << mode;
  }
  view.drawLam(r, render::DebugMode::kLayerCount, 0, 0, 0, w, h);
  std::vector<unsigned char> px(static_cast<size_t>(w) * h * 4);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glDeleteFramebuffers(1, &fbo);

  // The camera looks down from above the occluder: it sees the occluder's top in the middle
  // (whose texels hold the occluder and the floor below: 2 layers) and open floor around it.
  int two = 0, one = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int gy = h - 1 - y;  // readPixels rows are bottom-up; readPositions rows top-down
      if (pos.at(x, gy, 3) == 0.0f) continue;
      const unsigned char* c = &px[(static_cast<size_t>(y) * w + x) * 4];
      bool onOccluder = std::abs(pos.at(x, gy, 1) - 1.0f) < 1e-3f;
      float wx = std::abs(pos.at(x, gy, 0)), wz = std::abs(pos.at(x, gy, 2));
      float m = std::max(wx, wz);
      if (onOccluder && m < 0.4f) {
        EXPECT_EQ(c[1], 204) << x << "," << y << " rgb " << int(c[0]) << " " << int(c[1]) << " " << int(c[2]);  // palette(1) = (0.3, 0.8, 0.3): two layers
        ++two;
      } else if (!onOccluder && m > 0.9f && m < 1.15f) {
        EXPECT_EQ(c[0], 230) << x << "," << y;  // palette(0) = (0.9, 0.25, 0.2): one layer
        ++one;
      }
    }
  EXPECT_GT(two, 100);
  EXPECT_GT(one, 100);
}

}  // namespace penumbra::test
