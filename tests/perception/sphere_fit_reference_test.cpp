// fit_sphere against the plain point-by-point fit of reference_sphere_fit.hpp, on noisy caps with
// and without leaf points, under every combination of residual and RANSAC, and on degenerate
// point sets. Range-residual fits follow the reference's Levenberg–Marquardt path: the same
// statuses, inliers and iterations, the same spheres within 1e-9 m (float: 1e-5 m). Surface fits
// reach the minimum by Newton steps: against the reference given 2,000 iterations to converge,
// the same statuses and inliers, the same spheres within 1e-9 m (float: 1e-5 m), and in all
// fewer than half of the reference's iterations.

#include <cmath>
#include <cstdint>
#include <random>
#include <type_traits>
#include <vector>

#include <catch2/catch.hpp>

#include "agrimot/perception/lift.hpp"
#include "agrimot/perception/sphere_fit.hpp"
#include "reference_sphere_fit.hpp"
#include "synthetic_scene.hpp"

using agrimot::BasicSphereFit;
using agrimot::SphereFitOptions;
using agrimot::SphereResidual;
using agrimot::test::ReferenceSphereFit;
using Eigen::Vector3d;

namespace {

/// Iterations of the surface fits checked so far: fit_sphere's and the reference's.
struct IterationTally {
  long fast = 0;
  long plain = 0;
};

template <class Scalar>
void check_same(const std::vector<Eigen::Matrix<Scalar, 3, 1>>& pts, const SphereFitOptions& o,
                double tolerance, IterationTally& tally) {
  const bool surface = o.residual == SphereResidual::surface;
  SphereFitOptions converged = o;
  if (surface) converged.max_iterations = 2000;
  const BasicSphereFit<Scalar> fast = agrimot::fit_sphere(pts, o);
  const BasicSphereFit<Scalar> plain = ReferenceSphereFit<Scalar>(pts, converged).fit();
  REQUIRE(fast.status == plain.status);
  CHECK(fast.inliers == plain.inliers);
  if (surface) {
    tally.fast += fast.iterations;
    tally.plain += plain.iterations;
  } else {
    CHECK(fast.iterations == plain.iterations);
  }
  CHECK((fast.center - plain.center).norm() <= tolerance);
  CHECK(std::abs(fast.radius - plain.radius) <= tolerance);
  CHECK(std::abs(fast.rms - plain.rms) <= tolerance);
  // The same JᵀJ at spheres within the tolerance: its inverse agrees to its conditioning.
  const Scalar cov_scale = std::max(Scalar(1e-30), plain.center_cov.cwiseAbs().maxCoeff());
  const double cov_tolerance = std::is_same<Scalar, float>::value && surface ? 1e-2 : 1e-6;
  CHECK((fast.center_cov - plain.center_cov).cwiseAbs().maxCoeff() <= cov_tolerance * cov_scale);
}

/// Every combination of residual and RANSAC, RANSAC with the lift's radius bounds.
std::vector<SphereFitOptions> all_options() {
  std::vector<SphereFitOptions> out;
  for (const SphereResidual residual : {SphereResidual::surface, SphereResidual::range}) {
    for (const bool ransac : {false, true}) {
      SphereFitOptions o = agrimot::LiftConfig::recommended_fit(0.01, 0.05);
      o.residual = residual;
      o.ransac = ransac;
      out.push_back(o);
    }
  }
  return out;
}

/// A cap of a tomato (r 2–4 cm at 0.5–1.5 m), 20–400 points, range noise 0–6 mm, up to 30 %
/// leaf points 1–6 cm in front of it.
std::vector<Vector3d> random_cap(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0, 1);
  const double r = 0.02 + 0.02 * unit(rng);
  const Vector3d c = (0.5 + unit(rng)) * Vector3d(unit(rng) - 0.5, unit(rng) - 0.5, 2).normalized();
  const int n = 20 + static_cast<int>(380 * unit(rng));
  const double sigma = 0.006 * unit(rng);
  const double leaves = 0.3 * unit(rng);
  std::vector<Vector3d> pts = agrimot_test::sample_cap(c, r, 0.3 + 0.7 * unit(rng), n, sigma, rng);
  const int k = static_cast<int>(leaves * n);
  const std::vector<Vector3d> leaf =
      agrimot_test::sample_leaf(c, r, 1.5 * r, 0.01 + 0.05 * unit(rng), k, rng);
  for (std::size_t i = 0; i < leaf.size(); ++i) pts[3 * i % pts.size()] = leaf[i];
  return pts;
}

}  // namespace

TEST_CASE("fit_sphere equals the plain reference fit on noisy caps with and without leaves") {
  std::mt19937_64 rng(20261217);
  IterationTally tally;
  for (int trial = 0; trial < 40; ++trial) {
    const std::vector<Vector3d> pts = random_cap(rng);
    for (const SphereFitOptions& o : all_options()) {
      INFO("trial " << trial << ", " << pts.size() << " points, ransac " << o.ransac
                    << ", range residual " << (o.residual == SphereResidual::range));
      check_same(pts, o, 1e-9, tally);
    }
  }
  CHECK(2 * tally.fast < tally.plain);
}

TEST_CASE("fit_sphere of float points equals the plain reference fit in float") {
  std::mt19937_64 rng(7);
  IterationTally tally;
  for (int trial = 0; trial < 10; ++trial) {
    const std::vector<Vector3d> pts = random_cap(rng);
    std::vector<Eigen::Vector3f> ptsf;
    ptsf.reserve(pts.size());
    for (const Vector3d& p : pts) ptsf.push_back(p.cast<float>());
    for (const SphereFitOptions& o : all_options()) {
      INFO("trial " << trial << ", ransac " << o.ransac);
      check_same(ptsf, o, 1e-5, tally);
    }
  }
}

TEST_CASE("fit_sphere equals the plain reference fit on degenerate and tiny point sets") {
  const std::vector<std::vector<Vector3d>> sets = {
      {},
      {{0.1, 0, 1}, {0, 0.1, 1}, {0, 0, 1.1}},
      {{0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}, {0, 0, 1}},                 // one point
      {{0, 0, 1}, {0.01, 0, 1}, {0.02, 0, 1}, {0.03, 0, 1}, {0.04, 0, 1}},     // a line
      {{0, 0, 1}, {0.01, 0, 1}, {0, 0.01, 1}, {0.01, 0.01, 1}, {0.02, 0, 1}},  // a plane
      {{0.03, 0, 1}, {-0.03, 0, 1}, {0, 0.03, 1}, {0, 0, 0.97}},               // 4: exact
  };
  IterationTally tally;
  for (std::size_t k = 0; k < sets.size(); ++k) {
    for (const SphereFitOptions& o : all_options()) {
      INFO("set " << k << ", ransac " << o.ransac);
      check_same(sets[k], o, 1e-9, tally);
    }
  }
}
