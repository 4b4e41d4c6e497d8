// Coherence-based sampling over serpentine tiles, and brute force over rows.
#include "raytrace/coherence_sampler.h"

#include <atomic>
#include <limits>

#include "core/error.h"

namespace penumbra::raytrace {

namespace {

// The strided candidate subsets the coherent scan rotates through from pixel to pixel, as
// rows of cell bits: the border ring's phases and the boundary cells' phases. Built once per
// light and shared by every tile's sampler.
struct CandidateMasks {
  CandidateMasks(int c, const CoherenceSettings& settings) {
    // The border ring in walking order (bottom row, right column, top row reversed, left column
    // reversed), so that a strided subset is spread evenly around the light; one mask per phase.
    std::vector<int> ring;
    if (c == 1) {
      ring.push_back(0);
    } else {
      for (int x = 0; x < c; ++x) ring.push_back(x);
      for (int y = 1; y < c; ++y) ring.push_back(c - 1 + c * y);
      for (int x = c - 2; x >= 0; --x) ring.push_back(x + c * (c - 1));
      for (int y = c - 2; y >= 1; --y) ring.push_back(c * y);
    }
    const int stride = settings.borderRule == BorderRule::kAll ? 1 : std::max(1, settings.borderStride);
    border.assign(stride, std::vector<CellRow>(c, 0));
    for (size_t k = 0; k < ring.size(); ++k) border[k % stride][ring[k] / c] |= CellRow(1) << (ring[k] % c);
    // Boundary subsets: cells with (x + y + phase) % stride == 0.
    const int bs = std::max(1, settings.boundaryStride);
    boundary.assign(bs, std::vector<CellRow>(c, 0));
    for (int phase = 0; phase < bs; ++phase)
      for (int y = 0; y < c; ++y)
        for (int x = 0; x < c; ++x)
          if ((x + y + phase) % bs == 0) boundary[phase][y] |= CellRow(1) << x;
  }
  std::vector<std::vector<CellRow>> border, boundary;
};

// Scratch for one worker's run of pixels (a row or a tile). Visibility images are C rows of
// cell bits (cell_bits.h), so prediction, boundaries and masks are a few word operations.
class PixelSampler {
 public:
  PixelSampler(const ShadowTracer& tracer, const LightCells& cells, const CandidateMasks& masks)
      : tracer_(tracer), cells_(cells), masks_(masks), c_(cells.cells()), n_(cells.count()), vis_(c_), pred_(c_),
        traced_(c_), above_(c_), wave_(c_), seen_(c_), contradicted_(c_), occ_(n_), targets_(n_) {}

  // The receiver the next full() or coherent() samples: its surface point and seen-side normal
  // (cells on or below its tangent plane are blocked by the receiver itself, with no ray) and
  // the shadow rays' offset origin.
  void setReceiver(const glm::vec3& p, const glm::vec3& n, const glm::vec3& origin) {
    origin_ = origin;
    cells_.aboveRows(p, n, above_.data());
  }

  // Every cell above the receiver's plane; returns the rays traced.
  int full() { return traceCells(above_.data(), vis_.data()); }

  // Every cell above the receiver's plane visible, no ray: where nothing can block.
  int unblocked() {
    vis_ = above_;
    return 0;
  }

