#include "agrimot/perception/sphere_fit.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include "synthetic_scene.hpp"

using agrimot::fit_sphere;
using agrimot::SphereFit;
using agrimot::SphereFitOptions;
using agrimot::SphereFitStatus;
using agrimot_test::sample_cap;
using agrimot_test::sample_leaf;
using Eigen::Vector3d;

namespace {

/// A sphere of radius r seen at distance `range` in a direction off the optical axis.
Vector3d centre_at(double range) { return range * Vector3d(0.1, -0.05, 1).normalized(); }

bool finite_result(const SphereFit& f) {
  return f.center.allFinite() && std::isfinite(f.radius) && std::isfinite(f.rms) &&
         f.center_cov.allFinite();
}

/// Points a 960 × 540, 70° camera (focal length 685 px, the paper's colour frames) has on the
/// given fraction of a sphere's visible cap, capped at 1000 to keep the test quick.
int pixels_on_cap(double r, double range, double fraction) {
  const double radius_px = r * 685 / range;
  return static_cast<int>(std::min(1000.0, fraction * agrimot_test::pi * radius_px * radius_px));
}

/// Largest and root-mean-square centre error and largest radius error over the grid
/// r × range × visible fraction at one noise level, leaf points making up `outlier_share`.
struct GridError {
  double centre = 0;
  double radius = 0;
  double centre_rms = 0;
};

GridError cap_grid_error(double sigma, const std::vector<double>& fractions,
                         const SphereFitOptions& options, double outlier_share = 0,
                         agrimot_test::Noise noise = agrimot_test::Noise::along_ray) {
  std::mt19937_64 rng(20240611);
  GridError worst;
  int cells = 0;
  for (double r : {0.015, 0.025, 0.04}) {
    for (double range : {0.25, 0.4, 0.6}) {
      for (double fraction : fractions) {
        const Vector3d c = centre_at(range);
        const int n = pixels_on_cap(r, range, fraction);
        std::vector<Vector3d> pts = sample_cap(c, r, fraction, n, sigma, rng, noise);
        const int n_leaf = static_cast<int>(std::lround(outlier_share / (1 - outlier_share) * n));
        for (const Vector3d& p : sample_leaf(c, r, r, 0.01, n_leaf, rng)) pts.push_back(p);
        const SphereFit fit = fit_sphere(pts, options);
        REQUIRE(fit.ok());
        const double e = (fit.center - c).norm();
        worst.centre = std::max(worst.centre, e);
        worst.radius = std::max(worst.radius, std::abs(fit.radius - r));
        worst.centre_rms += e * e;
        ++cells;
      }
    }
  }
  worst.centre_rms = std::sqrt(worst.centre_rms / cells);
  return worst;
}

const std::vector<double> all_caps = {0.3, 0.45, 0.6, 0.8, 1.0};

SphereFitOptions range_options() {
  SphereFitOptions o;
  o.residual = agrimot::SphereResidual::range;
  return o;
}

SphereFitOptions ransac_options() {
  SphereFitOptions o = range_options();
  o.ransac = true;
  o.inlier_threshold = 0.005;
  o.min_radius = 0.01;
  o.max_radius = 0.05;
  return o;
}

}  // namespace

TEST_CASE("fit_sphere: four points determine the sphere exactly", "[perception][sphere_fit]") {
  // Four non-coplanar points on the side of the sphere that faces the camera at the origin
  // (range residuals model that side): three on the circle z = c.z − 0.8 r, one at the pole.
  const Vector3d c(0.1, -0.2, 0.5);
  const double r = 0.03;
  const std::vector<Vector3d> pts = {c + r * Vector3d(0, 0, -1), c + r * Vector3d(0.6, 0, -0.8),
                                     c + r * Vector3d(0, 0.6, -0.8),
                                     c + r * Vector3d(-0.6, 0, -0.8)};
  for (const SphereFitOptions& o : {SphereFitOptions{}, range_options()}) {
    const SphereFit fit = fit_sphere(pts, o);
    REQUIRE(fit.ok());
    CHECK((fit.center - c).norm() < 1e-12);
    CHECK(fit.radius == Approx(r).margin(1e-12));
    CHECK(fit.rms < 1e-12);
    CHECK(fit.inliers == std::vector<std::size_t>{0, 1, 2, 3});
    CHECK(fit.center_cov.isZero());  // no residual degrees of freedom
  }
}

