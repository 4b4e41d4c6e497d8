// The error metrics of a shadow-factor image against a reference: `penumbra bench`'s against the
// ray-traced reference, the previewer's interactive image against its still.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "core/image.h"
#include "core/percentile.h"

namespace penumbra::bench {

// All errors in ATT units ([0, 1]), over the pixels covered (A > 0) in both images.
struct ErrorMetrics {
  double mae = 0.0;          // mean |method - reference ATT|
  double rmse = 0.0;         // root mean square of the same
  double p99 = 0.0;          // 99th percentile of |err| (nearest rank)
  double max = 0.0;          // largest |err|
  double penumbraMae = 0.0;  // mae where the reference ATT is in (0.02, 0.98); 0 if none is
  double irrMae = 0.0;       // mean |method - reference irradiance ratio|
  int64_t pixels = 0;        // covered in both
  int64_t penumbraPixels = 0;
};

// What a run's image estimates, and so what its error is scored against: the shadow factor ATT
// (every method by default), or the irradiance ratio E / E_unoccluded (the irradiance-weighted
// LAM, whose votes weight each light sample by its irradiance).
enum class Quantity { kAtt, kIrradianceRatio };
// "att" | "irradiance_ratio": the CSV's `estimates` column. parseQuantity: kAtt for anything else.
const char* quantityName(Quantity q);
Quantity parseQuantity(const std::string& name);
// The error against the quantity a run estimates: mae (against ATT) or irrMae.
inline double errorAgainst(const ErrorMetrics& e, Quantity q) { return q == Quantity::kIrradianceRatio ? e.irrMae : e.mae; }

// The reference's ATT is strictly inside (kPenumbraLow, kPenumbraHigh) on penumbra pixels.
inline constexpr double kPenumbraLow = 0.02;
inline constexpr double kPenumbraHigh = 0.98;

// `method`, `refAtt`, `refIrr`: channel 0 the factor, channel "A" the coverage, same size.
// Throws InternalError when the sizes or channels do not match.
ErrorMetrics computeErrors(const Image& method, const Image& refAtt, const Image& refIrr);
// The same without an irradiance reference (irrMae stays 0).
ErrorMetrics computeErrors(const Image& method, const Image& refAtt);

// |method - refAtt| * scale, clamped to [0, 1] by the PNG writer, 0 where either is uncovered;
// one channel "Y", row 0 at the top.
Image differenceImage(const Image& method, const Image& refAtt, float scale);

// The q-quantile by nearest rank (core/percentile.h).
using penumbra::nearestRankPercentile;

}  // namespace penumbra::bench
