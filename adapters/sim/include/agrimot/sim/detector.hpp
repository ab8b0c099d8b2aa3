#pragma once
/// \file
/// Synthetic instance-segmentation detectors over a rendered view. The oracle finds exactly the
/// visible tomatoes of the plant of interest; the calibrated detector behaves like the paper's
/// Mask R-CNN (Table 1, Figure 7): it finds tomatoes of every plant, misses more of them when they
/// are occluded, small or high up, draws masks that bleed over their edges, and fires now and then
/// on leaves and on the background.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "agrimot/core/box.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/perception/detection2d.hpp"
#include "agrimot/perception/mask.hpp"
#include "agrimot/perception/point_cloud.hpp"
#include "agrimot/sim/detail/random.hpp"
#include "agrimot/sim/renderer.hpp"
#include "agrimot/sim/scene.hpp"
#include "agrimot/sim/visibility.hpp"

namespace agrimot {
namespace sim {

/// Which detector a simulation runs.
enum class DetectorMode {
  calibrated,  ///< Mask R-CNN-like errors, calibrated on the paper's Table 1 and Table 2
  oracle,      ///< the ground truth itself: exact masks and boxes, score 1
};

/// The calibrated detector's behaviour. `level` ∈ [0, 1] is the height on the path (0 the first
/// level, 1 the last); a tomato's visible fraction is its visible pixels over its unoccluded
/// silhouette. The defaults are calibrated (docs/simulation.md).
struct DetectorConfig {
  /// Tomatoes with fewer visible pixels are never detected.
  int min_pixels = 20;
  /// Probability of a detection: detect_max − detect_occlusion · (1 − visible fraction) −
  /// detect_height · level, scaled down linearly below small_pixels visible pixels ...
  double detect_max = 0.94;
  double detect_occlusion = 0.4;
  double detect_height = 0.15;
  int small_pixels = 150;
  /// ... and by 1 / (1 + (distance / detect_range)^range_falloff), distance from the camera to
  /// the tomato's centre: the detector was trained on close views and misses far tomatoes.
  double detect_range = 0.5;
  double range_falloff = 6;
  /// Score of a detected tomato: score_max − score_occlusion · (1 − visible fraction) −
  /// score_height · level − score_bleed (when its mask bleeds, below) + N(0, score_sigma²), at
  /// most 0.999: the network is less sure of a tomato whose outline it gets wrong.
  double score_max = 0.995;
  double score_occlusion = 0.25;
  double score_height = 0.1;
  double score_bleed = 0.05;
  double score_sigma = 0.07;
  /// Detections scoring below this are not reported (as Mask R-CNN's own lowest threshold).
  double score_floor = 0.3;
  /// A mask bleeds over the visible edge with probability bleed_bottom at the first level to
  /// bleed_top at the last: it grows by 1 … dilate_max pixels onto what lies around the tomato,
  /// each grown pixel kept with probability edge_keep.
  double bleed_bottom = 0.41;
  double bleed_top = 0.48;
  int dilate_max = 2;
  double edge_keep = 0.5;
  /// False positives (expected numbers) on leaves, per frame, and on parts of the image without
  /// depth, per detected tomato (a busier view draws more), each from its _bottom value at the
  /// first level to its _top value at the last: discs of radius [false_radius_min,
  /// false_radius_max] pixels scored evenly over [false_score_min, false_score_max]. Counts and
  /// scores are spread evenly over the frames of a height step (see FrameStratum).
  double false_on_leaves_bottom = 0.25;
  double false_on_leaves_top = 0.5;
  double false_on_background_bottom = 0.04;
  double false_on_background_top = 0.07;
  double false_radius_min = 6;
  double false_radius_max = 25;
  double false_score_min = 0.3;
  double false_score_max = 0.95;