TEST_CASE("fit_sphere: noise-free caps give the sphere to rounding", "[perception][sphere_fit]") {
  std::mt19937_64 rng(7);
  const Vector3d c = centre_at(0.4);
  const auto pts = sample_cap(c, 0.02, 0.3, 200, 0, rng);
  for (const SphereFitOptions& o : {SphereFitOptions{}, range_options()}) {
    const SphereFit fit = fit_sphere(pts, o);
    REQUIRE(fit.ok());
    CHECK((fit.center - c).norm() < 1e-9);
    CHECK(fit.radius == Approx(0.02).margin(1e-9));
  }
}

TEST_CASE("fit_sphere: caps with <= 1 mm range noise within 2 mm", "[perception][sphere_fit]") {
  for (double sigma : {0.0005, 0.001}) {
    CAPTURE(sigma);
    const GridError e = cap_grid_error(sigma, all_caps, range_options());
    CHECK(e.centre < 0.002);
    CHECK(e.radius < 0.002);
  }
}

TEST_CASE("fit_sphere: caps with 2 mm range noise within 3 mm", "[perception][sphere_fit]") {
  const GridError e = cap_grid_error(0.002, all_caps, range_options());
  CHECK(e.centre < 0.003);
  CHECK(e.radius < 0.003);
}

TEST_CASE("fit_sphere: surface residuals with noise along the normal within 2 mm",
          "[perception][sphere_fit]") {
  const GridError e = cap_grid_error(0.001, {0.45, 0.6, 0.8, 1.0}, SphereFitOptions{}, 0,
                                     agrimot_test::Noise::along_normal);
  CHECK(e.centre < 0.002);
  CHECK(e.radius < 0.002);
}

TEST_CASE("fit_sphere: range residuals remove the surface fit's bias under range noise",
          "[perception][sphere_fit]") {
  // Range noise moves rim points sideways as well as off the surface; distances to the surface
  // turn that into a bias (centre toward the camera, radius too small) growing with σ² as the cap
  // shrinks. The range residual is the maximum-likelihood fit for this noise.
  const GridError surface = cap_grid_error(0.002, {0.3}, SphereFitOptions{});
  const GridError range = cap_grid_error(0.002, {0.3}, range_options());
  CHECK(surface.centre_rms > 0.003);
  CHECK(range.centre_rms < 0.0015);
}

TEST_CASE("fit_sphere: RANSAC keeps caps within 3 mm with 20% leaf points",
          "[perception][sphere_fit]") {
  const GridError e = cap_grid_error(0.001, all_caps, ransac_options(), 0.2);
  CHECK(e.centre < 0.003);
  CHECK(e.radius < 0.003);
}

TEST_CASE("fit_sphere: without RANSAC the leaf points pull the fit off",
          "[perception][sphere_fit]") {
  std::mt19937_64 rng(13);
  const Vector3d c = centre_at(0.4);
  std::vector<Vector3d> pts = sample_cap(c, 0.025, 0.6, 400, 0.001, rng);
  for (const Vector3d& p : sample_leaf(c, 0.025, 0.025, 0.01, 100, rng)) pts.push_back(p);
  const SphereFit plain = fit_sphere(pts, range_options());
  CHECK((!plain.ok() || (plain.center - c).norm() > 0.005));
  const SphereFit robust = fit_sphere(pts, ransac_options());
  REQUIRE(robust.ok());
  CHECK((robust.center - c).norm() < 0.003);
}

TEST_CASE("fit_sphere: RANSAC drops the leaf points as outliers", "[perception][sphere_fit]") {
  std::mt19937_64 rng(11);
  const Vector3d c = centre_at(0.35);
  std::vector<Vector3d> pts = sample_cap(c, 0.03, 0.8, 400, 0.0005, rng);
  for (const Vector3d& p : sample_leaf(c, 0.03, 0.03, 0.015, 100, rng)) pts.push_back(p);
  const SphereFit fit = fit_sphere(pts, ransac_options());
  REQUIRE(fit.ok());
  std::size_t leaf_inliers = 0;
  for (std::size_t i : fit.inliers) leaf_inliers += i >= 400 ? 1 : 0;
  // Leaf points lie 15 mm or more in front of the cap, far beyond the 5 mm threshold.
  CHECK(leaf_inliers == 0);
  CHECK(fit.inliers.size() >= 390);  // a 0.5 mm noise cap: |e| > 5 mm is a 10σ event
}

