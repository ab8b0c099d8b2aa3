#pragma once
/// \file
/// The per-height-step evaluation of the paper (§2.5, Fig. 7, Tables 2 and 3): detection and
/// camera metrics over each step's own frames, world-model metrics cumulatively over frames
/// 1 ... last frame of the step, each averaged over the plants.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/camera_counts.hpp"
#include "agrimot/eval/counting.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/eval/hota.hpp"
#include "agrimot/eval/mot_sequence.hpp"

namespace agrimot {

/// One plant (sequence), frame by frame: every vector has one entry per frame of the recording.
struct PlantFrames {
  /// Ground-truth boxes against the boxes of the world model's confirmed tracks.
  MotSequence world_model;
  std::vector<int> height_step;            ///< height step of each frame: 1, 2, ..., non-decreasing
  std::vector<int> confirmed_tracks;       ///< P_t: confirmed tracks in the world model at frame t
  std::vector<DetectionCounts> detection;  ///< 2D detections matched against the ground truth
  std::vector<CameraCounts> camera;        ///< what the camera step made of the detections
};

/// One row of the report. A NaN means no plant had a defined value.
struct HeightStepRow {
  int step = 0;
  std::size_t plants = 0;  ///< plants with frames at this step
  // This step's frames only:
  double precision = 0;  ///< detection precision at IoU 0.5
  double recall = 0;     ///< detection recall at IoU 0.5
  double rd = 0;         ///< rejected detections, percent
  double nsf = 0;        ///< non-valid sphere fits, percent
  // Frames 1 ... last frame of this step:
  double mape = 0;   ///< percent; plants with no ground truth seen yet are left out
  double mpe = 0;    ///< percent; as mape
  double hota = 0;   ///< mean over α
  double det_a = 0;  ///< mean over α
  double ass_a = 0;  ///< mean over α
};

namespace detail {

/// Mean of the non-NaN values added; NaN when there were none.
class NanMean {
 public:
  void add(double v) {
    if (std::isnan(v)) return;
    sum_ += v;
    ++n_;
  }
  double value() const {
    return n_ == 0 ? std::numeric_limits<double>::quiet_NaN() : sum_ / static_cast<double>(n_);
  }

 private:
  double sum_ = 0;
  std::size_t n_ = 0;
};

struct StepMeans {
  std::size_t plants = 0;
  NanMean precision, recall, rd, nsf, mape, mpe, hota, det_a, ass_a;
};

inline void check_plant(const PlantFrames& p, std::size_t index) {
  const std::size_t n = p.height_step.size();
  const std::string name = "height_step_report: plant " + std::to_string(index) + ": ";
  if (p.confirmed_tracks.size() != n || p.detection.size() != n || p.camera.size() != n) {
    throw InvalidArgument(name + "height_step, confirmed_tracks, detection and camera need one " +
                          "entry per frame each");
  }
  if (n < p.world_model.num_frames()) {
    throw InvalidArgument(name + "the world-model sequence has more frames than height_step");
  }
  for (std::size_t t = 0; t < n; ++t) {
    if (p.height_step[t] < 1 || (t > 0 && p.height_step[t] < p.height_step[t - 1])) {
      throw InvalidArgument(name + "height steps must be >= 1 and non-decreasing (frame " +
                            std::to_string(t + 1) + ")");
    }
  }
}

}  // namespace detail

/// The report for every height step present in any plant, in increasing order. Throws
/// InvalidArgument when a plant's vectors differ in length, are shorter than its world-model
/// sequence, or its height steps are not >= 1 and non-decreasing.
inline std::vector<HeightStepRow> height_step_report(const std::vector<PlantFrames>& plants) {
  std::map<int, detail::StepMeans> steps;
  for (std::size_t p = 0; p < plants.size(); ++p) {
    const PlantFrames& plant = plants[p];
    detail::check_plant(plant, p);
    std::vector<int> actual = seen_object_counts(plant.world_model.gt());
    actual.resize(plant.height_step.size(), actual.empty() ? 0 : actual.back());
    for (std::size_t first = 0; first < plant.height_step.size();) {
      const int step = plant.height_step[first];
      std::size_t end = first;
      DetectionCounts det;
      CameraCounts cam;
      for (; end < plant.height_step.size() && plant.height_step[end] == step; ++end) {
        det += plant.detection[end];
        cam += plant.camera[end];
      }
      detail::StepMeans& m = steps[step];
      ++m.plants;
      m.precision.add(det.precision());
      m.recall.add(det.recall());
      m.rd.add(cam.rd());
      m.nsf.add(cam.nsf());
      const auto prefix = static_cast<std::ptrdiff_t>(end);
      const CountErrors counts =
          count_errors(std::vector<int>(actual.begin(), actual.begin() + prefix),
                       std::vector<int>(plant.confirmed_tracks.begin(),
                                        plant.confirmed_tracks.begin() + prefix));
      m.mape.add(counts.mape);
      m.mpe.add(counts.mpe);
      const HotaResult h = evaluate_hota(plant.world_model, FrameRange::first(end));
      m.hota.add(alpha_mean(h.hota()));
      m.det_a.add(alpha_mean(h.det_a()));
      m.ass_a.add(alpha_mean(h.ass_a));
      first = end;
    }
  }
  std::vector<HeightStepRow> rows;
  rows.reserve(steps.size());
  for (const auto& [step, m] : steps) {
    rows.push_back({step, m.plants, m.precision.value(), m.recall.value(), m.rd.value(),
                    m.nsf.value(), m.mape.value(), m.mpe.value(), m.hota.value(), m.det_a.value(),
                    m.ass_a.value()});
  }
  return rows;
}

}  // namespace agrimot