  void check() const {
    const bool ok = min_pixels >= 1 && small_pixels >= 1 && detect_range > 0 &&
                    range_falloff >= 0 && score_sigma >= 0 && dilate_max >= 1 &&
                    bleed_bottom >= 0 && bleed_bottom <= 1 && bleed_top >= 0 && bleed_top <= 1 &&
                    edge_keep >= 0 && edge_keep <= 1 && false_on_leaves_bottom >= 0 &&
                    false_on_leaves_top >= 0 && false_on_background_bottom >= 0 &&
                    false_on_background_top >= 0 && false_radius_min > 0 &&
                    false_radius_min <= false_radius_max && false_score_min <= false_score_max;
    if (!ok) throw InvalidArgument("DetectorConfig: a probability, size or range is invalid");
  }
};

/// Where a frame lies within its height step. The calibrated detector spreads its false positives
/// over the viewpoints of a step and over the plants by a stratified schedule, so that each step
/// gets close to the expected number, with evenly spread scores: the paper's per-step rates
/// (Table 2) then hold step by step instead of only on average.
struct FrameStratum {
  std::uint64_t step_seed = 0;  ///< the same for every frame of one height step, on every plant
  /// This frame's place among the frames of its step on all plants: plant · viewpoints per step +
  /// viewpoint.
  int slot = 0;
};

namespace detail {

/// The golden ratio's fractional part: i · golden_fraction mod 1 spreads any run of i evenly over
/// [0, 1).
constexpr double golden_fraction = 0.6180339887498949;

/// x mod 1.
inline double fraction(double x) { return x - std::floor(x); }

/// The tight box of a mask's true pixels (x = first column, y = first row, w, h).
inline Boxd mask_box(const Mask& m) {
  const Box<int>& r = m.region();
  int col0 = r.x + r.w;
  int col1 = -1;
  int row0 = r.y + r.h;
  int row1 = -1;
  for (int row = r.y; row < r.y + r.h; ++row) {
    for (int col = r.x; col < r.x + r.w; ++col) {
      if (!m(row, col)) continue;
      col0 = std::min(col0, col);
      col1 = std::max(col1, col);
      row0 = std::min(row0, row);
      row1 = std::max(row1, row);
    }
  }
  if (col1 < 0) return Boxd{};
  return to_boxd(Box<int>{col0, row0, col1 - col0 + 1, row1 - row0 + 1});
}

/// The visible mask grown by `grow` pixels (a disc), each grown pixel kept with probability
/// `keep`, cropped to the frame.
inline Mask bleeding_mask(const RenderedView& view, const VisibleFruit& v, int grow, double keep,
                          Random& rng) {
  const int col0 = std::max(0, v.box.x - grow);
  const int row0 = std::max(0, v.box.y - grow);
  const int col1 = std::min(view.width, v.box.x + v.box.w + grow);
  const int row1 = std::min(view.height, v.box.y + v.box.h + grow);
  const Box<int> region{col0, row0, col1 - col0, row1 - row0};
  const auto label = static_cast<std::int32_t>(v.fruit);
  const auto own = [&](int row, int col) {
    return row >= 0 && row < view.height && col >= 0 && col < view.width &&
           view.label[view.index(row, col)] == label;
  };
  Mask mask(view.height, view.width, region);
  for (int row = row0; row < row1; ++row) {
    for (int col = col0; col < col1; ++col) {
      if (own(row, col)) {
        mask.set(row, col, true);
        continue;
      }
      bool near = false;
      for (int dr = -grow; dr <= grow && !near; ++dr) {
        for (int dc = -grow; dc <= grow && !near; ++dc) {
          near = dr * dr + dc * dc <= grow * grow && own(row + dr, col + dc);
        }
      }
      if (near && rng.bernoulli(keep)) mask.set(row, col, true);
    }
  }
  return mask;
}

/// A false positive around (row, col): the pixels of a disc where `where` holds; an empty
/// detection when fewer than min_pixels of them do.
template <class Where>
Detection2d false_detection(const RenderedView& view, int row, int col, double score,
                            const DetectorConfig& c, Random& rng, const Where& where) {
  const double r = rng.uniform(c.false_radius_min, c.false_radius_max);
  const int ir = static_cast<int>(std::ceil(r));
  const int col0 = std::max(0, col - ir);
  const int row0 = std::max(0, row - ir);
  const int col1 = std::min(view.width, col + ir + 1);
  const int row1 = std::min(view.height, row + ir + 1);
  Mask mask(view.height, view.width, Box<int>{col0, row0, col1 - col0, row1 - row0});
  for (int rr = row0; rr < row1; ++rr) {
    for (int cc = col0; cc < col1; ++cc) {
      const bool in_disc = (rr - row) * (rr - row) + (cc - col) * (cc - col) <= r * r;
      if (in_disc && where(rr, cc)) mask.set(rr, cc, true);
    }
  }
  Detection2d d;
  d.score = score;
  if (static_cast<int>(mask.count()) < c.min_pixels) return d;
  d.box = mask_box(mask);
  d.mask = std::move(mask);
  return d;
}

/// About `expected` false positives in `stratum`'s frame on pixels where `where` holds. With
/// u = (φ + slot·γ) mod 1 (φ drawn once per step, from `kind`; γ is golden_fraction), there are
/// ⌊expected + u⌋ of them and the j-th scores at (expected + u − 1 − j) / expected of the score
/// range. u is spread evenly over a step's frames, and so, at every threshold, is the number of
/// false positives scoring above it. Each is centred on such a pixel and covers at least min_pixels
/// such pixels and no others (up to 50 random tries).
template <class Where>
void add_false_detections(const RenderedView& view, double expected, const FrameStratum& stratum,
                          std::uint64_t kind, const DetectorConfig& c, Random& rng,
                          const Where& where, std::vector<Detection2d>& out) {
  Random step_rng(derive_seed({stratum.step_seed, kind}));
  const double u = fraction(step_rng.uniform() + stratum.slot * golden_fraction);
  const auto n = static_cast<int>(std::floor(expected + u));
  for (int j = 0; j < n; ++j) {
    const double place = (expected + u - 1 - j) / expected;
    const double score = c.false_score_min + (c.false_score_max - c.false_score_min) * place;
    for (int attempt = 0; attempt < 50; ++attempt) {
      const int row = rng.uniform_int(0, view.height - 1);
      const int col = rng.uniform_int(0, view.width - 1);
      if (!where(row, col)) continue;
      Detection2d d = false_detection(view, row, col, score, c, rng, where);
      if (d.mask.frame_width() == 0) continue;
      out.push_back(std::move(d));
      break;
    }
  }
}

}  // namespace detail

/// The oracle: every tomato of the plant of interest (fruit index < interest_fruits) with at least
/// min_pixels visible pixels, its exact visible mask and tight box, score 1.
inline std::vector<Detection2d> detect_oracle(const RenderedView& view,
                                              const std::vector<VisibleFruit>& visible,
                                              std::size_t interest_fruits, int min_pixels) {
  std::vector<Detection2d> out;
  for (const VisibleFruit& v : visible) {
    if (v.fruit >= interest_fruits || v.pixels < min_pixels) continue;
    Detection2d d;
    d.box = to_boxd(v.box);
    d.mask = visible_mask(view, v);
    d.score = 1;
    out.push_back(std::move(d));
  }
  return out;
}

/// The calibrated detector on one view of `scene` from `camera` (its centre, robot frame) at path
/// `level` ∈ [0, 1], frame `stratum` of its height step; `cloud` tells where the image has no
/// depth (for false positives on the background). Which masks bleed follows a golden-ratio
/// sequence over the frame's tomatoes from a random start, so that a frame's share of bled masks
/// is close to its expectation.
inline std::vector<Detection2d> detect_calibrated(const Scene& scene, const RenderedView& view,
                                                  const std::vector<VisibleFruit>& visible,
                                                  const PointCloud<float>& cloud,
                                                  const Eigen::Vector3d& camera, double level,
                                                  const FrameStratum& stratum,
                                                  const DetectorConfig& c, detail::Random& rng) {
  c.check();
  const auto at_level = [level](double bottom, double top) {
    return bottom + level * (top - bottom);
  };
  std::vector<Detection2d> out;
  double bleed_draw = rng.uniform();
  for (const VisibleFruit& v : visible) {
    if (v.pixels < c.min_pixels) continue;
    const int silhouette = std::max(view.silhouette[v.fruit], v.pixels);
    const double hidden = 1.0 - static_cast<double>(v.pixels) / silhouette;
    const double small = std::min(1.0, static_cast<double>(v.pixels) / c.small_pixels);
    const double distance = (scene.fruits[v.fruit].center - camera).norm();
    const double far = 1 / (1 + std::pow(distance / c.detect_range, c.range_falloff));
    const double p =
        (c.detect_max - c.detect_occlusion * hidden - c.detect_height * level) * small * far;
    bleed_draw = detail::fraction(bleed_draw + detail::golden_fraction);
    const bool bleeds = bleed_draw < at_level(c.bleed_bottom, c.bleed_top);
    const double score =
        std::min(0.999, c.score_max - c.score_occlusion * hidden - c.score_height * level -
                            (bleeds ? c.score_bleed : 0.0) + c.score_sigma * rng.normal());
    const int grow = bleeds ? rng.uniform_int(1, c.dilate_max) : 0;
    if (!rng.bernoulli(p) || score < c.score_floor) continue;
    Detection2d d;
    d.mask = detail::bleeding_mask(view, v, grow, c.edge_keep, rng);
    d.box = detail::mask_box(d.mask);
    d.score = score;
    out.push_back(std::move(d));
  }
  const double leaves = at_level(c.false_on_leaves_bottom, c.false_on_leaves_top);
  const double background = static_cast<double>(out.size()) *
                            at_level(c.false_on_background_bottom, c.false_on_background_top);
  detail::add_false_detections(
      view, leaves, stratum, 1, c, rng,
      [&](int row, int col) { return view.label[view.index(row, col)] == label_of(Surface::leaf); },
      out);
  detail::add_false_detections(
      view, background, stratum, 2, c, rng,
      [&](int row, int col) { return !cloud.valid(row, col); }, out);
  return out;
}

}  // namespace sim
}  // namespace agrimot
