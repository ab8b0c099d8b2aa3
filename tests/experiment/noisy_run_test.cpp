// The pipeline on the calibrated (noisy) simulated detector: whatever the numbers, they must be
// consistent with each other and with the data counted independently.
#include <catch2/catch.hpp>
#include <cmath>
#include <cstddef>
#include <map>
#include <memory>
#include <vector>

#include "agrimot/eval/hota.hpp"
#include "agrimot/sim/simulated_sequence.hpp"
#include "experiment/experiment_report.hpp"
#include "experiment/plant_run.hpp"
#include "experiment/run_plants.hpp"

namespace {

/// A short calibrated recording: `heights` levels of 3 viewpoints, seen by the L515's colour
/// camera at half its resolution (a quarter of the pixels to render and lift: what these checks of
/// consistency look at does not depend on the resolution).
agrimot::sim::SimulationConfig calibrated(int plant, int heights) {
  agrimot::sim::SimulationConfig c;
  c.seed = 1;
  c.plant = plant;
  c.heights = heights;
  c.viewpoints = 3;
  const agrimot::PinholeCamera full = agrimot::PinholeCamera::l515_colour_960x540();
  c.camera = {full.width / 2, full.height / 2, full.fx / 2, full.fy / 2, full.cx / 2, full.cy / 2};
  c.detector = agrimot::sim::DetectorMode::calibrated;
  return c;
}

/// The position in config.runs() of the run with these settings.
std::size_t run_index(const agrimot::ExperimentConfig& config, std::size_t preset,
                      double confidence, int n_init) {
  const auto runs = config.runs();
  for (std::size_t r = 0; r < runs.size(); ++r) {
    if (runs[r].preset == preset && runs[r].confidence == confidence && runs[r].n_init == n_init) {
      return r;
    }
  }
  FAIL("no such run");
  return 0;
}

bool same(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

}  // namespace

TEST_CASE("A noisy run's metrics agree with the counts they come from", "[experiment][sim]") {
  const agrimot::sim::SimulatedSequence seq(calibrated(0, 3));
  const agrimot::ExperimentConfig config;
  const agrimot::PlantResult plant = agrimot::run_plant(seq, config);
  REQUIRE(plant.runs.size() == 8);

  // Ground-truth and tracker boxes counted straight from the per-frame output.
  std::map<std::size_t, std::int64_t> gt_per_frame;
  for (const auto& b : plant.gt) ++gt_per_frame[b.frame];
  const auto gt_boxes = static_cast<std::int64_t>(plant.gt.size());
  REQUIRE(gt_boxes > 0);

  for (const agrimot::RunResult& run : plant.runs) {
    INFO("preset " << run.run.preset << " confidence " << run.run.confidence << " n_init "
                   << run.run.n_init);
    const agrimot::HotaResult h = agrimot::evaluate_hota(run.frames.world_model);
    const auto det_a = h.det_a();
    const auto tracker_boxes = static_cast<std::int64_t>(run.mot.size());
    for (std::size_t a = 0; a < agrimot::hota_alpha_count; ++a) {
      CHECK(h.tp[a] + h.fn[a] == gt_boxes);
      CHECK(h.tp[a] + h.fp[a] == tracker_boxes);
      // Eq. (9): HOTA_α² = DetA_α AssA_α = Σ_c A(c) / (TP + FN + FP).
      const double hota = h.hota()[a];
      CHECK(hota * hota == Approx(det_a[a] * h.ass_a[a]).margin(1e-12));
      CHECK(hota * hota ==
            Approx(h.ass_a[a] * static_cast<double>(h.tp[a]) /
                   static_cast<double>(std::max<std::int64_t>(1, h.tp[a] + h.fn[a] + h.fp[a])))
                .margin(1e-12));
      if (a > 0) CHECK(h.tp[a] <= h.tp[a - 1]);  // a stricter α keeps fewer matches
    }
    std::vector<std::size_t> reported(plant.num_frames + 1, 0);
    for (const agrimot::TrackerBox& b : run.mot) {
      CHECK(b.score >= run.run.confidence);
      ++reported[b.frame];
    }
    for (std::size_t t = 0; t < plant.num_frames; ++t) {
      const agrimot::LiftCounts& c = run.lift[t];
      CHECK(c.in == c.rejected + c.outside_roi + run.tracker_input[t]);
      CHECK(c.non_valid_sphere <= c.in - c.rejected);
      CHECK(reported[t + 1] <= run.tracker_input[t]);
      const agrimot::DetectionCounts& d = run.frames.detection[t];
      CHECK(d.tp + d.fn == gt_per_frame[t + 1]);
      CHECK(d.tp + d.fp == static_cast<std::int64_t>(c.in));
      if (t > 0) {  // confirmed tracks are never removed
        CHECK(run.frames.confirmed_tracks[t] >= run.frames.confirmed_tracks[t - 1]);
      }
    }
  }

  // The detections >= 0.7 are a subset of those >= 0.5, frame by frame, in every count.
  for (std::size_t preset = 0; preset < 2; ++preset) {
    for (const int n_init : {0, 1}) {
      const auto& low = plant.runs[run_index(config, preset, 0.5, n_init)];
      const auto& high = plant.runs[run_index(config, preset, 0.7, n_init)];
      for (std::size_t t = 0; t < plant.num_frames; ++t) {
        CHECK(high.lift[t].in <= low.lift[t].in);
        CHECK(high.lift[t].rejected <= low.lift[t].rejected);
        CHECK(high.lift[t].non_valid_sphere <= low.lift[t].non_valid_sphere);
        CHECK(high.lift[t].outside_roi <= low.lift[t].outside_roi);
        CHECK(high.tracker_input[t] <= low.tracker_input[t]);
      }
    }
  }
}

TEST_CASE("Plants run on several threads give the results of one thread", "[experiment][sim]") {
  agrimot::ExperimentConfig config;
  config.n_inits = {1};
  const agrimot::SourceFactory make = [](std::size_t i) {
    return std::unique_ptr<agrimot::SequenceSource>(
        new agrimot::sim::SimulatedSequence(calibrated(static_cast<int>(i), 1)));
  };
  const auto one = agrimot::make_report(agrimot::run_plants(2, make, config, 1), config);
  const auto two = agrimot::make_report(agrimot::run_plants(2, make, config, 2), config);
  REQUIRE(one.table3.size() == two.table3.size());
  REQUIRE(one.table3.size() == 4);
  for (std::size_t i = 0; i < one.table3.size(); ++i) {
    CHECK(same(one.table3[i].mape, two.table3[i].mape));
    CHECK(same(one.table3[i].hota, two.table3[i].hota));
    CHECK(same(one.table3[i].ass_a, two.table3[i].ass_a));
    CHECK(same(one.table3[i].localisation_error_mm, two.table3[i].localisation_error_mm));
  }
  REQUIRE(one.table1.size() == 2);
  CHECK(one.table1[0].precision == two.table1[0].precision);
}

TEST_CASE("The report averages per-plant values over the plants", "[experiment][sim]") {
  agrimot::ExperimentConfig config;
  config.presets = {agrimot::ExperimentPreset::paper()};
  config.confidences = {0.5};
  config.n_inits = {0};
  std::vector<agrimot::PlantResult> plants;
  for (int p = 0; p < 2; ++p) {
    plants.push_back(agrimot::run_plant(agrimot::sim::SimulatedSequence(calibrated(p, 1)), config));
  }
  const auto report = agrimot::make_report(plants, config);
  REQUIRE(report.table3.size() == 1);
  double loc = 0, mape = 0;
  agrimot::DetectionCounts all;
  for (const auto& p : plants) {
    loc += 1000 * p.runs[0].localisation_error.back().value / 2;
    mape += agrimot::height_step_report({p.runs[0].frames}).back().mape / 2;
    for (const auto& d : p.runs[0].frames.detection) all += d;
  }
  CHECK(report.table3[0].localisation_error_mm == Approx(loc).epsilon(1e-12));
  CHECK(report.table3[0].mape == Approx(mape).epsilon(1e-12));
  REQUIRE(report.table1.size() == 1);
  CHECK(report.table1[0].precision ==
        Approx(static_cast<double>(all.tp) / static_cast<double>(all.tp + all.fp)));
}
