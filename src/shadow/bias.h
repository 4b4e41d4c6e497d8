// The epsilon/bias policy: one length in metres, derived from the scene's scale and the
// light views' texel size unless the user sets it, used relative to depth on the GPU.
#pragma once
#include "shadow/light_view.h"

namespace penumbra::shadow {

// The epsilon (metres) at the reference depth `refDepth` (the light centre's distance to
// the region's centre): 2 texel footprints of the centre view there plus 1e-5 of the
// region's diagonal. It separates LAM layers, matches pixels to layers, and is the
// constant part of every shadow-map compare (normal offset adds one texel on top).
float defaultEpsilon(const LightView& centre, const Bounds3& region);
float referenceDepth(const LightView& centre, const Bounds3& region);
// Epsilon as a fraction of view depth: what the shaders use, so that it scales with the
// texel footprint, which grows linearly with depth.
float relativeEpsilon(float epsilonMetres, const LightView& centre, const Bounds3& region);

}  // namespace penumbra::shadow
