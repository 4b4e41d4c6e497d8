// LDR-FLIP (Andersson et al., HPG 2020): the perceptual difference of two display-referred sRGB images.
#pragma once
#include <vector>

#include "core/image.h"

namespace penumbra::compare {

// Pixels per degree of visual angle seen by an observer `distance` metres from a monitor
// `monitorWidth` metres wide showing `pixelsAcross` pixels across (small-angle approximation,
// as in the paper).
constexpr double pixelsPerDegree(double distance, double monitorWidth, double pixelsAcross) {
  return distance * (pixelsAcross / monitorWidth) * (3.14159265358979323846 / 180.0);
}

// The paper's observer: 0.7 m from a 0.7 m wide monitor 3840 pixels across, about 67.02 ppd.
inline constexpr double kFlipDefaultPpd = pixelsPerDegree(0.7, 0.7, 3840.0);
// The pixels per degree FLIP accepts: below 1 the feature kernels are narrower than a pixel,
// above 1000 the filters grow past any sensible viewing distance (and cost).
inline constexpr double kFlipMinPpd = 1.0, kFlipMaxPpd = 1000.0;

// The per-pixel maps, row-major (index y * width + x), each value in [0, 1].
struct FlipMaps {
  int width = 0, height = 0;
  std::vector<float> colour;   // dE_c: the compressed HyAB distance of the CSF-filtered colours
  std::vector<float> feature;  // dE_f: the edge / point feature difference, to the power qf
  std::vector<float> flip;     // FLIP = dE_c ^ (1 - dE_f)
};

// FLIP between two images of the same size whose channels R, G, B hold sRGB-encoded values
// (PNG values as stored; clamped to [0, 1], NaN read as 0), viewed at `ppd` pixels per degree.
// Symmetric in its two inputs. The filters clamp at the image's border (the edge pixel is
// repeated), as the reference implementation does. Throws InputError when a channel is missing,
// the sizes differ or `ppd` is outside [kFlipMinPpd, kFlipMaxPpd].
FlipMaps flipMaps(const Image& reference, const Image& test, double ppd = kFlipDefaultPpd);

}  // namespace penumbra::compare
