#pragma once
// Synthetic scenes for the tracker benchmarks (docs/performance.md describes them):
// - one plant of 40 fruit seen by a camera that sweeps around it (the paper's scale), and
// - a greenhouse row, 0.4 m deep, of plants every 25 cm with trusses of fruit a few cm apart,
//   driven past by a camera that sees a window of the row.

#include <agrimot/track/detection.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace agrimot::bench {

/// Fruit of one plant at x0 (the stem at depth y0): 5 trusses 20 cm apart from 0.4 m up, each
/// with `per_truss` fruit within 7 cm of the truss centre and at least 4.5 cm apart (fruit of
/// about 5 cm diameter).
inline void add_plant(std::mt19937_64& rng, double x0, double y0, int per_truss,
                      std::vector<Eigen::Vector3d>& fruit) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int t = 0; t < 5; ++t) {
    const Eigen::Vector3d centre(x0 + 0.06 * (unit(rng) - 0.5), y0 + 0.06 * (unit(rng) - 0.5),
                                 0.4 + 0.2 * t + 0.06 * (unit(rng) - 0.5));
    const std::size_t first = fruit.size();
    for (int tries = 0; static_cast<int>(fruit.size() - first) < per_truss && tries < 500;
         ++tries) {
      const Eigen::Vector3d offset =
          0.07 * Eigen::Vector3d(2 * unit(rng) - 1, 2 * unit(rng) - 1, 2 * unit(rng) - 1);
      if (offset.norm() > 0.07) continue;
      const Eigen::Vector3d p = centre + offset;
      bool apart = true;
      for (std::size_t k = first; k < fruit.size(); ++k)
        apart = apart && (fruit[k] - p).norm() >= 0.045;
      if (apart) fruit.push_back(p);
    }
  }
}

/// A detection of the fruit at p: a sphere fit with an isotropic sigma of 3 to 7 mm.
inline Detection3d detect(std::mt19937_64& rng, const Eigen::Vector3d& p) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double sigma = 0.003 + 0.004 * unit(rng);
  Detection3d d;
  d.position.mean = p + sigma * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  d.position.cov = sigma * sigma * Eigen::Matrix3d::Identity();
  d.box = {100 * unit(rng), 100 * unit(rng), 40, 40};
  d.score = 0.5 + 0.5 * unit(rng);
  return d;
}

/// One plant of 45 fruit; the camera circles it, 2° per frame, and sees the fruit within ±62° of
/// its azimuth (90 % of them; about 15 per frame) plus one false positive.
inline std::vector<std::vector<Detection3d>> plant_frames(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector3d> fruit;
  add_plant(rng, 0.0, 0.0, 9, fruit);
  std::vector<std::vector<Detection3d>> frames;
  const double pi = std::acos(-1.0);
  for (int f = 0; f < 180; ++f) {
    const double camera = f * 2 * pi / 180;
    std::vector<Detection3d> detections;
    for (const auto& p : fruit) {
      const double off = std::remainder(std::atan2(p.y(), p.x()) - camera, 2 * pi);
      if (std::abs(off) < 62 * pi / 180 && unit(rng) < 0.9) detections.push_back(detect(rng, p));
    }
    detections.push_back(
        detect(rng, {0.2 * (unit(rng) - 0.5), 0.2 * (unit(rng) - 0.5), 0.3 + 1.0 * unit(rng)}));
    frames.push_back(detections);
  }
  return frames;
}

/// A row of plants every 25 cm along x at depths 5 to 35 cm, 8 to 9 fruit per truss: about 170
/// fruit per metre.
class Row {
 public:
  static constexpr double plant_spacing = 0.25;

  Row(double length, std::uint64_t seed) : rng_(seed) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double x = 0; x < length; x += plant_spacing) {
      add_plant(rng_, x, 0.05 + 0.3 * unit(rng_), unit(rng_) < 0.5 ? 8 : 9, fruit_);
    }
    std::sort(fruit_.begin(), fruit_.end(),
              [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) { return a.x() < b.x(); });
  }

  std::size_t fruit() const { return fruit_.size(); }

  /// Fruit per metre of row.
  double density() const {
    return static_cast<double>(fruit_.size()) / (fruit_.back().x() - fruit_.front().x());
  }

  /// What a camera at x whose view spans `window` metres of row detects: each fruit in view with
  /// probability 0.9, plus false positives (2 % of the detections) anywhere in the view.
  std::vector<Detection3d> frame(double x, double window) {
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::vector<Detection3d> detections;
    const auto first =
        std::lower_bound(fruit_.begin(), fruit_.end(), x - window / 2,
                         [](const Eigen::Vector3d& p, double v) { return p.x() < v; });
    for (auto it = first; it != fruit_.end() && it->x() <= x + window / 2; ++it) {
      if (unit(rng_) < 0.9) detections.push_back(detect(rng_, *it));
    }
    const auto false_positives = std::lround(0.02 * static_cast<double>(detections.size()));
    for (long k = 0; k < false_positives; ++k) {
      detections.push_back(detect(
          rng_, {x + window * (unit(rng_) - 0.5), 0.4 * unit(rng_), 0.3 + 1.1 * unit(rng_)}));
    }
    std::shuffle(detections.begin(), detections.end(), rng_);
    return detections;
  }

 private:
  std::mt19937_64 rng_;
  std::vector<Eigen::Vector3d> fruit_;  ///< sorted by x
};

}  // namespace agrimot::bench
