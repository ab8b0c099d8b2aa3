// Speed goal: evaluating 1,000 frames x 50 objects (HOTA + CLEAR-MOT + identity), parsing of both
// MOTChallenge files included, takes at most 1 s.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "agrimot/eval/hota.hpp"
#include "agrimot/eval/mot_metrics.hpp"
#include "agrimot/io/mot_txt.hpp"

namespace {

using agrimot::io::MotRecord;

/// A synthetic scene: `objects` boxes drifting slowly over `frames` frames, and a tracker that
/// misses 5 % of them, jitters the rest by a few pixels, switches an id now and then and adds a
/// few false positives per frame.
struct Scene {
  std::vector<MotRecord> gt;
  std::vector<MotRecord> tracker;
};

Scene make_scene(std::size_t frames, int objects) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> jitter(0.0, 2.0);
  Scene s;
  std::vector<std::int64_t> track_of(static_cast<std::size_t>(objects));
  for (int o = 0; o < objects; ++o) track_of[static_cast<std::size_t>(o)] = o + 1;
  std::int64_t next_track = objects + 1;
  for (std::size_t t = 1; t <= frames; ++t) {
    for (int o = 0; o < objects; ++o) {
      const double x = 60.0 * (o % 10) + 0.05 * static_cast<double>(t);
      const double y = 80.0 * (o / 10) + 0.02 * static_cast<double>(t);
      s.gt.push_back({t, o + 1, {x, y, 40, 50}, 1, -1, -1, -1});
      if (unit(rng) < 0.05) continue;
      if (unit(rng) < 0.002) track_of[static_cast<std::size_t>(o)] = next_track++;
      s.tracker.push_back({t,
                           track_of[static_cast<std::size_t>(o)],
                           {x + jitter(rng), y + jitter(rng), 40 + jitter(rng), 50 + jitter(rng)},
                           0.9,
                           -1,
                           -1,
                           -1});
    }
    for (int k = 0; k < 3; ++k) {
      s.tracker.push_back(
          {t, 100000 + k, {900 * unit(rng), 600 * unit(rng), 40, 50}, 0.3, -1, -1, -1});
    }
  }
  return s;
}

struct SceneFiles {
  std::string gt;
  std::string tracker;
};

const SceneFiles& scene_files() {
  static const SceneFiles files = [] {
    const Scene s = make_scene(1000, 50);
    const auto dir = std::filesystem::temp_directory_path();
    SceneFiles f{(dir / "agrimot_eval_bench_gt.txt").string(),
                 (dir / "agrimot_eval_bench_tracker.txt").string()};
    agrimot::io::write_mot_txt(f.gt, s.gt);
    agrimot::io::write_mot_txt(f.tracker, s.tracker);
    return f;
  }();
  return files;
}

void BM_ParseAndEvaluate(benchmark::State& state) {
  const SceneFiles& f = scene_files();
  for (auto _ : state) {
    const agrimot::MotResult r =
        agrimot::evaluate_mot(agrimot::io::read_mot_sequence(f.gt, f.tracker));
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ParseAndEvaluate)->Unit(benchmark::kMillisecond);

void BM_Parse(benchmark::State& state) {
  const SceneFiles& f = scene_files();
  for (auto _ : state) {
    const agrimot::MotSequence seq = agrimot::io::read_mot_sequence(f.gt, f.tracker);
    benchmark::DoNotOptimize(seq);
  }
}
BENCHMARK(BM_Parse)->Unit(benchmark::kMillisecond);

void BM_Hota(benchmark::State& state) {
  const SceneFiles& f = scene_files();
  const agrimot::MotSequence seq = agrimot::io::read_mot_sequence(f.gt, f.tracker);
  for (auto _ : state) benchmark::DoNotOptimize(agrimot::evaluate_hota(seq));
}
BENCHMARK(BM_Hota)->Unit(benchmark::kMillisecond);

void BM_Clear(benchmark::State& state) {
  const SceneFiles& f = scene_files();
  const agrimot::MotSequence seq = agrimot::io::read_mot_sequence(f.gt, f.tracker);
  for (auto _ : state) benchmark::DoNotOptimize(agrimot::evaluate_clear(seq));
}
BENCHMARK(BM_Clear)->Unit(benchmark::kMillisecond);

void BM_Identity(benchmark::State& state) {
  const SceneFiles& f = scene_files();
  const agrimot::MotSequence seq = agrimot::io::read_mot_sequence(f.gt, f.tracker);
  for (auto _ : state) benchmark::DoNotOptimize(agrimot::evaluate_identity(seq));
}
BENCHMARK(BM_Identity)->Unit(benchmark::kMillisecond);

// The height-step loop: HOTA of frames 1 ... 100 s for ten steps, on one parsed sequence.
void BM_HotaTenPrefixes(benchmark::State& state) {
  const SceneFiles& f = scene_files();
  const agrimot::MotSequence seq = agrimot::io::read_mot_sequence(f.gt, f.tracker);
  for (auto _ : state) {
    for (std::size_t step = 1; step <= 10; ++step) {
      benchmark::DoNotOptimize(agrimot::evaluate_hota(seq, agrimot::FrameRange::first(100 * step)));
    }
  }
}
BENCHMARK(BM_HotaTenPrefixes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
