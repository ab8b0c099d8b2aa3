#pragma once
/// \file
/// What the paper's experiment runs (§2.5): the lift and tracker presets, the detector confidence
/// thresholds and the n_init values, crossed into tracker configurations.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/perception/lift.hpp"
#include "agrimot/track/tracker_config.hpp"

namespace agrimot {

/// A named pair of settings for the camera step and the world model.
struct ExperimentPreset {
  std::string name;
  LiftConfig lift;
  TrackerConfig tracker;

  /// The paper as published: LiftConfig::paper() and TrackerConfig::paper().
  static ExperimentPreset paper() { return {"paper", LiftConfig::paper(), TrackerConfig::paper()}; }
  /// What we recommend: LiftConfig::recommended() and TrackerConfig::recommended().
  static ExperimentPreset recommended() {
    return {"recommended", LiftConfig::recommended(), TrackerConfig::recommended()};
  }
};

/// One tracker run over a sequence: a preset (index into ExperimentConfig::presets), the least
/// detector score handed to it and its n_init (overriding the preset's).
struct TrackerRun {
  std::size_t preset = 0;
  double confidence = 0.5;
  int n_init = 0;
};

/// Everything that determines an experiment besides its data.
struct ExperimentConfig {
  std::vector<ExperimentPreset> presets{ExperimentPreset::paper(), ExperimentPreset::recommended()};
  /// Detector confidence thresholds (paper: 0.5 and 0.7); a detection with score >= c is kept.
  std::vector<double> confidences{0.5, 0.7};
  /// Tentative frames before confirmation (paper: 0 and 1).
  std::vector<int> n_inits{0, 1};
  /// IoU at which a 2D detection matches a ground-truth box (Table 1, Figure 7).
  double detection_iou = 0.5;
  /// A confirmed track and a ground-truth fruit farther apart than this (metres) are not a pair
  /// of the localisation error: 5 cm, a fruit's diameter, beyond which the track is another
  /// fruit's or none.
  double localisation_gate = 0.05;
  /// Edge (metres) of the voxels of the merged cloud; 0 keeps no merged cloud.
  double voxel_size = 0;

  /// Every tracker run, preset-major, then confidence, then n_init: the order of every report.
  std::vector<TrackerRun> runs() const {
    std::vector<TrackerRun> out;
    for (std::size_t p = 0; p < presets.size(); ++p) {
      for (const double c : confidences) {
        for (const int n : n_inits) out.push_back({p, c, n});
      }
    }
    return out;
  }

  /// The lowest confidence: the detections lifted once per preset, the others a subset of them.
  double lowest_confidence() const {
    double c = confidences.front();
    for (const double v : confidences) c = std::min(c, v);
    return c;
  }

  /// Throws InvalidArgument for an empty or out-of-range setting.
  void check() const {
    if (presets.empty() || confidences.empty() || n_inits.empty()) {
      throw InvalidArgument("ExperimentConfig: presets, confidences and n_inits must not be empty");
    }
    for (const ExperimentPreset& p : presets) p.lift.check();
    for (const double c : confidences) {
      if (!(c >= 0 && c <= 1)) throw InvalidArgument("ExperimentConfig: confidence not in [0, 1]");
    }
    for (const int n : n_inits) {
      if (n < 0) throw InvalidArgument("ExperimentConfig: n_init must be >= 0");
    }
    if (!(detection_iou > 0 && detection_iou <= 1)) {
      throw InvalidArgument("ExperimentConfig: detection_iou not in (0, 1]");
    }
    if (!(std::isfinite(localisation_gate) && localisation_gate > 0)) {
      throw InvalidArgument("ExperimentConfig: localisation_gate must be finite and > 0");
    }
    if (!(std::isfinite(voxel_size) && voxel_size >= 0)) {
      throw InvalidArgument("ExperimentConfig: voxel_size must be finite and >= 0");
    }
  }
};

}  // namespace agrimot
