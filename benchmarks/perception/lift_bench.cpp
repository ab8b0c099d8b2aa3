// Algorithm 1 (lift) per frame: frames of the default simulated greenhouse (960 × 540, the
// calibrated detector's detections) under both presets, and disc masks drawn on the real
// 3840 × 2160 depth image of a tomato plant in tests/data (its colour intrinsics), 20 of them
// sized like tomatoes of 2–4 cm radius at the depth they are drawn at, and, for the scaling
// plot, fixed-size discs in varying numbers. Each case reports the masked points (points) and
// the detections per frame.

#include <agrimot/perception/lift.hpp>
#include <agrimot/sim/simulated_sequence.hpp>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <random>
#include <vector>

#ifdef AGRIMOT_BENCH_REAL_DEPTH
#include <agrimot/l515/deproject.hpp>
#include <agrimot/l515/intrinsics_json.hpp>
#include <agrimot/opencv/depth_mat.hpp>
#endif

namespace {

using agrimot::Detection2d;
using agrimot::LiftConfig;

LiftConfig preset(long p) { return p == 0 ? LiftConfig::paper() : LiftConfig::recommended(); }

/// Masked pixels of a frame's detections.
std::size_t masked_pixels(const std::vector<Detection2d>& detections) {
  std::size_t n = 0;
  for (const Detection2d& d : detections) n += d.mask.count();
  return n;
}

struct GreenhouseFrame {
  agrimot::FrameRecord record;
  Eigen::Isometry3d T_rob_cam;
};

/// Plant 1 of the default greenhouse, the middle viewpoint of each of its ten heights.
const std::vector<GreenhouseFrame>& greenhouse_frames() {
  static const std::vector<GreenhouseFrame> frames = [] {
    const agrimot::sim::SimulatedSequence seq{agrimot::sim::SimulationConfig{}};
    std::vector<GreenhouseFrame> out;
    for (std::size_t k = 5; k < seq.sequence().frames.size(); k += 10) {
      out.push_back({seq.frame(k), seq.sequence().frames[k].T_rob_cam});
    }
    return out;
  }();
  return frames;
}

// Args: preset (0 paper, 1 recommended). One frame per iteration, in turn.
void BM_LiftGreenhouse(benchmark::State& state) {
  const std::vector<GreenhouseFrame>& frames = greenhouse_frames();
  const LiftConfig config = preset(state.range(0));
  std::size_t points = 0;
  std::size_t detections = 0;
  for (const GreenhouseFrame& f : frames) {
    points += masked_pixels(f.record.detections);
    detections += f.record.detections.size();
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const GreenhouseFrame& f = frames[k];
    benchmark::DoNotOptimize(
        agrimot::lift(f.record.detections, f.record.cloud, f.T_rob_cam, config));
    k = (k + 1) % frames.size();
  }
  state.counters["points"] = static_cast<double>(points) / static_cast<double>(frames.size());
  state.counters["detections"] =
      static_cast<double>(detections) / static_cast<double>(frames.size());
}
BENCHMARK(BM_LiftGreenhouse)->ArgName("preset")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

#ifdef AGRIMOT_BENCH_REAL_DEPTH

struct RealDepth {
  agrimot::PointCloud<float> cloud;
  double fx = 0;
};

/// The WUR tomato plant's depth image (millimetres) deprojected with its colour intrinsics.
const RealDepth& real_depth() {
  static const RealDepth depth = [] {
    const std::string folder = AGRIMOT_BENCH_REAL_DEPTH;
    agrimot::l515::Intrinsics in = agrimot::l515::read_intrinsics_json(
        folder + "/oak-d-s2-poe_conf.json", "/color_int", agrimot::l515::ForeignDistortion::ignore);
    in.depth_scale = 0.001;
    const cv::Mat image = agrimot::opencv::read_depth_image(folder + "/A_1a111b40_depth.png");
    return RealDepth{agrimot::l515::deproject_depth(in, image.ptr<std::uint16_t>(), image.cols,
                                                    image.rows, image.step1()),
                     in.fx};
  }();
  return depth;
}

/// A detection whose mask is the disc of `radius` pixels around (row, col), cut to the frame.
Detection2d disc(const agrimot::PointCloud<float>& cloud, int row, int col, int radius) {
  const int x0 = std::max(0, col - radius);
  const int y0 = std::max(0, row - radius);
  const int x1 = std::min(cloud.width(), col + radius + 1);
  const int y1 = std::min(cloud.height(), row + radius + 1);
  Detection2d d;
  d.box = {static_cast<double>(x0), static_cast<double>(y0), static_cast<double>(x1 - x0),
           static_cast<double>(y1 - y0)};
  d.mask =
      agrimot::Mask(cloud.height(), cloud.width(), agrimot::Box<int>{x0, y0, x1 - x0, y1 - y0});
  for (int r = y0; r < y1; ++r) {
    for (int c = x0; c < x1; ++c) {
      if ((r - row) * (r - row) + (c - col) * (c - col) <= radius * radius) d.mask.set(r, c, true);
    }
  }
  return d;
}

/// `count` discs centred on plant pixels (depth below 1.2 m), seeded. radius_px > 0: that radius;
/// 0: the image radius of a tomato of 2–4 cm at the centre pixel's depth.
std::vector<Detection2d> discs(int count, int radius_px) {
  const RealDepth& depth = real_depth();
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<int> row_of(0, depth.cloud.height() - 1);
  std::uniform_int_distribution<int> col_of(0, depth.cloud.width() - 1);
  std::uniform_real_distribution<double> radius_of(0.02, 0.04);
  std::vector<Detection2d> out;
  while (static_cast<int>(out.size()) < count) {
    const int row = row_of(rng);
    const int col = col_of(rng);
    const double r = radius_of(rng);
    if (!depth.cloud.valid(row, col) || depth.cloud.point(row, col).z() > 1.2) continue;
    const int radius = radius_px > 0
                           ? radius_px
                           : static_cast<int>(depth.fx * r / depth.cloud.point(row, col).z());
    out.push_back(disc(depth.cloud, row, col, radius));
  }
  return out;
}

void lift_discs(benchmark::State& state, const std::vector<Detection2d>& detections) {
  const RealDepth& depth = real_depth();
  LiftConfig config = preset(state.range(0));
  config.roi = agrimot::Roid{};  // camera frame as robot frame: keep every detection
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  for (auto _ : state) {
    benchmark::DoNotOptimize(agrimot::lift(detections, depth.cloud, identity, config));
  }
  state.counters["points"] = static_cast<double>(masked_pixels(detections));
  state.counters["detections"] = static_cast<double>(detections.size());
}

// Args: preset. 20 tomato-sized discs.
void BM_LiftReal4K(benchmark::State& state) { lift_discs(state, discs(20, 0)); }
BENCHMARK(BM_LiftReal4K)->ArgName("preset")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

// Args: preset, discs, radius in pixels: time against masked points and against detections.
void BM_LiftScaling(benchmark::State& state) {
  lift_discs(state, discs(static_cast<int>(state.range(1)), static_cast<int>(state.range(2))));
}
BENCHMARK(BM_LiftScaling)
    ->ArgNames({"preset", "discs", "radius"})
    ->ArgsProduct({{0, 1}, {20}, {8, 16, 32, 64, 128}})
    ->ArgsProduct({{0, 1}, {1, 4, 16, 64}, {32}})
    ->Unit(benchmark::kMicrosecond);

#endif

}  // namespace
BENCHMARK_MAIN();
