// The coherence sampler as it was before its rays were batched (one ray at a time, a queue
// for the flood fill; setReceiver testing every cell with belowSurface), kept verbatim but for
// its name as the oracle of coherence_sampler_test: the batched sampler must match it bit for bit.
#include "queue_sampler.h"

#include "core/error.h"

namespace penumbra::raytrace::testing {

namespace {

// Scratch for one worker's run of pixels (a row or a tile). Visibility images are C rows of
// cell bits (cell_bits.h), so prediction, boundaries and masks are a few word operations.
class PixelSampler {
 public:
  PixelSampler(const ShadowTracer& tracer, const LightCells& cells, const CoherenceSettings& settings)
      : tracer_(tracer), cells_(cells), c_(cells.cells()), n_(cells.count()), vis_(c_), pred_(c_), traced_(c_),
        occ_(n_) {
    // The border ring in walking order (bottom row, right column, top row reversed, left column
    // reversed), so that a strided subset is spread evenly around the light; one mask per phase.
    std::vector<int> ring;
    if (c_ == 1) {
      ring.push_back(0);
    } else {
      for (int x = 0; x < c_; ++x) ring.push_back(x);
      for (int y = 1; y < c_; ++y) ring.push_back(c_ - 1 + c_ * y);
      for (int x = c_ - 2; x >= 0; --x) ring.push_back(x + c_ * (c_ - 1));
      for (int y = c_ - 2; y >= 1; --y) ring.push_back(c_ * y);
    }
    const int stride = settings.borderRule == BorderRule::kAll ? 1 : std::max(1, settings.borderStride);
    borderMasks_.assign(stride, std::vector<CellRow>(c_, 0));
    for (size_t k = 0; k < ring.size(); ++k)
      borderMasks_[k % stride][ring[k] / c_] |= CellRow(1) << (ring[k] % c_);
    // Boundary subsets: cells with (x + y + phase) % stride == 0.
    const int bs = std::max(1, settings.boundaryStride);
    boundaryMasks_.assign(bs, std::vector<CellRow>(c_, 0));
    for (int phase = 0; phase < bs; ++phase)
      for (int y = 0; y < c_; ++y)
        for (int x = 0; x < c_; ++x)
          if ((x + y + phase) % bs == 0) boundaryMasks_[phase][y] |= CellRow(1) << x;
    queue_.reserve(8 * n_);
  }

  // The receiver the next full() or coherent() samples: its surface point and seen-side normal
  // (cells on or below its tangent plane are blocked by the receiver itself, with no ray) and
  // the shadow rays' offset origin.
  void setReceiver(const glm::vec3& p, const glm::vec3& n, const glm::vec3& origin) {
    origin_ = origin;
    above_.assign(c_, 0);
    const std::vector<glm::vec3>& pts = cells_.points();
    for (int c = 0; c < n_; ++c)
      if (!belowSurface(p, n, pts[c])) above_[c / c_] |= CellRow(1) << (c % c_);
  }

  // Every cell above the receiver's plane; returns the rays traced.
  int full() {
    const std::vector<glm::vec3>& pts = cells_.points();
    targets_.clear();
    targetCells_.clear();
    for (int y = 0; y < c_; ++y)
      forEachBit(above_[y], [&](int x) {
        targets_.push_back(pts[x + c_ * y]);
        targetCells_.push_back(x + c_ * y);
      });
    tracer_.occludedMany(origin_, targets_, occ_);
    std::fill(vis_.begin(), vis_.end(), 0);
    for (size_t i = 0; i < targetCells_.size(); ++i)
      if (!occ_[i]) vis_[targetCells_[i] / c_] |= CellRow(1) << (targetCells_[i] % c_);
    return static_cast<int>(targets_.size());
  }