TEST_CASE("fit_sphere: RANSAC is deterministic for a seed", "[perception][sphere_fit]") {
  std::mt19937_64 rng(3);
  const Vector3d c = centre_at(0.3);
  std::vector<Vector3d> pts = sample_cap(c, 0.025, 0.6, 300, 0.001, rng);
  for (const Vector3d& p : sample_leaf(c, 0.025, 0.03, 0.01, 75, rng)) pts.push_back(p);
  SphereFitOptions o = ransac_options();
  o.seed = 99;
  const SphereFit a = fit_sphere(pts, o);
  const SphereFit b = fit_sphere(pts, o);
  REQUIRE(a.ok());
  CHECK(a.center == b.center);
  CHECK(a.radius == b.radius);
  CHECK(a.inliers == b.inliers);
  o.seed = 100;
  const SphereFit other = fit_sphere(pts, o);
  REQUIRE(other.ok());
  CHECK((other.center - c).norm() < 0.003);
}

TEST_CASE("fit_sphere: centre covariance matches the spread over repeated caps",
          "[perception][sphere_fit]") {
  // Brute force: the empirical covariance of the fitted centre over many independent noisy caps
  // against the mean covariance the fits report, for each residual under the noise it models.
  struct Case {
    SphereFitOptions options;
    agrimot_test::Noise noise;
  };
  for (const Case& k : {Case{SphereFitOptions{}, agrimot_test::Noise::along_normal},
                        Case{range_options(), agrimot_test::Noise::along_ray}}) {
    std::mt19937_64 rng(5);
    const Vector3d c(0, 0, 0.4);
    const int trials = 250;
    std::vector<Vector3d> centres;
    Eigen::Matrix3d reported = Eigen::Matrix3d::Zero();
    for (int t = 0; t < trials; ++t) {
      const auto pts = sample_cap(c, 0.03, 0.5, 150, 0.001, rng, k.noise);
      const SphereFit fit = fit_sphere(pts, k.options);
      REQUIRE(fit.ok());
      centres.push_back(fit.center);
      reported += fit.center_cov / trials;
    }
    Vector3d mean = Vector3d::Zero();
    for (const Vector3d& x : centres) mean += x / trials;
    Eigen::Matrix3d empirical = Eigen::Matrix3d::Zero();
    for (const Vector3d& x : centres) {
      empirical += (x - mean) * (x - mean).transpose() / (trials - 1);
    }
    // The sampling error of a variance from 250 trials is √(2/249) = 9%.
    CHECK(reported(2, 2) / empirical(2, 2) == Approx(1).margin(0.3));
    CHECK(reported(0, 0) / empirical(0, 0) == Approx(1).margin(0.3));
    CHECK(reported(2, 2) > 3 * reported(0, 0));  // a cap pins the centre worst along the ray
  }
}

TEST_CASE("fit_sphere: defined results for too few and degenerate points",
          "[perception][sphere_fit]") {
  SECTION("no points") {
    const SphereFit fit = fit_sphere({});
    CHECK(fit.status == SphereFitStatus::too_few_points);
    CHECK(fit.center.isZero());
    CHECK(fit.radius == 0);
    CHECK(fit.inliers.empty());
  }
  SECTION("three points") {
    const SphereFit fit = fit_sphere({Vector3d(0, 0, 1), Vector3d(1, 0, 1), Vector3d(0, 1, 1)});
    CHECK(fit.status == SphereFitStatus::too_few_points);
    CHECK((fit.center - Vector3d(1.0 / 3, 1.0 / 3, 1)).norm() < 1e-15);
    CHECK(fit.radius == 0);
  }
  SECTION("points on a circle are coplanar") {
    std::vector<Vector3d> pts;
    for (int k = 0; k < 12; ++k) {
      const double phi = 2 * agrimot_test::pi * k / 12;
      pts.emplace_back(0.1 + 0.03 * std::cos(phi), -0.2 + 0.03 * std::sin(phi), 0.5);
    }
    const SphereFit fit = fit_sphere(pts);
    CHECK(fit.status == SphereFitStatus::coplanar);
    CHECK(finite_result(fit));
    CHECK(fit.radius == 0);
  }
  SECTION("points on a line are collinear") {
    std::vector<Vector3d> pts(10);
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const double s = static_cast<double>(k);
      pts[k] = Vector3d(0.01 * s, 0.02 * s, 0.4 + 0.01 * s);
    }
    const SphereFit fit = fit_sphere(pts);
    CHECK(fit.status == SphereFitStatus::collinear);
    CHECK(finite_result(fit));
  }
  SECTION("coincident points are collinear") {
    const SphereFit fit = fit_sphere(std::vector<Vector3d>(6, Vector3d(0.1, 0.2, 0.3)));
    CHECK(fit.status == SphereFitStatus::collinear);
    CHECK((fit.center - Vector3d(0.1, 0.2, 0.3)).norm() < 1e-15);
  }
  SECTION("RANSAC with no candidate in the radius bounds") {
    std::mt19937_64 rng(2);
    const auto pts = sample_cap(centre_at(0.4), 0.08, 0.7, 100, 0, rng);
    const SphereFit fit = fit_sphere(pts, ransac_options());  // bounds 1..5 cm, sphere 8 cm
    CHECK(fit.status == SphereFitStatus::no_consensus);
    CHECK(finite_result(fit));
    CHECK(fit.inliers.empty());
  }
}

