#include <catch2/catch.hpp>

#include "agrimot/perception/lift.hpp"
#include "agrimot/sim/simulated_sequence.hpp"

using namespace agrimot;
using namespace agrimot::sim;

TEST_CASE("lifting the oracle's detections gives every tomato's exact centre") {
  SimulationConfig config;
  config.detector = DetectorMode::oracle;
  const SimulatedSequence seq(config);
  for (std::size_t k = 0; k < seq.sequence().frames.size(); ++k) {
    const FrameRecord r = seq.frame(k);
    const SequenceFrame& f = seq.sequence().frames[k];
    const LiftResult lifted = lift(r.detections, r.cloud, f.T_rob_cam, LiftConfig::paper());
    CHECK(lifted.counts.rejected == 0);
    CHECK(lifted.counts.non_valid_sphere == 0);
    CHECK(lifted.counts.outside_roi == 0);
    REQUIRE(lifted.detections.size() == r.truth.size());
    for (std::size_t i = 0; i < r.truth.size(); ++i) {
      CHECK((lifted.detections[i].position.mean - *r.truth[i].center).norm() < 1e-4);
      CHECK(lifted.detections[i].radius == Approx(*r.truth[i].radius).margin(1e-4));
    }
  }
}
