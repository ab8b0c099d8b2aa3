// Tracker speed (docs/performance.md): cost-matrix construction, Tracker3d::step on one plant
// (the paper's scale: about 40 tracks, 15 detections per frame) and along a greenhouse row whose
// world model holds 1,000 to 100,000 tracks, with 50 to 400 detections per frame near the camera.
//
// Goals: step <= 5 µs on the plant; <= 250 µs at 10,000 tracks and 200 detections; at 100,000
// tracks no more than 1.5 times the 10,000-track figure.
//
// The timed call is timed_step(); callgrind can count it alone (one command line):
//   valgrind --tool=callgrind --toggle-collect='*timed_step*' BUILD/bin/agrimot_track_bench
//       --benchmark_filter=... --benchmark_min_time=0.05

#include <benchmark/benchmark.h>

#include <cstdint>
#include <map>
#include <memory>
#include <random>
#include <tuple>
#include <vector>

#include "agrimot/assign/sparse_cost.hpp"
#include "agrimot/track/tracker.hpp"
#include "scenes.hpp"

namespace {

using agrimot::Detection3d;
using agrimot::FrameResult;
using agrimot::Tracker3d;
using agrimot::TrackerConfig;

constexpr double kFramePeriod = 1.0 / 30;  // s
constexpr double kCameraStep = 0.02;       // m of row per frame

TrackerConfig preset(std::int64_t which) {
  return which == 0 ? TrackerConfig::paper() : TrackerConfig::recommended();
}
const char* preset_name(std::int64_t which) { return which == 0 ? "paper" : "recommended"; }

/// The call the benchmarks time, out of line so that callgrind can count it alone.
[[gnu::noinline]] void timed_step(Tracker3d& tracker, const std::vector<Detection3d>& detections,
                                  double stamp, FrameResult& result) {
  tracker.step(detections, stamp, result);
}

// ---------------------------------------------------------------------------------------------
// Cost-matrix construction: n predicted tracks of a row against n detections of the same fruit,
// every pair costed as the paper does (one Cholesky factor per track, one triangular solve per
// pair, one more factorisation per pair for the innovation cost), the pairs within the χ²(0.95)
// gate collected as a SparseCost.

void BM_CostMatrix(benchmark::State& state) {
  const auto cost =
      state.range(0) == 0 ? agrimot::CostModel::paper : agrimot::CostModel::innovation;
  const auto n = static_cast<std::size_t>(state.range(1));
  agrimot::bench::Row row(static_cast<double>(n) / 100.0 + 1.0, 3);
  std::mt19937_64 rng(5);
  std::vector<agrimot::Gaussian3d> tracks;
  std::vector<Detection3d> detections;
  for (double x = 0.5; tracks.size() < n; x += 0.3) {
    for (const auto& d : row.frame(x, 0.3)) {
      if (tracks.size() == n) break;
      tracks.push_back({d.position.mean, d.position.cov + 1e-3 * Eigen::Matrix3d::Identity()});
      detections.push_back(agrimot::bench::detect(rng, d.position.mean));
    }
  }
  const double gate = agrimot::chi2_quantile(0.95, 3);
  agrimot::SparseCost matrix;
  for (auto _ : state) {
    matrix.rows = matrix.cols = static_cast<int>(n);
    matrix.entries.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const agrimot::SmallCholesky<double, 3> llt(tracks[i].cov);
      for (std::size_t j = 0; j < n; ++j) {
        const double c =
            agrimot::detail::association_cost(cost, tracks[i], llt, detections[j].position);
        if (c <= gate) matrix.entries.push_back({static_cast<int>(i), static_cast<int>(j), c});
      }
    }
    benchmark::DoNotOptimize(matrix.entries.data());
  }
  state.SetLabel(cost == agrimot::CostModel::paper ? "paper cost" : "innovation cost");
  state.counters["pairs"] = static_cast<double>(n * n);
  state.counters["ns/pair"] =
      benchmark::Counter(static_cast<double>(n * n), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}

// ---------------------------------------------------------------------------------------------
// One plant (the paper's scale): the frames of a sweep around it, repeated; the world model is
// in steady state after two sweeps.

void BM_StepPlant(benchmark::State& state) {
  const auto frames = agrimot::bench::plant_frames(7);
  Tracker3d tracker(preset(state.range(0)));
  FrameResult result;
  double stamp = 0;
  std::size_t k = 0;
  for (; k < 2 * frames.size(); ++k)
    tracker.step(frames[k % frames.size()], stamp += kFramePeriod, result);
  double detections = 0;
  for (auto _ : state) {
    const auto& frame = frames[k++ % frames.size()];
    detections += static_cast<double>(frame.size());
    timed_step(tracker, frame, stamp += kFramePeriod, result);
  }
  state.SetLabel(preset_name(state.range(0)));
  state.counters["tracks"] = static_cast<double>(tracker.tracks().size());
  state.counters["detections"] = benchmark::Counter(detections, benchmark::Counter::kAvgIterations);
}

// ---------------------------------------------------------------------------------------------
// A greenhouse row: the world model is built by driving the camera along the row, 2 cm per
// frame, until it holds the wanted number of confirmed tracks; the frames timed are the next 64
// frames of the drive, replayed from a copy of that tracker (so the world model does not grow
// while timing).

struct RowWorld {
  std::unique_ptr<Tracker3d> tracker;
  std::vector<std::vector<Detection3d>> frames;
  double stamp = 0;
  double detections = 0;  ///< per timed frame
};

constexpr std::size_t kTimedFrames = 64;

RowWorld& row_world(std::int64_t which, std::int64_t tracks, std::int64_t detections, bool index) {
  static std::map<std::tuple<std::int64_t, std::int64_t, std::int64_t, bool>, RowWorld> cache;
  RowWorld& world = cache[{which, tracks, detections, index}];
  if (world.tracker) return world;
  const double length = static_cast<double>(tracks) / 150.0 + 4.0;
  agrimot::bench::Row row(length, 11);
  const double window = static_cast<double>(detections) / (row.density() * 0.9 * 1.02);
  TrackerConfig config = preset(which);
  config.spatial_index = index;
  world.tracker = std::make_unique<Tracker3d>(config);
  FrameResult result;
  double x = -window / 2;
  while (world.tracker->confirmed_count() < static_cast<std::size_t>(tracks)) {
    world.tracker->step(row.frame(x, window), world.stamp += kFramePeriod, result);
    x += kCameraStep;
  }
  for (std::size_t k = 0; k < kTimedFrames; ++k) {
    world.frames.push_back(row.frame(x, window));
    world.detections += static_cast<double>(world.frames.back().size()) / kTimedFrames;
    x += kCameraStep;
  }
  return world;
}

void step_row(benchmark::State& state, bool index) {
  const std::int64_t which = state.range(0);
  RowWorld& world = row_world(which, state.range(1), state.range(2), index);
  Tracker3d tracker = *world.tracker;
  FrameResult result;
  std::size_t k = 0;
  for (auto _ : state) {
    if (k == kTimedFrames) {
      state.PauseTiming();
      tracker = *world.tracker;
      k = 0;
      state.ResumeTiming();
    }
    timed_step(tracker, world.frames[k], world.stamp + kFramePeriod * static_cast<double>(k + 1),
               result);
    ++k;
  }
  state.SetLabel(preset_name(which));
  state.counters["tracks"] = static_cast<double>(world.tracker->tracks().size());
  state.counters["detections"] = world.detections;
}

void BM_StepRow(benchmark::State& state) { step_row(state, true); }
void BM_StepRowAllPairs(benchmark::State& state) { step_row(state, false); }

}  // namespace

BENCHMARK(BM_CostMatrix)
    ->ArgNames({"cost", "n"})
    ->ArgsProduct({{0, 1}, {15, 40, 200}})
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_StepPlant)->ArgName("preset")->DenseRange(0, 1)->Unit(benchmark::kMicrosecond);
// Growth with the world model (200 detections per frame) and with the detections (10,000 tracks).
BENCHMARK(BM_StepRow)
    ->ArgNames({"preset", "tracks", "detections"})
    ->ArgsProduct({{0, 1}, {1000, 3000, 10000, 30000, 100000}, {200}})
    ->ArgsProduct({{0, 1}, {10000}, {50, 100, 400}})
    ->Unit(benchmark::kMicrosecond);
// Every track costed against every detection (TrackerConfig::spatial_index = false).
BENCHMARK(BM_StepRowAllPairs)
    ->ArgNames({"preset", "tracks", "detections"})
    ->ArgsProduct({{0, 1}, {1000, 3000}, {200}})
    ->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
