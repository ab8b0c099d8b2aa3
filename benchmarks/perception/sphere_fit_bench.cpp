// Sphere fits on synthetic visible caps (caps.hpp): the recommended fit (RANSAC, then range
// residuals) on 2,000 points with 15 % leaf points and on 500 clean points, and the paper's
// least-squares fit on the 2,000. Each case reports the mean distance of the fitted centre to
// the true one over its 200 caps (centre_error_mm), computed once outside the timed loop.

#include <agrimot/perception/lift.hpp>
#include <agrimot/perception/sphere_fit.hpp>

#include <benchmark/benchmark.h>

#include <cstddef>
#include <vector>

#include "caps.hpp"

namespace {

using agrimot::bench::Cap;

agrimot::SphereFitOptions options(int preset) {
  return preset == 0 ? agrimot::LiftConfig::paper().fit : agrimot::LiftConfig::recommended().fit;
}

// Args: preset (0 paper, 1 recommended), points per cap, leaf points in percent (the caps of
// agrimot::bench::benchmark_caps: 2,000 with 15 %, or 500 with none).
void BM_SphereFit(benchmark::State& state) {
  const std::vector<Cap>& set = agrimot::bench::benchmark_caps(state.range(1));
  const agrimot::SphereFitOptions o = options(static_cast<int>(state.range(0)));
  double error = 0;
  for (const Cap& cap : set) {
    const agrimot::SphereFit fit = agrimot::fit_sphere(cap.points, o);
    error += fit.ok() ? (fit.center - cap.center).norm() : 1.0;
  }
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(agrimot::fit_sphere(set[k].points, o));
    k = (k + 1) % set.size();
  }
  state.counters["centre_error_mm"] = 1000 * error / static_cast<double>(set.size());
}

}  // namespace

BENCHMARK(BM_SphereFit)
    ->ArgNames({"preset", "points", "leaves"})
    ->Args({1, 2000, 15})
    ->Args({1, 500, 0})
    ->Args({0, 2000, 15})
    ->Args({0, 500, 0})
    ->Unit(benchmark::kMicrosecond);
