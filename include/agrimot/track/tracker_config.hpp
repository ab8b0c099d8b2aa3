#pragma once
/// \file
/// Every choice the tracker makes, with the paper's values and the ones we recommend.

#include <cstddef>
#include <optional>

#include "agrimot/core/chi2.hpp"
#include "agrimot/track/cost_model.hpp"
#include "agrimot/track/gate_policy.hpp"

namespace agrimot {

/// Configuration of Tracker. Start from paper() or recommended() and change single fields.
struct TrackerConfig {
  /// Which covariance the association cost uses.
  CostModel cost = CostModel::paper;
  /// How the gate enters the assignment.
  GatePolicy gate_policy = GatePolicy::forbid;
  /// Largest squared Mahalanobis cost of an allowed pair.
  double gate = chi2_quantile(0.95, 3);
  /// Consecutive associations after birth before a track is confirmed; 0 confirms at birth.
  int n_init = 1;
  /// Consecutive misses after which a confirmed track is deleted; empty keeps it for ever.
  std::optional<int> max_misses;
  /// Process noise of the motion model: for ConstantPosition the variance q (m²) added per step,
  /// for ConstantVelocity the white-acceleration spectral density (m²/s³).
  double process_noise = 1e-3;
  /// Least variance (m²) of a track's position along any axis; 0 disables the floor.
  double covariance_floor = 0;
  /// Gate of a second assignment between the tracks and detections the first one left unmatched.
  /// It recovers true associations that the first gate rejects (one in twenty at 0.95) instead of
  /// starting duplicate tracks from them, while confident pairs are settled first. 0 disables it.
  double recovery_gate = 0;
  /// Whether each frame looks only at the tracks that can pass the gate with a detection, found
  /// through a spatial index of the world model, instead of costing every track against every
  /// detection. Both give the same world model to the last bit; the index makes a frame cost the
  /// same whatever the number of tracks far from the camera. It serves motion models whose
  /// prediction can be deferred (ConstantPosition); with others every track is costed.
  bool spatial_index = true;
  /// Edge (m) of the spatial index's finest cells, coarser levels doubling it: a matter of speed
  /// only, best near the reach of a typical gate (a few centimetres for fruit).
  double index_cell = 0.05;
  /// Default of max_pairs_per_frame: 2^20 pairs, far above a normal frame (the paper's scenes
  /// have about a hundred tracks, the 10,000-fruit row benchmark a few pairs per detection) and
  /// about 80 MB of pairs and scratch (16 bytes a pair in double) at the limit.
  static constexpr std::size_t default_max_pairs_per_frame = std::size_t{1} << 20;
  /// Most gated (track, detection) pairs, counted in pairs, that one frame keeps; >= 1. A frame
  /// with more (thousands of detections in the gates of thousands of tracks) is degraded instead
  /// of taking memory and time in the product of the two: each track keeps only its k cheapest
  /// pairs, k = max(1, floor(max_pairs_per_frame / tracks with a pair)), each detection keeps
  /// only its k cheapest of those, and k is halved until no connected component of the pairs
  /// needs a dense matrix of more than max_pairs_per_frame cells (docs/tracking.md, "Limits").
  /// Frames within the limit are not changed by it, to the last bit.
  std::size_t max_pairs_per_frame = default_max_pairs_per_frame;

  /// Exactly the paper (§2.4): eq. (2) cost, χ²(0.95, 3 DoF) gate applied before the Hungarian
  /// solve, tentative tracks dropped on their first miss, confirmed tracks never removed; the
  /// process noise the authors' public tracker uses (1e-3 m² per step). n_init = 1.
  static TrackerConfig paper() { return TrackerConfig{}; }

  /// What we recommend (docs/tracking.md): innovation cost, a χ²(0.99) gate with a χ²(0.9999)
  /// recovery pass, a (1 mm)² covariance floor and process noise of (0.3 mm)² per step.
  static TrackerConfig recommended() {
    TrackerConfig config;
    config.cost = CostModel::innovation;
    config.gate = chi2_quantile(0.99, 3);
    config.recovery_gate = chi2_quantile(0.9999, 3);
    config.process_noise = 1e-7;
    config.covariance_floor = 1e-6;
    return config;
  }
};

}  // namespace agrimot
