#pragma once
/// \file
/// A simulated recording: one plant of a synthetic greenhouse seen along the paper's camera path,
/// as a SequenceSource whose frames (cloud, detections, ground truth) are rendered on demand.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/dataset/frame_record.hpp"
#include "agrimot/dataset/pinhole_camera.hpp"
#include "agrimot/dataset/sequence.hpp"
#include "agrimot/dataset/sequence_source.hpp"
#include "agrimot/sim/camera_path.hpp"
#include "agrimot/sim/depth_noise.hpp"
#include "agrimot/sim/detail/random.hpp"
#include "agrimot/sim/detector.hpp"
#include "agrimot/sim/greenhouse.hpp"
#include "agrimot/sim/renderer.hpp"
#include "agrimot/sim/visibility.hpp"

namespace agrimot {
namespace sim {

/// What to simulate. The defaults are the paper's set-up: 10 heights × 10 viewpoints of one plant,
/// the L515 colour camera at 960 × 540, the calibrated detector.
struct SimulationConfig {
  std::uint64_t seed = 1;  ///< the greenhouse seed: the same seed gives the same rows
  int plant = 0;           ///< the plant of interest: 0 … greenhouse.plants − 1
  int heights = 10;        ///< levels of the path (the first `heights` of the paper's 10)
  int viewpoints = 10;     ///< viewpoints per level
  DetectorMode detector = DetectorMode::calibrated;
  PinholeCamera camera = PinholeCamera::l515_colour_960x540();
  /// A tomato of the plant of interest is in a frame's ground truth when at least this many of
  /// its pixels are visible; the oracle detects exactly these.
  int min_visible_pixels = 30;
  /// Returns farther than this from the camera (metres) are missing, as the L515's in a greenhouse.
  double max_range = 3.0;
  GreenhouseConfig greenhouse;
  /// Camera faults and detector errors; both are off in oracle mode.
  SensorNoiseConfig sensor;
  DetectorConfig detector_model;

  void check() const {
    camera.check();
    if (heights < 1 || heights > 10 || viewpoints < 2) {
      throw InvalidArgument("SimulationConfig: need 1 <= heights <= 10 and viewpoints >= 2, got " +
                            std::to_string(heights) + " and " + std::to_string(viewpoints));
    }
    if (min_visible_pixels < 1 || !(max_range > 0) || !std::isfinite(max_range)) {
      throw InvalidArgument(
          "SimulationConfig: need min_visible_pixels >= 1 and 0 < max_range < inf");
    }
    greenhouse.check();
    if (plant < 0 || plant >= greenhouse.plants) {
      throw InvalidArgument("SimulationConfig: plant " + std::to_string(plant) + " is not in 0 … " +
                            std::to_string(greenhouse.plants - 1));
    }
    sensor.check();
    detector_model.check();
  }
};

/// One plant of interest, its greenhouse and its recording. frame(k) depends only on the config
/// and k (its randomness is seeded from seed, plant and k), and is safe to call concurrently.
class SimulatedSequence : public SequenceSource {
 public:
  /// Throws InvalidArgument on an invalid config.
  explicit SimulatedSequence(const SimulationConfig& config)
      : config_(checked(config)),
        greenhouse_(make_greenhouse(config.seed, config.plant, config.greenhouse)),
        fruits_(greenhouse_.scene.fruits.begin(),
                greenhouse_.scene.fruits.begin() +
                    static_cast<std::ptrdiff_t>(greenhouse_.interest_fruits)) {
    CameraPathConfig path;
    path.stem = {0.0, config.greenhouse.row_y};
    path.heights = config.heights;
    path.viewpoints = config.viewpoints;
    char name[32];
    std::snprintf(name, sizeof name, "plant_%02d", config.plant + 1);
    sequence_ = Sequence{name, config.camera, camera_path(path)};
  }

  const Sequence& sequence() const override { return sequence_; }

  /// Cloud (camera frame), detections and ground truth of frame k; throws InvalidArgument for k
  /// outside [0, sequence().frames.size()).
  FrameRecord frame(std::size_t k) const override {
    if (k >= sequence_.frames.size()) {
      throw InvalidArgument("SimulatedSequence::frame: frame " + std::to_string(k) +
                            " of a sequence of " + std::to_string(sequence_.frames.size()));
    }
    const SequenceFrame& f = sequence_.frames[k];
    const RenderedView view = render(greenhouse_.scene, config_.camera, f.T_rob_cam);
    const std::vector<VisibleFruit> visible = visible_fruits(view);
    FrameRecord record;
    for (const VisibleFruit& v : visible) {
      if (v.fruit >= greenhouse_.interest_fruits || v.pixels < config_.min_visible_pixels) continue;
      const Fruit& fruit = greenhouse_.scene.fruits[v.fruit];
      record.truth.push_back(TruthObject{fruit.id, to_boxd(v.box), fruit.center, fruit.radius});
    }
    if (config_.detector == DetectorMode::oracle) {
      record.cloud = exact_cloud(view, config_.camera, config_.max_range);
      record.detections =
          detect_oracle(view, visible, greenhouse_.interest_fruits, config_.min_visible_pixels);
      return record;
    }
    const double level = (f.height_step - 1) / 9.0;
    detail::Random sensor_rng(stream(k, 1));
    record.cloud =
        noisy_cloud(view, config_.camera, config_.max_range, config_.sensor, level, sensor_rng);
    detail::Random detector_rng(stream(k, 2));
    const FrameStratum stratum{
        detail::derive_seed({config_.seed, static_cast<std::uint64_t>(f.height_step), 3}),
        config_.plant * config_.viewpoints +
            static_cast<int>(k % static_cast<std::size_t>(config_.viewpoints))};
    record.detections =
        detect_calibrated(greenhouse_.scene, view, visible, record.cloud, f.T_rob_cam.translation(),
                          level, stratum, config_.detector_model, detector_rng);
    return record;
  }

  /// Every tomato of the plant of interest; their ids are the TruthObject ids of frame(k).truth.
  const std::vector<Fruit>& fruits() const { return fruits_; }

  /// The whole greenhouse (for inspection and rendering of other views).
  const Greenhouse& greenhouse() const { return greenhouse_; }

 private:
  static const SimulationConfig& checked(const SimulationConfig& c) {
    c.check();
    return c;
  }

  std::uint64_t stream(std::size_t k, std::uint64_t which) const {
    return detail::derive_seed({config_.seed, static_cast<std::uint64_t>(config_.plant),
                                static_cast<std::uint64_t>(k), which});
  }

  SimulationConfig config_;
  Greenhouse greenhouse_;
  std::vector<Fruit> fruits_;
  Sequence sequence_;
};

}  // namespace sim
}  // namespace agrimot
