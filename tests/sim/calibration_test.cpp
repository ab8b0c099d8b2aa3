#include <catch2/catch.hpp>

#include <array>
#include <future>
#include <vector>

#include "agrimot/eval/camera_counts.hpp"
#include "agrimot/eval/detection_counts.hpp"
#include "agrimot/perception/lift.hpp"
#include "agrimot/sim/simulated_sequence.hpp"

using namespace agrimot;
using namespace agrimot::sim;

namespace {

constexpr int kSteps = 10;
constexpr double kThresholds[2] = {0.5, 0.7};

/// One plant's detection and camera counts per confidence threshold and height step.
struct PlantTally {
  std::array<std::array<DetectionCounts, kSteps>, 2> detection{};
  std::array<std::array<CameraCounts, kSteps>, 2> camera{};
};

/// Every frame of plant `plant` on the default seed, as the paper's §2.4–2.5 count them: 2D
/// detections matched to the ground truth at IoU 0.5, RD and NSF from Algorithm 1's lift.
PlantTally tally_plant(int plant) {
  SimulationConfig config;
  config.plant = plant;
  const SimulatedSequence seq(config);
  PlantTally t;
  for (std::size_t k = 0; k < seq.sequence().frames.size(); ++k) {
    const FrameRecord r = seq.frame(k);
    const SequenceFrame& f = seq.sequence().frames[k];
    const auto step = static_cast<std::size_t>(f.height_step - 1);
    std::vector<Boxd> truth;
    for (const TruthObject& o : r.truth) truth.push_back(o.box);
    for (std::size_t i = 0; i < 2; ++i) {
      std::vector<Detection2d> kept;
      std::vector<Boxd> boxes;
      for (const Detection2d& d : r.detections) {
        if (d.score < kThresholds[i]) continue;
        kept.push_back(d);
        boxes.push_back(d.box);
      }
      t.detection[i][step] += match_detections(truth, boxes);
      const LiftCounts c = lift(kept, r.cloud, f.T_rob_cam, LiftConfig::paper()).counts;
      t.camera[i][step] +=
          CameraCounts{static_cast<std::int64_t>(c.in), static_cast<std::int64_t>(c.rejected),
                       static_cast<std::int64_t>(c.non_valid_sphere)};
    }
  }
  return t;
}

/// The paper's Table 2, columns RD and NSF at 0.5 and at 0.7: the lowest and highest value over
/// the ten height steps.
struct Range {
  double low;
  double high;
};
constexpr Range kRd[2] = {{2.37, 4.83}, {1.22, 3.23}};
constexpr Range kNsf[2] = {{46.52, 55.08}, {44.54, 51.95}};

}  // namespace

// The whole calibration: 7 plants × 100 frames (docs/simulation.md). It renders and lifts 700
// frames, so it runs in the optimised test build only (the sanitizer preset excludes it).
TEST_CASE(
    "calibration: the calibrated detector reproduces the paper's Table 1 and Table 2 on the "
    "default seed") {
  std::vector<std::future<PlantTally>> jobs;
  for (int plant = 0; plant < 7; ++plant) {
    jobs.push_back(std::async(std::launch::async, tally_plant, plant));
  }
  std::vector<PlantTally> plants;
  for (auto& j : jobs) plants.push_back(j.get());

  const double precision[2] = {0.86, 0.88};  // Table 1
  const double recall[2] = {0.71, 0.66};
  DetectionCounts all[2];
  for (std::size_t i = 0; i < 2; ++i) {
    CAPTURE(kThresholds[i]);
    DetectionCounts half[2];
    double rd_half[2] = {0, 0};
    double nsf_half[2] = {0, 0};
    for (std::size_t step = 0; step < kSteps; ++step) {
      CAPTURE(step + 1);
      // Table 2 averages the plants' percentages per step (§2.5).
      double rd = 0;
      double nsf = 0;
      for (const PlantTally& p : plants) {
        half[step / 5] += p.detection[i][step];
        rd += p.camera[i][step].rd() / static_cast<double>(plants.size());
        nsf += p.camera[i][step].nsf() / static_cast<double>(plants.size());
      }
      CHECK(rd >= kRd[i].low);
      CHECK(rd <= kRd[i].high);
      CHECK(nsf >= kNsf[i].low);
      CHECK(nsf <= kNsf[i].high);
      rd_half[step / 5] += rd / 5;
      nsf_half[step / 5] += nsf / 5;
    }
    all[i] = half[0];
    all[i] += half[1];
    CHECK(all[i].precision() == Approx(precision[i]).margin(0.03));
    CHECK(all[i].recall() == Approx(recall[i]).margin(0.03));
    // Figure 7 and Table 2: recall falls, RD and NSF rise with the camera's height.
    CHECK(half[1].recall() < half[0].recall());
    CHECK(rd_half[1] > rd_half[0]);
    CHECK(nsf_half[1] > nsf_half[0]);
  }
  // A higher threshold keeps fewer detections, a larger share of them right.
  CHECK(all[1].recall() < all[0].recall());
  CHECK(all[1].precision() > all[0].precision());
}
