// The heat map, base64 and the HTML report of a comparison.
#include "compare/report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/text.h"

namespace penumbra::compare {

namespace {

struct Rgb {
  float r, g, b;
};

Rgb mix(Rgb a, Rgb b, float t) {
  return {a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t};
}

// t in [0, 1] -> dark red, red, orange, pale yellow (piecewise linear).
Rgb heatColour(float t) {
  static const Rgb stops[] = {{0.45f, 0.0f, 0.1f}, {0.9f, 0.1f, 0.1f}, {1.0f, 0.6f, 0.0f}, {1.0f, 1.0f, 0.6f}};
  const int n = static_cast<int>(std::size(stops)) - 1;
  t = std::clamp(t, 0.0f, 1.0f) * static_cast<float>(n);
  const int i = std::min(static_cast<int>(t), n - 1);
  return mix(stops[i], stops[i + 1], t - static_cast<float>(i));
}

std::string pngDataUri(const Image& display) {
  return "data:image/png;base64," + base64Encode(encodePng(display, PngEncoding::kDisplayColor));
}

std::string number(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

Image heatMapOf(const FileComparison& c, const CompareOptions& options) {
  return heatMap(displayImage(c.expected.image, c.expected.linear, c.result.channels), c.result,
                 options.maxDiff);
}

}  // namespace

Image displayImage(const Image& image, bool linear, const std::vector<std::string>& channels) {
  auto has = [&](const char* n) { return std::find(channels.begin(), channels.end(), n) != channels.end(); };
  const bool colour = has("R") && has("G") && has("B");
  int src[3];
  float scale = 1.0f;
  if (colour) {
    src[0] = image.channelIndex("R");
    src[1] = image.channelIndex("G");
    src[2] = image.channelIndex("B");
  } else {
    const int c = channels.empty() ? 0 : image.channelIndex(channels[0]);
    PENUMBRA_CHECK(c >= 0, "displayImage: no such channel");
    src[0] = src[1] = src[2] = c;
    float top = 0.0f;
    for (int y = 0; y < image.height(); ++y)
      for (int x = 0; x < image.width(); ++x)
        if (std::isfinite(image.at(x, y, c))) top = std::max(top, image.at(x, y, c));
    if (top > 1.0f) scale = 1.0f / top;
  }
  Image out(image.width(), image.height(), {"R", "G", "B"});
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      for (int k = 0; k < 3; ++k) {
        float v = image.at(x, y, src[k]) * scale;
        if (!std::isfinite(v)) v = 0.0f;
        out.at(x, y, k) = linear ? linearToSrgb(v) : std::clamp(v, 0.0f, 1.0f);
      }
  return out;
}

Image heatMap(const Image& expectedDisplay, const CompareResult& result, double maxDiff) {
  const Image& d = result.difference;
  PENUMBRA_CHECK(d.width() == expectedDisplay.width() && d.height() == expectedDisplay.height(),
                 "heatMap: sizes differ");
  const double top = std::isfinite(result.max) && result.max > 0.0 ? result.max : 1.0;
  Image out(d.width(), d.height(), {"R", "G", "B"});
  for (int y = 0; y < d.height(); ++y)
    for (int x = 0; x < d.width(); ++x) {
      const float lum = 0.2126f * expectedDisplay.at(x, y, 0) + 0.7152f * expectedDisplay.at(x, y, 1) +
                        0.0722f * expectedDisplay.at(x, y, 2);
      const float grey = 0.1f + 0.3f * lum;  // faded: the picture is recognisable, the heat stands out
      Rgb c{grey, grey, grey};
      const double diff = d.at(x, y, 0);
      if (d.at(x, y, 1) > 0.0f && diff > 0.0) {
        const float t = std::isfinite(diff) ? static_cast<float>(diff / top) : 1.0f;
        // Failing pixels opaque; those within the tolerance faintly, in proportion to their size.
        c = mix(c, heatColour(t), diff > maxDiff ? 1.0f : 0.6f * std::min(t, 1.0f));
      }
      out.at(x, y, 0) = c.r;
      out.at(x, y, 1) = c.g;
      out.at(x, y, 2) = c.b;
    }
  return out;
}

std::string base64Encode(const std::vector<unsigned char>& bytes) {
  static const char* kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    unsigned v = static_cast<unsigned>(bytes[i]) << 16;
    if (n > 1) v |= static_cast<unsigned>(bytes[i + 1]) << 8;
    if (n > 2) v |= bytes[i + 2];
    out += kAlphabet[(v >> 18) & 63];
    out += kAlphabet[(v >> 12) & 63];
    out += n > 1 ? kAlphabet[(v >> 6) & 63] : '=';
    out += n > 2 ? kAlphabet[v & 63] : '=';
  }
  return out;
}

std::string reportHtml(const FileComparison& c, const CompareOptions& options) {
  const CompareResult& r = c.result;
  const std::vector<std::string>& ch = r.channels;
  const std::string expectedUri = pngDataUri(displayImage(c.expected.image, c.expected.linear, ch));
  const std::string actualUri = pngDataUri(displayImage(c.actual.image, c.actual.linear, ch));
  const std::string diffUri = pngDataUri(heatMapOf(c, options));
  const std::string e = xmlEscape(c.expected.path), a = xmlEscape(c.actual.path);
  const int w = std::max(1, c.expected.image.width()), h = std::max(1, c.expected.image.height());
  // Small images are shown at twice their size, pixelated, so single pixels can be seen.
  const int scale = w <= 640 ? 2 : 1;
  const std::string size = "width=\"" + std::to_string(w * scale) + "\" height=\"" + std::to_string(h * scale) + "\"";
  std::string html;
  html += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n";
  html += "<title>penumbra compare: " + std::string(r.pass ? "PASS" : "FAIL") + " " + a + "</title>\n";
  html += "<style>body{font-family:sans-serif;margin:1em;background:#fafafa}"
          "img{image-rendering:pixelated;border:1px solid #888}figure{display:inline-block;margin:0 1em 1em 0}"
          "td,th{padding:2px 10px;text-align:left}.PASS{color:#060}.FAIL{color:#b00}</style></head><body>\n";
  html += "<h1 class=\"" + std::string(r.pass ? "PASS" : "FAIL") + "\">" + (r.pass ? "PASS" : "FAIL") + "</h1>\n";
  html += "<p>" + xmlEscape(summaryLine(r, options)) + "</p>\n<table>\n";
  html += "<tr><th>expected</th><td>" + e + "</td></tr>\n<tr><th>actual</th><td>" + a + "</td></tr>\n";
  html += "<tr><th>size</th><td>" + std::to_string(c.expected.image.width()) + " x " +
          std::to_string(c.expected.image.height()) + "</td></tr>\n";
  html += "<tr><th>metric</th><td>" + xmlEscape(metricName(options)) + "</td></tr>\n";
  html += "<tr><th>pixels compared</th><td>" + std::to_string(r.pixels) + "</td></tr>\n";
  html += "<tr><th>above --max-diff " + number(options.maxDiff) + "</th><td>" + std::to_string(r.above) +
          " (fraction " + number(r.fraction) + ", allowed " + number(options.maxFraction) + ")</td></tr>\n";
  html += "<tr><th>max / mean / p99</th><td>" + number(r.max) + " / " + number(r.mean) + " / " + number(r.p99) +
          "</td></tr>\n</table>\n";
  html += "<div>\n<figure><img id=\"expected\" alt=\"expected\" " + size + " src=\"" + expectedUri +
          "\"><figcaption>expected</figcaption></figure>\n";
  html += "<figure><img id=\"actual\" alt=\"actual\" " + size + " src=\"" + actualUri +
          "\"><figcaption>actual</figcaption></figure>\n";
  html += "<figure><img id=\"diff\" alt=\"difference\" " + size + " src=\"" + diffUri +
          "\"><figcaption>difference (top of the colour map: " + number(r.max) + ")</figcaption></figure>\n</div>\n";
  html += "<h2>Toggle</h2>\n<p><button id=\"toggle\" type=\"button\">show actual</button> "
          "(or click the image) <span id=\"which\">expected</span></p>\n";
  html += "<img id=\"flip\" alt=\"toggle between expected and actual\" " + size + ">\n";
  html += "<script>\n"
          "var showing = 'expected';\n"
          "function show(which) {\n"
          "  showing = which;\n"
          "  document.getElementById('flip').src = document.getElementById(which).src;\n"
          "  document.getElementById('which').textContent = which;\n"
          "  document.getElementById('toggle').textContent = 'show ' + (which === 'expected' ? 'actual' : 'expected');\n"
          "}\n"
          "function toggle() { show(showing === 'expected' ? 'actual' : 'expected'); }\n"
          "document.getElementById('toggle').onclick = toggle;\n"
          "document.getElementById('flip').onclick = toggle;\n"
          "show('expected');\n"
          "</script>\n</body></html>\n";
  return html;
}

void writeHeatMap(const std::string& path, const FileComparison& c, const CompareOptions& options) {
  writePng(path, heatMapOf(c, options), PngEncoding::kDisplayColor);
}

void writeReport(const std::string& path, const FileComparison& c, const CompareOptions& options) {
  writeTextAtomically(path, reportHtml(c, options));
}

}  // namespace penumbra::compare
