// The pipeline end to end with the oracle detector: every visible fruit detected with its exact
// box and mask on an exact cloud. A world model that follows the fruit counts them exactly
// (MAPE 0) and reports the ground-truth boxes with the ground-truth identities (DetA = AssA = 1).
#include <catch2/catch.hpp>
#include <vector>

#include "agrimot/eval/height_steps.hpp"
#include "agrimot/sim/simulated_sequence.hpp"
#include "experiment/experiment_report.hpp"
#include "experiment/plant_run.hpp"

namespace {

agrimot::sim::SimulatedSequence oracle_sequence(int heights) {
  agrimot::sim::SimulationConfig c;
  c.seed = 1;
  c.plant = 0;
  c.heights = heights;
  c.viewpoints = 4;
  c.detector = agrimot::sim::DetectorMode::oracle;
  return agrimot::sim::SimulatedSequence(c);
}

}  // namespace

TEST_CASE("With the oracle detector the recommended world model is exact at every height step",
          "[experiment][sim]") {
  // Only `recommended`: the `paper` preset's gate (R = 0.01 I m², about 28 cm at birth) is wider
  // than the spacing of a truss, so even exact detections of a fruit that comes into view join the
  // track of a neighbour missed in that frame (docs/paper-reproduction.md).
  const agrimot::sim::SimulatedSequence seq = oracle_sequence(2);
  agrimot::ExperimentConfig config;
  config.presets = {agrimot::ExperimentPreset::recommended()};
  config.confidences = {0.5};
  config.n_inits = {0};
  const agrimot::PlantResult plant = agrimot::run_plant(seq, config);
  REQUIRE(plant.runs.size() == 1);
  REQUIRE(plant.num_frames == 8);
  REQUIRE_FALSE(plant.gt.empty());
  const agrimot::RunResult& run = plant.runs.front();
  const std::vector<agrimot::HeightStepRow> rows = agrimot::height_step_report({run.frames});
  REQUIRE(rows.size() == 2);
  for (const agrimot::HeightStepRow& row : rows) {
    INFO("height step " << row.step);
    CHECK(row.mape == 0);
    CHECK(row.mpe == 0);
    CHECK(row.det_a == Approx(1).margin(1e-12));
    CHECK(row.ass_a == Approx(1).margin(1e-12));
    CHECK(row.hota == Approx(1).margin(1e-12));
    CHECK(row.precision == 1);
    CHECK(row.recall == 1);
  }
  // Every fruit seen is one confirmed track, and none is anything else.
  CHECK(run.final_matching.pairs == plant.fruits.size());
  CHECK(run.confirmed.size() == plant.fruits.size());
  CHECK(run.localisation_error.back().value < 0.005);
}