  // Predicts from visibility image a (required), b (optional second neighbour) and d (the
  // pixel diagonally between them, optional); returns the rays traced. `step` rotates the
  // strided subsets from pixel to pixel.
  int coherent(int step, const CellRow* a, const CellRow* b, const CellRow* d) {
    rays_ = 0;
    queue_.clear();
    std::vector<CellRow>& candidates = occRows_;
    candidates.assign(c_, 0);
    // 1. Prediction: a; with b, where they disagree the one differing from d (the change one
    // step made is assumed to carry over), or a without d; disagreeing cells are traced.
    for (int y = 0; y < c_; ++y) {
      CellRow p = a[y];
      if (b) {
        if (d) {
          CellRow changedA = a[y] ^ d[y];
          p = (changedA & a[y]) | (~changedA & b[y]);
        }
        candidates[y] = a[y] ^ b[y];
      }
      pred_[y] = p;
    }
    vis_ = pred_;
    std::fill(traced_.begin(), traced_.end(), 0);
    // 2. Border cells by rule, boundary cells by stride.
    const std::vector<CellRow>& border = borderMasks_[step % borderMasks_.size()];
    const std::vector<CellRow>& subset = boundaryMasks_[step % boundaryMasks_.size()];
    for (int y = 0; y < c_; ++y) candidates[y] |= border[y] | (boundaryRow(pred_.data(), c_, y) & subset[y]);
    for (int y = 0; y < c_; ++y) forEachBit(candidates[y], [&](int x) { trace(x, y); });
    // 3. Propagate contradictions.
    while (!queue_.empty()) {
      int c = queue_.back();
      queue_.pop_back();
      trace(c % c_, c / c_);
    }
    return rays_;
  }

  const CellRow* visibility() const { return vis_.data(); }
  const CellRow* above() const { return above_.data(); }

 private:
  void trace(int x, int y) {
    const CellRow bit = CellRow(1) << x;
    if (traced_[y] & bit) return;
    traced_[y] |= bit;
    bool visible = false;  // below the receiver's plane: blocked by the receiver, no ray
    if (above_[y] & bit) {
      ++rays_;
      visible = !tracer_.occluded(origin_, cells_.points()[x + c_ * y]);
    }
    if (visible == ((pred_[y] & bit) != 0)) return;
    vis_[y] ^= bit;
    // All 8 neighbours: a thin occluder's shadow is a broken line of single blocked cells
    // that moves diagonally as often as not; 4-neighbour propagation loses it.
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int xx = x + dx, yy = y + dy;
        if ((dx == 0 && dy == 0) || xx < 0 || yy < 0 || xx >= c_ || yy >= c_) continue;
        if (!(traced_[yy] & (CellRow(1) << xx))) queue_.push_back(xx + c_ * yy);
      }
  }

  const ShadowTracer& tracer_;
  const LightCells& cells_;
  const int c_, n_;
  std::vector<CellRow> vis_, pred_, traced_, occRows_, above_;
  std::vector<uint8_t> occ_;
  std::vector<glm::vec3> targets_;
  std::vector<int> targetCells_;
  glm::vec3 origin_{0.0f};
  std::vector<std::vector<CellRow>> borderMasks_, boundaryMasks_;
  std::vector<int> queue_;
  int rays_ = 0;
};

}  // namespace