  // Predicts from visibility image a (required), b (optional second neighbour) and d (the
  // pixel diagonally between them, optional); returns the rays traced. `step` rotates the
  // strided subsets from pixel to pixel.
  int coherent(int step, const CellRow* a, const CellRow* b, const CellRow* d) {
    CellRow* wave = wave_.data();
    // 1. Prediction: a; with b, where they disagree the one differing from d (the change one
    // step made is assumed to carry over), or a without d; disagreeing cells are traced.
    for (int y = 0; y < c_; ++y) {
      CellRow p = a[y];
      wave[y] = 0;
      if (b) {
        if (d) {
          CellRow changedA = a[y] ^ d[y];
          p = (changedA & a[y]) | (~changedA & b[y]);
        }
        wave[y] = a[y] ^ b[y];
      }
      pred_[y] = p;
    }
    vis_ = pred_;
    std::fill(traced_.begin(), traced_.end(), 0);
    // 2. Candidates: the disagreeing cells, border cells by rule, boundary cells by stride.
    const std::vector<CellRow>& border = masks_.border[step % masks_.border.size()];
    const std::vector<CellRow>& subset = masks_.boundary[step % masks_.boundary.size()];
    for (int y = 0; y < c_; ++y) wave[y] |= border[y] | (boundaryRow(pred_.data(), c_, y) & subset[y]);
    // 3. Trace the candidates as one batch, then propagate contradictions in waves: the
    // untraced 8-neighbours of a wave's contradicted cells are the next wave, until one is
    // empty. A cell is traced iff it is a candidate or an 8-neighbour of a traced cell
    // contradicting the prediction, whatever the order: the one-cell-at-a-time flood fill's
    // set, in batches the tracer can take as packets (one origin, nearby directions).
    int rays = 0;
    while (anyCell(wave)) {
      for (int y = 0; y < c_; ++y) traced_[y] |= wave[y];
      rays += traceCells(wave, seen_.data());
      for (int y = 0; y < c_; ++y) {
        const CellRow contradicted = (seen_[y] ^ pred_[y]) & wave[y];
        contradicted_[y] = contradicted;
        vis_[y] ^= contradicted;
      }
      // All 8 neighbours: a thin occluder's shadow is a broken line of single blocked cells
      // that moves diagonally as often as not; 4-neighbour propagation loses it.
      for (int y = 0; y < c_; ++y) wave[y] = neighbourRow8(contradicted_.data(), c_, y) & ~traced_[y];
    }
    return rays;
  }

  const CellRow* visibility() const { return vis_.data(); }
  const CellRow* above() const { return above_.data(); }  // the cells above the receiver's plane

 private:
  bool anyCell(const CellRow* rows) const {
    CellRow any = 0;
    for (int y = 0; y < c_; ++y) any |= rows[y];
    return any != 0;
  }

  // Traces the cells set in `cells` as one batch and writes which are visible into `visible`
  // (cells on or below the receiver's plane are blocked by the receiver: no ray, not visible);
  // returns the rays traced.
  int traceCells(const CellRow* cells, CellRow* visible) {
    const glm::vec3* pts = cells_.points().data();
    size_t count = 0;
    for (int y = 0; y < c_; ++y)
      forEachBit(cells[y] & above_[y], [&](int x) { targets_[count++] = pts[x + c_ * y]; });
    tracer_.occludedMany(origin_, std::span(targets_.data(), count), occ_);
    // The results in the same order: cell by cell of the same rows.
    size_t i = 0;
    for (int y = 0; y < c_; ++y) {
      CellRow row = 0;
      forEachBit(cells[y] & above_[y], [&](int x) { row |= CellRow(occ_[i++] == 0) << x; });
      visible[y] = row;
    }
    return static_cast<int>(count);
  }

