// What a comparison shows a person: the heat-map diff image and the self-contained HTML report.
#pragma once
#include <string>
#include <vector>

#include "compare/image_compare.h"
#include "core/image.h"

namespace penumbra::compare {

// The image as a person sees it: channels R, G, B in [0, 1], display-referred. Colour from R,
// G, B when `channels` holds them, else grey from channels[0] (scaled by 1 / its maximum when
// that is above 1); `linear` values (EXR) get the sRGB transfer curve, PNG values are shown as
// stored.
Image displayImage(const Image& image, bool linear, const std::vector<std::string>& channels);

// The heat map: the expected image's display faded to dark grey; every pixel that differs
// coloured by its difference (result.difference, abs or FLIP) scaled to the largest one (dark
// red -> orange -> pale yellow), opaque where it is above `maxDiff`, blended in proportion to
// its size where it is within. R, G, B display.
Image heatMap(const Image& expectedDisplay, const CompareResult& result, double maxDiff);

// Standard base64 (RFC 4648, with '=' padding).
std::string base64Encode(const std::vector<unsigned char>& bytes);

// One self-contained HTML page: the figures, expected, actual and the heat map side by side
// (PNG data URIs), and a toggle between expected and actual in one place.
std::string reportHtml(const FileComparison& comparison, const CompareOptions& options);

// Writes the heat map of `comparison` as a PNG and the report as HTML, each atomically.
void writeHeatMap(const std::string& path, const FileComparison& comparison, const CompareOptions& options);
void writeReport(const std::string& path, const FileComparison& comparison, const CompareOptions& options);

}  // namespace penumbra::compare