void queueSampleLight(const ShadowTracer& tracer, const LightCells& cells, const Receivers& receivers, float offsetScale,
                 const CoherenceSettings& settings, VisibilityResult& out, const ProgressSpan& progress) {
  receivers.validate();
  if (settings.tileSize < 1) throw InputError("coherence tile size must be at least 1");
  const int w = receivers.width, h = receivers.height;
  const scene::Light& light = cells.light();
  out.attenuation = Image(w, h, {"Y", "A"});
  out.visibleAbove = Image(w, h, {"Y", "A"});
  out.irradianceRatio = Image(w, h, {"Y", "A"});
  out.raysPerPixel = Image(w, h, {"Y"});
  std::vector<int> rays(receivers.pixelCount(), -1);  // -1: not shaded

  auto covered = [&](int x, int y) { return receivers.covered[receivers.index(x, y)] != 0; };
  // One lit pixel's outputs from its visibility image and ray count.
  auto write = [&](int x, int y, const PixelSampler& sampler, int n) {
    size_t k = receivers.index(x, y);
    LightCells::Summary s =
        cells.summarize(receivers.position[k], receivers.normal[k], sampler.above(), sampler.visibility());
    out.attenuation.at(x, y, 0) = s.attenuation;
    out.attenuation.at(x, y, 1) = 1.0f;
    out.visibleAbove.at(x, y, 0) = s.visibleAbove;
    out.visibleAbove.at(x, y, 1) = 1.0f;
    out.irradianceRatio.at(x, y, 0) = s.irradianceRatio;
    out.irradianceRatio.at(x, y, 1) = 1.0f;
    out.raysPerPixel.at(x, y, 0) = static_cast<float>(n);
    rays[k] = n;
  };
  // A covered pixel on or behind the light's plane: Y = 0, A = 1, no rays.
  auto writeDark = [&](int x, int y) {
    out.attenuation.at(x, y, 1) = 1.0f;
    out.visibleAbove.at(x, y, 1) = 1.0f;
    out.irradianceRatio.at(x, y, 1) = 1.0f;
  };
  auto setReceiver = [&](PixelSampler& sampler, size_t k) {
    sampler.setReceiver(receivers.position[k], receivers.normal[k], shadowRayOrigin(receivers, k, offsetScale));
  };

  if (!settings.enabled) {
    // Brute force: every cell, parallel over rows.
    parallelForWithProgress(h, [&](int y) {
      PixelSampler sampler(tracer, cells, settings);
      for (int x = 0; x < w; ++x) {
        if (!covered(x, y)) continue;
        size_t k = receivers.index(x, y);
        if (!inFrontOfLight(light, receivers.position[k])) { writeDark(x, y); continue; }
        setReceiver(sampler, k);
        int n = sampler.full();
        write(x, y, sampler, n);
      }
    }, progress);
  } else {
    const int t = settings.tileSize;
    const int tilesX = (w + t - 1) / t, tilesY = (h + t - 1) / t;
    const float cosMax = std::cos(settings.maxNormalAngle);
    // Is the receiver at (x, y) valid (covered, lit side) and where is it?
    auto valid = [&](int x, int y) {
      return x >= 0 && y >= 0 && x < w && y < h && covered(x, y) &&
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
      const size_t n = static_cast<size_t>(cells.cells());  // words per visibility image
      PixelSampler sampler(tracer, cells, settings);
      // Visibility images of this tile's previous and current rows, and which are computed.
      std::vector<CellRow> rowAbove(tw * n), rowHere(tw * n);
      std::vector<uint8_t> doneAbove(tw, 0), doneHere(tw, 0);
      int px = -1, py = -1;              // previous pixel in scan order, if computed
      const CellRow* prevVis = nullptr;  // its visibility image
      int step = 0;
      for (int y = y0; y < y1; ++y) {
        const bool forward = ((y - y0) % 2) == 0;
        std::fill(doneHere.begin(), doneHere.end(), 0);
        for (int i = 0; i < tw; ++i, ++step) {
          const int x = forward ? x0 + i : x1 - 1 - i;
          const int xi = x - x0;
          if (!covered(x, y)) { px = -1; continue; }
          if (!valid(x, y)) { writeDark(x, y); px = -1; continue; }
          setReceiver(sampler, receivers.index(x, y));
          // Predictors: the previous pixel in scan order (beside, or above at a row turn) and,
          // with two-neighbour prediction, the one above when that is a different pixel.
          const CellRow* a = px >= 0 && coherentStep(px, py, x, y) ? prevVis : nullptr;
          const CellRow* b = nullptr;
          const bool aboveIsPrev = px == x && py == y - 1;
          if (settings.twoNeighbourPrediction && y > y0 && !aboveIsPrev && doneAbove[xi] && coherentStep(x, y - 1, x, y))
            b = &rowAbove[xi * n];
          const CellRow* d = nullptr;
          if (a && b && doneAbove[px - x0] && coherentStep(px, y - 1, px, y) && coherentStep(px, y - 1, x, y - 1))
            d = &rowAbove[(px - x0) * n];
          if (!a) std::swap(a, b);
          int rays = a ? sampler.coherent(step, a, b, d) : sampler.full();
          write(x, y, sampler, rays);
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

}  // namespace penumbra::raytrace::testing