TEST_CASE("fit_sphere: bad input throws InvalidArgument", "[perception][sphere_fit]") {
  std::vector<Vector3d> pts(5, Vector3d(0, 0, 1));
  pts[0] = Vector3d(1, 0, 1);
  pts[1] = Vector3d(0, 1, 1);
  pts[2] = Vector3d(0, 0, 2);
  pts[3].z() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(fit_sphere(pts), agrimot::InvalidArgument);
  pts[3].z() = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(fit_sphere(pts), agrimot::InvalidArgument);
  pts[3].z() = 1.5;
  SphereFitOptions o = ransac_options();
  o.inlier_threshold = 0;
  CHECK_THROWS_AS(fit_sphere(pts, o), agrimot::InvalidArgument);
  o = ransac_options();
  o.ransac_confidence = 1;
  CHECK_THROWS_AS(fit_sphere(pts, o), agrimot::InvalidArgument);
  o = ransac_options();
  o.min_radius = 0.1;
  o.max_radius = 0.05;
  CHECK_THROWS_AS(fit_sphere(pts, o), agrimot::InvalidArgument);
  o = SphereFitOptions{};
  o.max_iterations = -1;
  CHECK_THROWS_AS(fit_sphere(pts, o), agrimot::InvalidArgument);
}

namespace {

std::vector<Eigen::Vector3f> to_float(const std::vector<Vector3d>& pts) {
  std::vector<Eigen::Vector3f> out;
  for (const Vector3d& p : pts) out.push_back(p.cast<float>());
  return out;
}

}  // namespace

TEST_CASE("fit_sphere on float points: computed in float, within float rounding of the sphere",
          "[perception][sphere_fit]") {
  std::mt19937_64 rng(11);
  const Vector3d c = centre_at(0.4);
  // Float rounds a point 0.4 m away to about 3e-8 m; the fit amplifies that by the cap's
  // conditioning, so a noise-free 30 % cap is asked for the sphere to 1e-5 m.
  const std::vector<Eigen::Vector3f> exact = to_float(sample_cap(c, 0.02, 0.3, 200, 0, rng));
  for (const SphereFitOptions& o : {SphereFitOptions{}, range_options()}) {
    const agrimot::SphereFitf fit = fit_sphere(exact, o);
    REQUIRE(fit.ok());
    CHECK((fit.center.cast<double>() - c).norm() < 1e-5);
    CHECK(fit.radius == Approx(0.02).margin(1e-5));
    CHECK(fit.inliers.size() == exact.size());
    CHECK(fit.center_cov.allFinite());
  }
  // 1 mm range noise and 20 % leaf points, RANSAC: the double fit's 3 mm bound holds.
  std::vector<Vector3d> noisy = sample_cap(c, 0.025, 0.6, 800, 0.001, rng);
  for (const Vector3d& p : sample_leaf(c, 0.025, 0.025, 0.01, 200, rng)) noisy.push_back(p);
  const agrimot::SphereFitf robust = fit_sphere(to_float(noisy), ransac_options());
  REQUIRE(robust.ok());
  CHECK((robust.center.cast<double>() - c).norm() < 0.003);
  CHECK(robust.radius == Approx(0.025).margin(0.003));
  CHECK(robust.inliers.size() < noisy.size());
}

TEST_CASE("fit_sphere on float points: degenerate sets and bad input as for double",
          "[perception][sphere_fit]") {
  std::vector<Eigen::Vector3f> circle;
  for (int k = 0; k < 12; ++k) {
    const double phi = 2 * agrimot_test::pi * k / 12;
    circle.push_back(
        Vector3d(0.1 + 0.03 * std::cos(phi), -0.2 + 0.03 * std::sin(phi), 0.5).cast<float>());
  }
  // In float the circle's flatness is only resolved to rounding: a tolerance above float's.
  SphereFitOptions o;
  o.degeneracy_tolerance = 1e-6;
  CHECK(fit_sphere(circle, o).status == SphereFitStatus::coplanar);
  CHECK(fit_sphere(std::vector<Eigen::Vector3f>(3, Eigen::Vector3f(0, 0, 1))).status ==
        SphereFitStatus::too_few_points);
  circle[4].x() = std::numeric_limits<float>::quiet_NaN();
  CHECK_THROWS_AS(fit_sphere(circle), agrimot::InvalidArgument);
}
