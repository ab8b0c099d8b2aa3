// The spatial index's test of one track against many detections at once: each bit of the mask
// against the test written out for one pair, with the same rounding, at and next to its boundary.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include <agrimot/track/detail/probe_columns.hpp>

namespace {

template <class Scalar>
struct Probe {
  Eigen::Matrix<Scalar, 3, 1> mean;
  Scalar reach;
  int label;
};

/// The test of one pair, as the index documents it.
template <class Scalar>
bool passes(const Probe<Scalar>& p, const Eigen::Matrix<Scalar, 3, 1>& m, int label, Scalar reach) {
  const Scalar dx = p.mean.x() - m.x();
  const Scalar dy = p.mean.y() - m.y();
  const Scalar dz = p.mean.z() - m.z();
  return p.label == label && dx * dx + dy * dy + dz * dz <= reach + p.reach;
}

template <class Scalar>
void check_random_scenes(std::uint64_t seed) {
  using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Scalar> u(-1, 1);
  std::uniform_int_distribution<int> label_of(0, 2);
  agrimot::detail::ProbeColumns<Scalar> columns;
  int passed = 0;
  int failed = 0;
  for (int scene = 0; scene < 300; ++scene) {
    const std::size_t n = static_cast<std::size_t>(scene % 140);
    const Vector3 m(u(rng), u(rng), u(rng));
    const int label = label_of(rng);
    const Scalar reach = Scalar(0.5) * (u(rng) + 1);
    std::vector<Probe<Scalar>> probes(n);
    columns.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      Probe<Scalar>& p = probes[k];
      p.mean = Vector3(u(rng), u(rng), u(rng));
      p.label = label_of(rng) == 0 ? label + 1 : label;
      p.reach = Scalar(0.1) * (u(rng) + 1);
      const Vector3 d = p.mean - m;
      const Scalar d2 = d.x() * d.x() + d.y() * d.y() + d.z() * d.z();
      // Every fifth probe sits on the boundary of the test, every fifth just outside it.
      if (k % 5 == 1) p.reach = d2 - reach;
      if (k % 5 == 2) p.reach = std::nextafter(d2 - reach, -reach - 1);
      columns.set(k, p.mean, p.reach, p.label);
    }
    for (std::size_t first = 0; first < n; first += 64) {
      const std::size_t count = std::min<std::size_t>(64, n - first);
      const std::uint64_t mask = columns.passing(first, count, m, label, reach);
      for (std::size_t i = 0; i < 64; ++i) {
        const bool expected = i < count && passes(probes[first + i], m, label, reach);
        CAPTURE(scene, first, i, count);
        REQUIRE(((mask >> i) & 1U) == static_cast<std::uint64_t>(expected));
        if (i < count) (expected ? passed : failed) += 1;
      }
    }
  }
  // Both outcomes are well represented, so the comparison above is not one-sided.
  CHECK(passed > 1000);
  CHECK(failed > 1000);
}

}  // namespace

TEST_CASE("ProbeColumns: each bit is the test of its pair, double", "[track]") {
  check_random_scenes<double>(11);
}

TEST_CASE("ProbeColumns: each bit is the test of its pair, float", "[track]") {
  check_random_scenes<float>(12);
}

TEST_CASE("ProbeColumns: worked by hand", "[track]") {
  agrimot::detail::ProbeColumns<double> columns;
  columns.resize(3);
  // From the track at the origin, reach 1: at distance² 1 + 0 (passes with reach 0), at
  // distance² 4 with reach 3 (4 <= 1 + 3 passes), and the first probe again under label 1.
  columns.set(0, Eigen::Vector3d(1, 0, 0), 0, 0);
  columns.set(1, Eigen::Vector3d(0, 0, -2), 3, 0);
  columns.set(2, Eigen::Vector3d(1, 0, 0), 0, 1);
  CHECK(columns.passing(0, 3, Eigen::Vector3d::Zero(), 0, 1.0) == 0b011U);
  CHECK(columns.passing(0, 3, Eigen::Vector3d::Zero(), 1, 1.0) == 0b100U);
  CHECK(columns.passing(0, 3, Eigen::Vector3d::Zero(), 0, 0.5) == 0b000U);
  CHECK(columns.passing(1, 2, Eigen::Vector3d::Zero(), 0, 1.0) == 0b01U);
  CHECK(columns.passing(0, 0, Eigen::Vector3d::Zero(), 0, 1.0) == 0U);
}
