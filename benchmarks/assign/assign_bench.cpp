// Timings of solve_assignment on dense uniform-random matrices, two rectangular shapes and gated
// fruit scenes, dense and sparse.
//
//   assign_bench [benchmark flags]       run the benchmarks
//   assign_bench --dump_dir=DIR          write every case's matrices to DIR/<case>.bin and exit
//
// A dump file holds int64 instances, rows, cols, then each instance's row-major float64 matrix
// (+inf = forbidden), then our total_cost of each instance. benchmarks/peers/scipy_lsa.py reads
// these files, so SciPy solves bit-identical matrices.

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "agrimot/assign/solve_assignment.hpp"

namespace {

using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One benchmark case: several instances of one shape, solved one after another per iteration.
/// Instances are made on first use, so a filtered run builds only what it times.
struct Case {
  std::string name;
  std::function<std::vector<Matrix>()> make;
  std::vector<Matrix> instances;

  const std::vector<Matrix>& get() {
    if (instances.empty()) instances = make();
    return instances;
  }
};

/// Uniform [0, 1) costs from a 53-bit draw of mt19937_64, seeded by the shape.
Case uniform_case(const std::string& name, int rows, int cols, int count) {
  return {name,
          [=] {
            std::mt19937_64 rng(static_cast<std::uint64_t>(rows) * 100003u +
                                static_cast<std::uint64_t>(cols));
            std::vector<Matrix> instances;
            instances.reserve(static_cast<std::size_t>(count));
            for (int k = 0; k < count; ++k) {
              Matrix m(rows, cols);
              for (Eigen::Index i = 0; i < m.size(); ++i) {
                m.data()[i] = static_cast<double>(rng() >> 11) * 0x1.0p-53;
              }
              instances.push_back(std::move(m));
            }
            return instances;
          },
          {}};
}

/// n fruits uniform in a 0.4 x 0.4 x 1.5 m volume, detections = fruits + N(0, (1 cm)^2) per axis
/// in shuffled order; cost = squared Mahalanobis distance with sigma = 1 cm, +inf above 7.81
/// (the chi-square 95 % quantile for 3 degrees of freedom).
Matrix gated_scene(int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.01);
  const Eigen::Array3d extent(0.4, 0.4, 1.5);
  std::vector<Eigen::Array3d> fruits(static_cast<std::size_t>(n));
  std::vector<Eigen::Array3d> detections(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    fruits[i] = Eigen::Array3d(unit(rng), unit(rng), unit(rng)) * extent;
    detections[i] = fruits[i] + Eigen::Array3d(noise(rng), noise(rng), noise(rng));
  }
  std::shuffle(detections.begin(), detections.end(), rng);
  Matrix m(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double d2 = (fruits[i] - detections[j]).square().sum() / (0.01 * 0.01);
      m(i, j) = d2 > 7.81 ? std::numeric_limits<double>::infinity() : d2;
    }
  }
  return m;
}

Case gated_case(int n, int count) {
  return {"gated/" + std::to_string(n),
          [=] {
            std::vector<Matrix> instances;
            instances.reserve(static_cast<std::size_t>(count));
            for (int k = 0; k < count; ++k) {
              instances.push_back(gated_scene(
                  n, 1000u * static_cast<std::uint64_t>(n) + static_cast<std::uint64_t>(k)));
            }
            return instances;
          },
          {}};
}

agrimot::SparseCost to_sparse(const Matrix& m) {
  agrimot::SparseCost s{static_cast<int>(m.rows()), static_cast<int>(m.cols()), {}};
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.cols(); ++j) {
      if (m(i, j) < std::numeric_limits<double>::infinity()) s.entries.push_back({i, j, m(i, j)});
    }
  }
  return s;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (int n = 8; n <= 2048; n *= 2) {
    const int count = std::max(3, std::min(64, 2048 / n));
    cases.push_back(uniform_case("dense/" + std::to_string(n), n, n, count));
  }
  cases.push_back(uniform_case("rect/100x300", 100, 300, 16));
  cases.push_back(uniform_case("rect/300x100", 300, 100, 16));
  cases.push_back(gated_case(100, 16));
  cases.push_back(gated_case(1000, 3));
  cases.push_back(gated_case(5000, 1));
  return cases;
}

void solve_dense(benchmark::State& state, Case* c) {
  const std::vector<Matrix>& instances = c->get();
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores)
    for (const Matrix& m : instances) benchmark::DoNotOptimize(agrimot::solve_assignment(m));
  }
  state.counters["instances"] = static_cast<double>(instances.size());
}

void solve_sparse(benchmark::State& state, Case* c) {
  static std::map<const Case*, std::vector<agrimot::SparseCost>> cache;
  std::vector<agrimot::SparseCost>& instances = cache[c];
  if (instances.empty()) {
    for (const Matrix& m : c->get()) instances.push_back(to_sparse(m));
  }
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores)
    for (const auto& s : instances) benchmark::DoNotOptimize(agrimot::solve_assignment(s));
  }
  state.counters["instances"] = static_cast<double>(instances.size());
}

void write_dump(const std::string& dir, Case& c) {
  std::string file = c.name;
  std::replace(file.begin(), file.end(), '/', '_');
  const std::string path = dir + "/" + file + ".bin";
  std::FILE* out = std::fopen(path.c_str(), "wb");
  if (out == nullptr) {
    std::fprintf(stderr, "cannot write %s\n", path.c_str());
    std::exit(1);
  }
  const std::vector<Matrix>& instances = c.get();
  const std::int64_t header[3] = {static_cast<std::int64_t>(instances.size()),
                                  instances.front().rows(), instances.front().cols()};
  std::fwrite(header, sizeof(header), 1, out);
  std::vector<double> totals;
  for (const Matrix& m : instances) {
    std::fwrite(m.data(), sizeof(double), static_cast<std::size_t>(m.size()), out);
    totals.push_back(agrimot::solve_assignment(m).total_cost);
  }
  std::fwrite(totals.data(), sizeof(double), totals.size(), out);
  std::fclose(out);
  c.instances.clear();
  c.instances.shrink_to_fit();
}

}  // namespace

int main(int argc, char** argv) {
  static std::vector<Case> cases = all_cases();
  for (int a = 1; a < argc; ++a) {
    if (std::strncmp(argv[a], "--dump_dir=", 11) == 0) {
      for (Case& c : cases) write_dump(argv[a] + 11, c);
      return 0;
    }
  }
  for (Case& c : cases) {
    benchmark::RegisterBenchmark(c.name.c_str(), solve_dense, &c)->Unit(benchmark::kMicrosecond);
    if (c.name.rfind("gated/", 0) == 0) {
      benchmark::RegisterBenchmark(("sparse_" + c.name).c_str(), solve_sparse, &c)
          ->Unit(benchmark::kMicrosecond);
    }
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
