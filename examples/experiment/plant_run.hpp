#pragma once
/// \file
/// The paper's pipeline (§2.3–2.5) over one plant's sequence: Algorithm 1 once per preset, then
/// one world model per tracker run, with everything the evaluation needs recorded frame by frame.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "agrimot/core/box.hpp"
#include "agrimot/core/error.hpp"
#include "agrimot/dataset/sequence_source.hpp"
#include "agrimot/eval/camera_counts.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/eval/frame_boxes.hpp"
#include "agrimot/eval/height_steps.hpp"
#include "agrimot/eval/mot_sequence.hpp"
#include "agrimot/perception/lift.hpp"
#include "agrimot/perception/roi.hpp"
#include "agrimot/track/tracker.hpp"
#include "experiment_config.hpp"
#include "fruit_matching.hpp"
#include "voxel_cloud.hpp"

namespace agrimot {

/// One row of a tracker's MOTChallenge output: a confirmed track associated on `frame`, with the
/// box and score of the detection it was associated with (§2.5).
struct TrackerBox {
  std::size_t frame = 1;  ///< 1-based position of the frame in the sequence
  TrackId id = 0;
  Boxd box;
  double score = 0;
};

/// A value known after the last frame of a height step.
struct StepValue {
  int step = 0;
  double value = std::numeric_limits<double>::quiet_NaN();
};

/// A ground-truth fruit as first seen in the sequence (robot frame, metres).
struct SeenFruit {
  int id = 0;
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  double radius = 0;
};

/// One tracker run on one plant.
struct RunResult {
  TrackerRun run;
  /// What the height-step report needs, frame by frame.
  PlantFrames frames;
  /// The MOTChallenge output, frame after frame.
  std::vector<TrackerBox> mot;
  /// Per frame: the camera step's counts for this run's preset and confidence.
  std::vector<LiftCounts> lift;
  /// Per frame: the 3D detections handed to the tracker.
  std::vector<std::size_t> tracker_input;
  /// The world model after the last frame, tentative tracks included.
  std::vector<Tracker3d::TrackType> world_model;
  /// Per world_model track: the mean fitted radius of its detections; 0 when none had a fit.
  std::vector<double> mean_radius;
  /// After each height step: the mean distance (metres) of the confirmed tracks to the fruit seen
  /// so far that match_fruits pairs them with; NaN when it pairs none.
  std::vector<StepValue> localisation_error;
  /// At the end: world_model's confirmed tracks (in world_model order) against `fruits`.
  FruitMatching final_matching;
  std::vector<std::size_t> confirmed;  ///< positions in world_model of its confirmed tracks
};

/// Everything one plant's sequence gave.
struct PlantResult {
  std::string name;
  std::size_t num_frames = 0;
  /// Ground-truth boxes, frame after frame (frames numbered by position from 1).
  std::vector<TrackedBox> gt;
  /// Every fruit seen in some frame, in order of first sighting (only those with a 3D centre).
  std::vector<SeenFruit> fruits;
  /// One per ExperimentConfig::runs(), in that order.
  std::vector<RunResult> runs;
  /// The merged cloud (ExperimentConfig::voxel_size > 0), robot frame.
  std::vector<Eigen::Vector3d> cloud;
};

namespace detail {

/// What one preset's Algorithm 1 made of a frame's candidate detections (ROI applied here, so
/// that every detection's fit status is known whether or not it lies in the ROI).
struct PresetFrame {
  LiftResult lifted;             // lift without ROI
  std::vector<char> inside_roi;  // per lifted detection
};

inline PresetFrame lift_preset(const std::vector<Detection2d>& candidates, const FrameRecord& rec,
                               const SequenceFrame& frame, const ExperimentPreset& preset) {
  LiftConfig no_roi = preset.lift;
  no_roi.roi = Roid{};
  PresetFrame out;
  out.lifted = lift(candidates, rec.cloud, frame.T_rob_cam, no_roi);
  out.inside_roi.reserve(out.lifted.detections.size());
  for (const Detection3d& d : out.lifted.detections) {
    out.inside_roi.push_back(preset.lift.roi.contains(d.position.mean) ? 1 : 0);
  }
  return out;
}

/// The camera counts of the candidates with score >= confidence and their kept 3D detections.
inline LiftCounts select(const PresetFrame& pf, const std::vector<Detection2d>& candidates,
                         double confidence, std::vector<Detection3d>& kept) {
  kept.clear();
  LiftCounts counts;
  for (const Detection2d& d : candidates) {
    if (d.score >= confidence) ++counts.in;
  }
  std::size_t k = 0;  // position in pf.lifted.detections of candidate j
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    const bool lifted = pf.lifted.status[j] != LiftStatus::no_points;
    if (candidates[j].score >= confidence) {
      if (!lifted) {
        ++counts.rejected;
      } else {
        if (pf.lifted.detections[k].source == PositionSource::centroid) ++counts.non_valid_sphere;
        if (pf.inside_roi[k]) {
          kept.push_back(pf.lifted.detections[k]);
        } else {
          ++counts.outside_roi;
        }
      }
    }
    if (lifted) ++k;
  }
  return counts;
}

/// One tracker run while it goes over the frames.
struct RunState {
  RunState(const TrackerRun& r, const TrackerConfig& config) : tracker(config) { result.run = r; }
  Tracker3d tracker;
  RunResult result;
  FrameResult step;
  std::vector<double> radius_sum;  // per track id
  std::vector<int> radius_count;
};

inline TrackerConfig run_tracker_config(const ExperimentConfig& config, const TrackerRun& run) {
  TrackerConfig c = config.presets[run.preset].tracker;
  c.n_init = run.n_init;
  return c;
}

inline std::size_t confidence_index(const ExperimentConfig& config, double confidence) {
  for (std::size_t i = 0; i < config.confidences.size(); ++i) {
    if (config.confidences[i] == confidence) return i;
  }
  return 0;
}

/// Feeds one frame's detections to a run and records its output.
inline void step_run(RunState& s, const std::vector<Detection3d>& detections, double stamp,
                     std::size_t frame_number) {
  s.tracker.step(detections, stamp, s.step);
  for (std::size_t j = 0; j < detections.size(); ++j) {
    const TrackId id = s.step.detection_track[j];
    if (id >= s.radius_sum.size()) {
      s.radius_sum.resize(id + 1, 0.0);
      s.radius_count.resize(id + 1, 0);
    }
    if (detections[j].radius > 0) {
      s.radius_sum[id] += detections[j].radius;
      ++s.radius_count[id];
    }
    const auto* track = s.tracker.find(id);
    if (track != nullptr && track->confirmed()) {
      s.result.mot.push_back({frame_number, id, detections[j].box, detections[j].score});
    }
  }
  s.result.frames.confirmed_tracks.push_back(static_cast<int>(s.tracker.confirmed_count()));
}

/// The confirmed tracks of the tracker (positions in tracks()) and their mean positions.
inline std::vector<std::size_t> confirmed_positions(const Tracker3d& tracker,
                                                    std::vector<Eigen::Vector3d>& means) {
  std::vector<std::size_t> out;
  means.clear();
  const auto& tracks = tracker.tracks();
  for (std::size_t i = 0; i < tracks.size(); ++i) {
    if (!tracks[i].confirmed()) continue;
    out.push_back(i);
    means.push_back(tracks[i].position().mean);
  }
  return out;
}

inline std::vector<Eigen::Vector3d> fruit_centres(const std::vector<SeenFruit>& fruits) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(fruits.size());
  for (const SeenFruit& f : fruits) out.push_back(f.center);
  return out;
}

