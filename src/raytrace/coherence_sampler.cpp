// Coherence-based sampling over serpentine tiles, and brute force over rows.
#include "raytrace/coherence_sampler.h"

#include "core/error.h"

namespace penumbra::raytrace {

namespace {

// Scratch for one worker's run of pixels (a row or a tile).
class PixelSampler {
 public:
  PixelSampler(const ShadowTracer& tracer, const LightCells& cells, const CoherenceSettings& settings)
      : tracer_(tracer), cells_(cells), settings_(settings), n_(cells.count()), c_(cells.cells()),
        vis_(n_), pred_(n_), occ_(n_), stamp_(n_, 0) {
    // The border ring in walking order (bottom row, right column, top row reversed, left column
    // reversed), so that the strided subset is spread evenly around the light.
    if (c_ == 1) {
      ring_.push_back(0);
    } else {
      for (int x = 0; x < c_; ++x) ring_.push_back(x);
      for (int y = 1; y < c_; ++y) ring_.push_back(c_ - 1 + c_ * y);
      for (int x = c_ - 2; x >= 0; --x) ring_.push_back(x + c_ * (c_ - 1));
      for (int y = c_ - 2; y >= 1; --y) ring_.push_back(c_ * y);
    }
    queue_.reserve(8 * n_);
  }

  // Every cell; returns the rays traced.
  int full(const glm::vec3& origin) {
    tracer_.occludedMany(origin, cells_.points(), occ_);
    for (int c = 0; c < n_; ++c) vis_[c] = occ_[c] ? 0 : 1;
    return n_;
  }

  // Predicts from visibility image a (required), b (optional second neighbour) and d (the
  // pixel diagonally between them, optional); returns the rays traced. `step` rotates the
  // strided subsets from pixel to pixel.
  int coherent(const glm::vec3& origin, int step, const uint8_t* a, const uint8_t* b, const uint8_t* d) {
    ++generation_;
    rays_ = 0;
    queue_.clear();
    disagree_.clear();
    for (int c = 0; c < n_; ++c) {
      pred_[c] = a[c];
      if (b && a[c] != b[c]) {
        if (d) pred_[c] = a[c] != d[c] ? a[c] : b[c];
        disagree_.push_back(c);
      }
    }
    vis_ = pred_;
    // Border cells by rule.
    int stride = settings_.borderRule == BorderRule::kAll ? 1 : std::max(1, settings_.borderStride);
    int phase = step % stride;
    for (size_t k = 0; k < ring_.size(); ++k)
      if (static_cast<int>(k % stride) == phase) trace(origin, ring_[k]);
    // Cells on a blocked/unblocked boundary of the prediction (both sides), by stride.
    int bs = std::max(1, settings_.boundaryStride);
    for (int y = 0; y < c_; ++y)
      for (int x = 0; x < c_; ++x) {
        if ((x + y + step) % bs != 0) continue;
        int c = x + c_ * y;
        uint8_t v = pred_[c];
        if ((x > 0 && pred_[c - 1] != v) || (x + 1 < c_ && pred_[c + 1] != v) ||
            (y > 0 && pred_[c - c_] != v) || (y + 1 < c_ && pred_[c + c_] != v))
          trace(origin, c);
      }
    for (int c : disagree_) trace(origin, c);
    // Propagate contradictions.
    while (!queue_.empty()) {
      int c = queue_.back();
      queue_.pop_back();
      trace(origin, c);
    }
    return rays_;
  }

  const uint8_t* visibility() const { return vis_.data(); }

 private:
  void trace(const glm::vec3& origin, int c) {
    if (stamp_[c] == generation_) return;
    stamp_[c] = generation_;
    ++rays_;
    uint8_t v = tracer_.occluded(origin, cells_.points()[c]) ? 0 : 1;
    if (v == pred_[c]) return;
    vis_[c] = v;
    int x = c % c_, y = c / c_;
    // All 8 neighbours: a thin occluder's shadow is a broken line of single blocked cells
    // that moves diagonally as often as not; 4-neighbour propagation loses it.
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int xx = x + dx, yy = y + dy;
        if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= c_ || yy >= c_) continue;
        queue_.push_back(xx + c_ * yy);
      }
  }