  const ShadowTracer& tracer_;
  const LightCells& cells_;
  const CandidateMasks& masks_;
  const int c_, n_;
  // Rows of cell bits: visibility, prediction, cells traced so far, the cells above the
  // receiver's plane, the current wave, what it saw and which of its cells were contradicted.
  std::vector<CellRow> vis_, pred_, traced_, above_, wave_, seen_, contradicted_;
  std::vector<uint8_t> occ_;
  std::vector<glm::vec3> targets_;  // one batch's light points
  glm::vec3 origin_{0.0f};
};

}  // namespace

void sampleLight(const ShadowTracer& tracer, const LightCells& cells, const Receivers& receivers, float offsetScale,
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
  std::atomic<int64_t> unblocked{0};  // shaded pixels answered by shaft culling

  const CandidateMasks masks(cells.cells(), settings);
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

  if (!settings.enabled) {
    // Brute force: every cell, parallel over rows.
    parallelForWithProgress(h, [&](int y) {
      if (!receivers.traced(y)) return;
      PixelSampler sampler(tracer, cells, masks);
      for (int x = 0; x < w; ++x) {
        if (!covered(x, y)) continue;
        size_t k = receivers.index(x, y);
        if (!inFrontOfLight(light, receivers.position[k])) { writeDark(x, y); continue; }
        sampler.setReceiver(receivers.position[k], receivers.normal[k], shadowRayOrigin(receivers, k, offsetScale));
        int n = sampler.full();
        write(x, y, sampler, n);
      }
    }, progress);
  } else {
    const int t = settings.tileSize;
    PENUMBRA_CHECK(receivers.traceBegin % t == 0 && (receivers.traceEnd % t == 0 || receivers.traceEnd >= h),
                   "a traced row band must start and end on the scan tiles' rows");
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
    // The box holding the far ends of the shadow rays from any origin in `origins`. A ray ends
    // at o + kSegmentEnd (q - o) for a light point q (EmbreeScene::occluded), but in float:
    // Embree's direction is q - o rounded (u |q_i - o_i| per axis, u = 2^-24) and its hit
    // distance is within a few ulps, so it can hit a triangle a float step past that end (a
    // plate at y = 2.9997 under a light at 3 m was). The box is padded by kEndSlack of the
    // origins-to-light extent on each axis: about 170 float ulps, a tenth of the 1e-4 of the
    // distance by which the rays stop short of the light (so its own quad stays outside).
    const double s = EmbreeScene::kSegmentEnd;
    constexpr double kEndSlack = 1e-5;
    auto rayEnds = [&](const BoxD& origins) {
      const glm::dvec3 lo(cells.pointsLo()), hi(cells.pointsHi());
      const glm::dvec3 reach = glm::max(glm::abs(hi - origins.lo), glm::abs(origins.hi - lo));
      return BoxD{(1.0 - s) * origins.lo + s * lo - kEndSlack * reach,
                  (1.0 - s) * origins.hi + s * hi + kEndSlack * reach};
    };
    parallelForWithProgress(tilesX * tilesY, [&](int tile) {
      const int x0 = (tile % tilesX) * t, y0 = (tile / tilesX) * t;
      if (!receivers.traced(y0)) return;  // the band holds whole tiles
      const int x1 = std::min(x0 + t, w), y1 = std::min(y0 + t, h);
      const int tw = x1 - x0;
      const size_t n = static_cast<size_t>(cells.cells());  // words per visibility image
      PixelSampler sampler(tracer, cells, masks);
      // The shadow rays' origins of the tile's valid pixels, once for the shaft and the scan.
      std::vector<glm::vec3> rayOrigins(static_cast<size_t>(tw) * (y1 - y0));
      auto originAt = [&](int x, int y) -> glm::vec3& { return rayOrigins[(y - y0) * tw + (x - x0)]; };
      BoxD originBox{glm::dvec3(std::numeric_limits<double>::infinity()),
                     glm::dvec3(-std::numeric_limits<double>::infinity())};
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x)
          if (valid(x, y)) {
            const glm::vec3 o = shadowRayOrigin(receivers, receivers.index(x, y), offsetScale);
            originAt(x, y) = o;
            originBox.lo = glm::min(originBox.lo, glm::dvec3(o));
            originBox.hi = glm::max(originBox.hi, glm::dvec3(o));
          }
      auto setReceiver = [&](int x, int y) {
        const size_t k = receivers.index(x, y);
        sampler.setReceiver(receivers.position[k], receivers.normal[k], originAt(x, y));
      };
      // 0. Shaft culling: every shadow ray of the tile lies in the shaft from its origins' box
      // to the box of the rays' ends. Where nothing can block inside it, each receiver sees
      // every cell above its plane, exactly as tracing them all would find.
      if (settings.shaftCulling && originBox.lo.x <= originBox.hi.x &&
          !tracer.mayBlock(Shaft(originBox, rayEnds(originBox)))) {
        int64_t answered = 0;
        for (int y = y0; y < y1; ++y)
          for (int x = x0; x < x1; ++x) {
            if (!covered(x, y)) continue;
            if (!valid(x, y)) { writeDark(x, y); continue; }
            setReceiver(x, y);
            const int none = sampler.unblocked();
            write(x, y, sampler, none);
            ++answered;
          }
        unblocked += answered;
        return;
      }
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
          setReceiver(x, y);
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
  st.unblockedPixels = unblocked.load();
  for (int n : rays) {
    if (n < 0) continue;
    st.raysTotal += static_cast<uint64_t>(n);
    ++st.shadedPixels;
    st.raysPerPixelMax = std::max(st.raysPerPixelMax, n);
  }
  st.raysPerPixelMean = st.shadedPixels > 0 ? static_cast<double>(st.raysTotal) / st.shadedPixels : 0.0;
}

}  // namespace penumbra::raytrace
