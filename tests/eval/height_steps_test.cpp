// The per-height-step report (paper §2.5) on two hand-computed plants.
#include <catch2/catch.hpp>
#include <cmath>

#include "agrimot/core/error.hpp"
#include "agrimot/eval/height_steps.hpp"
#include "sequence_builder.hpp"

using agrimot::PlantFrames;

namespace {

// Plant A: frames 1-4, steps 1, 1, 2, 2. Object 1 in every frame, tracked exactly by track 10;
// object 2 appears in frames 3-4 and is never tracked. One confirmed track throughout.
PlantFrames plant_a() {
  PlantFrames p;
  p.world_model = agrimot::test::sequence(
      {{1, 1, 0, 0, 10, 10},
       {2, 1, 0, 0, 10, 10},
       {3, 1, 0, 0, 10, 10},
       {3, 2, 50, 0, 10, 10},
       {4, 1, 0, 0, 10, 10},
       {4, 2, 50, 0, 10, 10}},
      {{1, 10, 0, 0, 10, 10}, {2, 10, 0, 0, 10, 10}, {3, 10, 0, 0, 10, 10}, {4, 10, 0, 0, 10, 10}});
  p.height_step = {1, 1, 2, 2};
  p.confirmed_tracks = {1, 1, 1, 1};
  p.detection = {{1, 0, 0}, {1, 1, 0}, {1, 0, 1}, {2, 0, 0}};
  p.camera = std::vector<agrimot::CameraCounts>(4, {10, 1, 5});
  return p;
}

// Plant B: two frames of step 1 with nothing in them.
PlantFrames plant_b() {
  PlantFrames p;
  p.height_step = {1, 1};
  p.confirmed_tracks = {0, 0};
  p.detection.resize(2);
  p.camera.resize(2);
  return p;
}

}  // namespace

TEST_CASE("height-step report: per-step detection, cumulative world model, mean over plants",
          "[eval][height_steps]") {
  const auto rows = agrimot::height_step_report({plant_a(), plant_b()});
  REQUIRE(rows.size() == 2);

  const agrimot::HeightStepRow& s1 = rows[0];
  CHECK(s1.step == 1);
  CHECK(s1.plants == 2);
  CHECK(s1.precision == Approx((2.0 / 3.0 + 0.0) / 2).margin(1e-15));  // A: 2 TP, 1 FP
  CHECK(s1.recall == Approx(0.5).margin(1e-15));
  CHECK(s1.rd == Approx(5.0).margin(1e-12));    // A: 2 of 20; B: none
  CHECK(s1.nsf == Approx(25.0).margin(1e-12));  // A: 10 of 20
  CHECK(s1.mape == Approx(0.0).margin(1e-15));  // B has no ground truth: left out
  CHECK(s1.mpe == Approx(0.0).margin(1e-15));
  CHECK(s1.hota == Approx(0.5).margin(1e-15));  // A tracks perfectly so far, B scores 0
  CHECK(s1.det_a == Approx(0.5).margin(1e-15));
  CHECK(s1.ass_a == Approx(0.5).margin(1e-15));

  const agrimot::HeightStepRow& s2 = rows[1];
  CHECK(s2.step == 2);
  CHECK(s2.plants == 1);
  CHECK(s2.precision == Approx(1.0).margin(1e-15));  // frames 3-4: 3 TP, 0 FP, 1 FN
  CHECK(s2.recall == Approx(0.75).margin(1e-15));
  CHECK(s2.rd == Approx(10.0).margin(1e-12));
  // Frames 1-4: A = 1, 1, 2, 2 against P = 1: (0 + 0 + 0.5 + 0.5) / 4.
  CHECK(s2.mape == Approx(25.0).margin(1e-12));
  CHECK(s2.mpe == Approx(25.0).margin(1e-12));
  // 4 TP, 2 FN at every threshold; the one pair is always matched: AssA 1.
  CHECK(s2.det_a == Approx(4.0 / 6.0).margin(1e-15));
  CHECK(s2.ass_a == Approx(1.0).margin(1e-15));
  CHECK(s2.hota == Approx(std::sqrt(4.0 / 6.0)).margin(1e-15));
}

TEST_CASE("height-step report rejects inconsistent plants", "[eval][height_steps]") {
  PlantFrames short_counts = plant_a();
  short_counts.confirmed_tracks.pop_back();
  CHECK_THROWS_AS(agrimot::height_step_report({short_counts}), agrimot::InvalidArgument);
  PlantFrames backwards = plant_a();
  backwards.height_step = {1, 2, 1, 2};
  CHECK_THROWS_AS(agrimot::height_step_report({backwards}), agrimot::InvalidArgument);
  PlantFrames too_few = plant_a();
  too_few.height_step = {1, 1, 2};
  too_few.confirmed_tracks.resize(3);
  too_few.detection.resize(3);
  too_few.camera.resize(3);
  CHECK_THROWS_AS(agrimot::height_step_report({too_few}), agrimot::InvalidArgument);
}
