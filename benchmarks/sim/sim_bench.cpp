// The simulated greenhouse's cost per frame: rendering (renderer.hpp), the camera's noisy cloud
// (depth_noise.hpp) and a whole simulated frame (SimulatedSequence::frame: render, cloud,
// visibility, calibrated detector). Each iteration covers the same ten frames of the default
// simulation (seed 1, plant 1), one per level of the path and each at another viewpoint, so that
// near and far, low and high views weigh alike; times are per ten frames.
#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include <agrimot/sim/simulated_sequence.hpp>

namespace {

using agrimot::sim::RenderedView;
using agrimot::sim::SimulatedSequence;
using agrimot::sim::SimulationConfig;

const SimulatedSequence& default_sequence() {
  static const SimulatedSequence sequence{SimulationConfig{}};
  return sequence;
}

/// Frames 1, 12, 23, …, 100 of the path: level h at viewpoint h.
std::vector<std::size_t> diagonal_frames() {
  std::vector<std::size_t> out;
  for (std::size_t k = 0; k < 100; k += 11) out.push_back(k);
  return out;
}

void BM_RenderTenFrames(benchmark::State& state) {
  const SimulatedSequence& sequence = default_sequence();
  const SimulationConfig config;
  const std::vector<std::size_t> frames = diagonal_frames();
  for (auto _ : state) {
    for (const std::size_t k : frames) {
      const RenderedView view = agrimot::sim::render(sequence.greenhouse().scene, config.camera,
                                                     sequence.sequence().frames[k].T_rob_cam);
      benchmark::DoNotOptimize(view.depth.data());
    }
  }
  const auto& scene = sequence.greenhouse().scene;
  state.counters["primitives"] =
      static_cast<double>(scene.fruits.size() + scene.leaflets.size() + scene.stems.size() + 1);
  state.counters["pixels"] = static_cast<double>(config.camera.width * config.camera.height);
}
BENCHMARK(BM_RenderTenFrames)->Unit(benchmark::kMillisecond);

void BM_NoisyCloudTenFrames(benchmark::State& state) {
  const SimulatedSequence& sequence = default_sequence();
  const SimulationConfig config;
  std::vector<RenderedView> views;
  for (const std::size_t k : diagonal_frames()) {
    views.push_back(agrimot::sim::render(sequence.greenhouse().scene, config.camera,
                                         sequence.sequence().frames[k].T_rob_cam));
  }
  for (auto _ : state) {
    agrimot::sim::detail::Random rng(1);
    for (const RenderedView& view : views) {
      const agrimot::PointCloudf cloud =
          agrimot::sim::noisy_cloud(view, config.camera, config.max_range, config.sensor, 0.5, rng);
      benchmark::DoNotOptimize(cloud.data());
    }
  }
}
BENCHMARK(BM_NoisyCloudTenFrames)->Unit(benchmark::kMillisecond);

void BM_SimulatedTenFrames(benchmark::State& state) {
  const SimulatedSequence& sequence = default_sequence();
  const std::vector<std::size_t> frames = diagonal_frames();
  for (auto _ : state) {
    for (const std::size_t k : frames) {
      const agrimot::FrameRecord record = sequence.frame(k);
      benchmark::DoNotOptimize(record.cloud.data());
    }
  }
}
BENCHMARK(BM_SimulatedTenFrames)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