inline void finish_run(RunState& s, const std::vector<TrackedBox>& gt,
                       const std::vector<SeenFruit>& fruits, std::size_t num_frames, double gate) {
  RunResult& r = s.result;
  std::vector<TrackedBox> boxes;
  boxes.reserve(r.mot.size());
  for (const TrackerBox& b : r.mot) {
    boxes.push_back({b.frame, static_cast<std::int64_t>(b.id), b.box});
  }
  r.frames.world_model = MotSequence(FrameBoxes(gt, num_frames), FrameBoxes(boxes, num_frames));
  r.world_model = s.tracker.tracks();
  for (const auto& track : r.world_model) {
    const std::size_t id = track.id();
    const bool known = id < s.radius_count.size() && s.radius_count[id] > 0;
    r.mean_radius.push_back(known ? s.radius_sum[id] / s.radius_count[id] : 0.0);
  }
  std::vector<Eigen::Vector3d> means;
  r.confirmed = confirmed_positions(s.tracker, means);
  r.final_matching = match_fruits(means, fruit_centres(fruits), gate);
}

}  // namespace detail

/// Called after each frame of a plant with the frames done and the frames of the sequence.
using FrameProgress = std::function<void(std::size_t done, std::size_t total)>;

/// Runs every tracker run of `config` over `source`. For each frame: the detections with score
/// >= config.lowest_confidence() are lifted once per preset (Algorithm 1); each run takes those
/// with score >= its confidence that lie in the preset's ROI. Frames are numbered by their
/// position in the sequence, from 1. Throws InvalidArgument (naming the sequence and frame) for
/// a frame lift or the tracker rejects, and whatever source.frame() throws for unreadable data.
inline PlantResult run_plant(const SequenceSource& source, const ExperimentConfig& config,
                             const FrameProgress& progress = {}) {
  config.check();
  const Sequence& seq = source.sequence();
  PlantResult plant;
  plant.name = seq.name;
  plant.num_frames = seq.frames.size();
  const std::vector<TrackerRun> runs = config.runs();
  std::vector<detail::RunState> states;
  states.reserve(runs.size());
  for (const TrackerRun& r : runs) states.emplace_back(r, detail::run_tracker_config(config, r));
  std::optional<VoxelCloud> cloud;
  if (config.voxel_size > 0) cloud.emplace(config.voxel_size, config.presets.front().lift.roi);
  std::map<int, std::size_t> fruit_index;
  const double lowest = config.lowest_confidence();
  std::vector<Detection2d> candidates;
  std::vector<Boxd> gt_boxes, detected;
  std::vector<Detection3d> kept;
  std::vector<Eigen::Vector3d> means;

  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const SequenceFrame& frame = seq.frames[k];
    FrameRecord rec = source.frame(k);
    const std::string where = "sequence '" + seq.name + "' frame " + std::to_string(k + 1);
    gt_boxes.clear();
    for (const TruthObject& t : rec.truth) {
      plant.gt.push_back({k + 1, t.id, t.box});
      gt_boxes.push_back(t.box);
      if (t.center && fruit_index.emplace(t.id, plant.fruits.size()).second) {
        plant.fruits.push_back({t.id, *t.center, t.radius.value_or(0.0)});
      }
    }
    candidates.clear();
    for (Detection2d& d : rec.detections) {
      if (d.score >= lowest) candidates.push_back(std::move(d));
    }
    std::vector<DetectionCounts> detection_counts;
    for (const double c : config.confidences) {
      detected.clear();
      for (const Detection2d& d : candidates) {
        if (d.score >= c) detected.push_back(d.box);
      }
      detection_counts.push_back(match_detections(gt_boxes, detected, config.detection_iou));
    }
    std::vector<detail::PresetFrame> lifted;
    try {
      for (const ExperimentPreset& p : config.presets) {
        lifted.push_back(detail::lift_preset(candidates, rec, frame, p));
      }
      const bool step_ends =
          k + 1 == seq.frames.size() || seq.frames[k + 1].height_step != frame.height_step;
      const std::vector<Eigen::Vector3d> centres =
          step_ends ? detail::fruit_centres(plant.fruits) : std::vector<Eigen::Vector3d>{};
      for (detail::RunState& s : states) {
        const TrackerRun& r = s.result.run;
        const std::size_t ci = detail::confidence_index(config, r.confidence);
        const LiftCounts counts = detail::select(lifted[r.preset], candidates, r.confidence, kept);
        detail::step_run(s, kept, frame.stamp, k + 1);
        PlantFrames& f = s.result.frames;
        f.height_step.push_back(frame.height_step);
        f.detection.push_back(detection_counts[ci]);
        f.camera.push_back({static_cast<std::int64_t>(counts.in),
                            static_cast<std::int64_t>(counts.rejected),
                            static_cast<std::int64_t>(counts.non_valid_sphere)});
        s.result.lift.push_back(counts);
        s.result.tracker_input.push_back(kept.size());
        if (step_ends) {
          detail::confirmed_positions(s.tracker, means);
          s.result.localisation_error.push_back(
              {frame.height_step,
               match_fruits(means, centres, config.localisation_gate).mean_error});
        }
      }
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(where + ": " + e.what());
    }
    if (cloud) cloud->add(rec.cloud.view(), frame.T_rob_cam);
    if (progress) progress(k + 1, seq.frames.size());
  }
  try {
    for (detail::RunState& s : states) {
      detail::finish_run(s, plant.gt, plant.fruits, plant.num_frames, config.localisation_gate);
      plant.runs.push_back(std::move(s.result));
    }
  } catch (const InvalidArgument& e) {
    throw InvalidArgument("sequence '" + seq.name + "': " + e.what());
  }
  if (cloud) plant.cloud = cloud->points();
  return plant;
}

}  // namespace agrimot
