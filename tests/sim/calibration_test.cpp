#include <catch2/catch.hpp>

#include <vector>

#include "agrimot/eval/camera_counts.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/perception/lift.hpp"
#include "agrimot/sim/simulated_sequence.hpp"

using namespace agrimot;
using namespace agrimot::sim;

namespace {

/// Detection and camera counts of one confidence threshold, split at the middle of the path.
struct Tally {
  DetectionCounts detection[2];  // levels 1–5, 6–10
  CameraCounts camera[2];
  DetectionCounts all() const {
    DetectionCounts c = detection[0];
    c += detection[1];
    return c;
  }
  CameraCounts all_camera() const {
    CameraCounts c = camera[0];
    c += camera[1];
    return c;
  }
};

}  // namespace

// The full calibration (7 plants × 100 frames, docs/simulation.md) takes about a minute even
// optimised, so this checks the default seed on a fixed subset calibrated with it: every plant at
// every level, at viewpoints (level + plant) mod 10 and (level + plant + 5) mod 10 — 140 frames.
TEST_CASE(
    "the calibrated detector reproduces the paper's Table 1 and Table 2 on the default seed") {
  const double thresholds[2] = {0.5, 0.7};
  Tally tally[2];
  for (int plant = 0; plant < 7; ++plant) {
    SimulationConfig config;
    config.plant = plant;
    const SimulatedSequence seq(config);
    for (int j = 0; j < 20; ++j) {
      const int level = j / 2;
      const int frame = 10 * level + (level + plant + 5 * (j % 2)) % 10;
      const auto k = static_cast<std::size_t>(frame);
      const FrameRecord r = seq.frame(k);
      const SequenceFrame& f = seq.sequence().frames[k];
      std::vector<Boxd> truth;
      for (const TruthObject& t : r.truth) truth.push_back(t.box);
      for (int i = 0; i < 2; ++i) {
        std::vector<Detection2d> kept;
        std::vector<Boxd> boxes;
        for (const Detection2d& d : r.detections) {
          if (d.score < thresholds[i]) continue;
          kept.push_back(d);
          boxes.push_back(d.box);
        }
        const int half = level < 5 ? 0 : 1;
        tally[i].detection[half] += match_detections(truth, boxes);
        const LiftCounts c = lift(kept, r.cloud, f.T_rob_cam, LiftConfig::paper()).counts;
        tally[i].camera[half] +=
            CameraCounts{static_cast<std::int64_t>(c.in), static_cast<std::int64_t>(c.rejected),
                         static_cast<std::int64_t>(c.non_valid_sphere)};
      }
    }
  }
  // Table 1: confidence 0.5 → P 0.86, R 0.71; 0.7 → P 0.88, R 0.66 (tolerance 0.03).
  const double precision[2] = {0.86, 0.88};
  const double recall[2] = {0.71, 0.66};
  for (int i = 0; i < 2; ++i) {
    CAPTURE(thresholds[i]);
    const DetectionCounts all = tally[i].all();
    CHECK(all.precision() == Approx(precision[i]).margin(0.03));
    CHECK(all.recall() == Approx(recall[i]).margin(0.03));
    // Figure 7: recall falls with height.
    CHECK(tally[i].detection[1].recall() < tally[i].detection[0].recall());
    // Table 2: RD 1.2–4.8 %, NSF 44–56 %, both higher in the upper half of the path.
    const CameraCounts camera = tally[i].all_camera();
    CHECK(camera.rd() >= 1.0);
    CHECK(camera.rd() <= 5.0);
    CHECK(camera.nsf() >= 44.0);
    CHECK(camera.nsf() <= 56.0);
    CHECK(tally[i].camera[1].rd() > tally[i].camera[0].rd());
    CHECK(tally[i].camera[1].nsf() > tally[i].camera[0].nsf());
  }
  // A higher threshold keeps fewer detections, a larger share of them right.
  CHECK(tally[1].all().recall() < tally[0].all().recall());
  CHECK(tally[1].all().precision() > tally[0].all().precision());
}