  const ShadowTracer& tracer_;
  const LightCells& cells_;
  const CoherenceSettings& settings_;
  const int n_, c_;
  std::vector<uint8_t> vis_, pred_, occ_;
  std::vector<uint32_t> stamp_;
  uint32_t generation_ = 0;
  int rays_ = 0;
  std::vector<int> ring_, queue_, disagree_;
};

}  // namespace

void sampleLight(const ShadowTracer& tracer, const LightCells& cells, const Receivers& receivers, float epsilon,
                 const CoherenceSettings& settings, VisibilityResult& out, const ProgressSpan& progress) {
  receivers.validate();
  if (settings.tileSize < 1) throw InputError("coherence tile size must be at least 1");
  const int w = receivers.width, h = receivers.height;
  const scene::Light& light = cells.light();
  out.attenuation = Image(w, h, {"Y", "A"});
  out.irradianceRatio = Image(w, h, {"Y", "A"});
  out.raysPerPixel = Image(w, h, {"Y"});
  std::vector<int> rays(receivers.pixelCount(), -1);  // -1: not shaded

  auto shadeable = [&](int x, int y) {
    size_t k = receivers.index(x, y);
    return receivers.covered[k] != 0;
  };
  // Writes one pixel's outputs; returns false (and writes zeros) when it receives no light.
  auto write = [&](int x, int y, const uint8_t* vis, int n) {
    size_t k = receivers.index(x, y);
    LightCells::Summary s = cells.summarize(receivers.position[k], receivers.normal[k], vis);
    out.attenuation.at(x, y, 0) = s.attenuation;
    out.attenuation.at(x, y, 1) = 1.0f;
    out.irradianceRatio.at(x, y, 0) = s.irradianceRatio;
    out.irradianceRatio.at(x, y, 1) = 1.0f;
    out.raysPerPixel.at(x, y, 0) = static_cast<float>(n);
    rays[k] = n;
  };
  auto writeDark = [&](int x, int y) {
    out.attenuation.at(x, y, 1) = 1.0f;
    out.irradianceRatio.at(x, y, 1) = 1.0f;
  };
  auto originOf = [&](size_t k) {
    return shadowRayOrigin(receivers.position[k], receivers.normal[k], light.position, epsilon);
  };

  if (!settings.enabled) {
    // Brute force: every cell, parallel over rows.
    parallelForWithProgress(h, [&](int y) {
      PixelSampler sampler(tracer, cells, settings);
      for (int x = 0; x < w; ++x) {
        if (!shadeable(x, y)) continue;
        size_t k = receivers.index(x, y);
        if (!inFrontOfLight(light, receivers.position[k])) { writeDark(x, y); continue; }
        int n = sampler.full(originOf(k));
        write(x, y, sampler.visibility(), n);
      }
    }, progress);
  } else {
    const int t = settings.tileSize;
    const int tilesX = (w + t - 1) / t, tilesY = (h + t - 1) / t;
    const float cosMax = std::cos(settings.maxNormalAngle);
    // Is the receiver at (x, y) valid (covered, lit side) and where is it?
    auto valid = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < w && y < h && shadeable(x, y) &&
             inFrontOfLight(light, receivers.position[receivers.index(x, y)]);
    };
    auto pos = [&](int x, int y) { return receivers.position[receivers.index(x, y)]; };
    // Coherence from (px, py) to the neighbouring (x, y), both valid.
    auto coherentStep = [&](int px, int py, int x, int y) {
      size_t kp = receivers.index(px, py), k = receivers.index(x, y);
      if (glm::dot(receivers.normal[kp], receivers.normal[k]) < cosMax) return false;
      float d = glm::distance(receivers.position[kp], receivers.position[k]);
      int dx = x - px, dy = y - py;
      float ref = 0.0f;
      if (valid(px - dx, py - dy)) ref = std::max(ref, glm::distance(pos(px - dx, py - dy), pos(px, py)));
      if (valid(x + dx, y + dy)) ref = std::max(ref, glm::distance(pos(x + dx, y + dy), pos(x, y)));
      return ref == 0.0f || d <= settings.jumpFactor * ref;
    };
    parallelForWithProgress(tilesX * tilesY, [&](int tile) {
      const int x0 = (tile % tilesX) * t, y0 = (tile / tilesX) * t;
      const int x1 = std::min(x0 + t, w), y1 = std::min(y0 + t, h);
      const int tw = x1 - x0;
      const size_t n = static_cast<size_t>(cells.count());
      PixelSampler sampler(tracer, cells, settings);
      // Visibility images of this tile's previous and current rows, and which are computed.
      std::vector<uint8_t> rowAbove(tw * n), rowHere(tw * n), doneAbove(tw, 0), doneHere(tw, 0);
      int px = -1, py = -1;              // previous pixel in scan order, if computed
      const uint8_t* prevVis = nullptr;  // its visibility image
      int step = 0;
      for (int y = y0; y < y1; ++y) {
        const bool forward = ((y - y0) % 2) == 0;
        std::fill(doneHere.begin(), doneHere.end(), 0);
        for (int i = 0; i < tw; ++i, ++step) {
          const int x = forward ? x0 + i : x1 - 1 - i;
          const int xi = x - x0;
          if (!shadeable(x, y)) { px = -1; continue; }
          if (!valid(x, y)) { writeDark(x, y); px = -1; continue; }
          const glm::vec3 origin = originOf(receivers.index(x, y));
          // Predictors: the previous pixel in scan order (beside, or above at a row turn) and,
          // with two-neighbour prediction, the one above when that is a different pixel.
          const uint8_t* a = px >= 0 && coherentStep(px, py, x, y) ? prevVis : nullptr;
          const uint8_t* b = nullptr;
          const bool aboveIsPrev = px == x && py == y - 1;
          if (settings.twoNeighbourPrediction && y > y0 && !aboveIsPrev && doneAbove[xi] && coherentStep(x, y - 1, x, y))
            b = &rowAbove[xi * n];
          const uint8_t* d = nullptr;
          if (a && b && doneAbove[px - x0] && coherentStep(px, y - 1, px, y) && coherentStep(px, y - 1, x, y - 1))
            d = &rowAbove[(px - x0) * n];
          if (!a) std::swap(a, b);
          int rays = a ? sampler.coherent(origin, step, a, b, d) : sampler.full(origin);
          write(x, y, sampler.visibility(), rays);
          std::copy(sampler.visibility(), sampler.visibility() + n, &rowHere[xi * n]);
          doneHere[xi] = 1;
          px = x;
          py = y;
          prevVis = &rowHere[xi * n];
        }
        // Swapping the vectors keeps prevVis valid: it now points into rowAbove.
        std::swap(rowAbove, rowHere);
        std::swap(doneAbove, doneHere);
      }
    }, progress);
  }

  // Statistics, in pixel order.
  Stats& st = out.stats;
  st.raysTotal = 0;
  st.shadedPixels = 0;
  st.raysPerPixelMax = 0;
  for (int n : rays) {
    if (n < 0) continue;
    st.raysTotal += static_cast<uint64_t>(n);
    ++st.shadedPixels;
    st.raysPerPixelMax = std::max(st.raysPerPixelMax, n);
  }
  st.raysPerPixelMean = st.shadedPixels > 0 ? static_cast<double>(st.raysTotal) / st.shadedPixels : 0.0;
}

}  // namespace penumbra::raytrace
