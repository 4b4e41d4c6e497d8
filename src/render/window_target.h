// The window's own framebuffer (0) and the one bound now: binding, clearing, a scissored
// region, and reading back what is shown. The previewer draws through these so that src/app makes no GL call.
#pragma once
#include "core/image.h"
#include "core/math.h"

namespace penumbra::render {

// Binds the window's framebuffer with a width x height viewport (at least 1 x 1).
void bindWindow(int width, int height);
// Sets a width x height viewport on the framebuffer bound now (the window's, or the display
// cache's) and clears it to `colour` (RGB as given to GL, alpha 1).
void clearViewport(int width, int height, const glm::vec3& colour);

// Drawing limited to a rectangle (pixels, origin at the bottom left, as GL's) while alive.
class ScissorRegion {
 public:
  ScissorRegion(int x, int y, int width, int height);
  ~ScissorRegion();
  ScissorRegion(const ScissorRegion&) = delete;
  ScissorRegion& operator=(const ScissorRegion&) = delete;
};

// The current read framebuffer's rectangle as display-referred colour (what the window shows),
// converted to linear so writePng's sRGB encoding gives back the same bytes. Row 0 at the top.
Image readDisplayed(int x, int y, int width, int height);

}  // namespace penumbra::render
