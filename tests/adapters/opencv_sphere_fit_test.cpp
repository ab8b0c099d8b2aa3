#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "agrimot/opencv/sphere_fit.hpp"
#include "agrimot/perception/sphere_fit.hpp"

using agrimot::opencv::fit_sphere_svd;

namespace {

constexpr double kPi = 3.14159265358979323846;

/// Points on the camera-facing cap (polar angle below `cap` from −z) of a sphere, with Gaussian
/// noise of `sigma` along each axis.
std::vector<Eigen::Vector3d> cap_points(const Eigen::Vector3d& center, double radius, double cap,
                                        double sigma, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<Eigen::Vector3d> pts;
  for (int i = 0; i < n; ++i) {
    const double theta = cap * std::sqrt(unit(rng));
    const double phi = 2 * kPi * unit(rng);
    const Eigen::Vector3d dir(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              -std::cos(theta));
    pts.push_back(center + radius * dir + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return pts;
}

}  // namespace

TEST_CASE("cv::solve fits points on a sphere exactly", "[opencv][sphere]") {
  // A 3.5 cm tomato 0.8 m in front of the camera, half of it visible.
  const Eigen::Vector3d center(0.05, -0.02, 0.8);
  const auto pts = cap_points(center, 0.035, kPi / 2, 0, 200, 1);
  const auto fit = fit_sphere_svd(pts);
  REQUIRE(fit.ok);
  CHECK((fit.center - center).norm() < 1e-12);
  CHECK(fit.radius == Approx(0.035).margin(1e-12));
  CHECK(fit.rms < 1e-12);
}

TEST_CASE("cv::solve and the core's algebraic fit agree; the geometric fit stays close",
          "[opencv][sphere]") {
  const Eigen::Vector3d center(-0.1, 0.03, 0.65);
  for (unsigned seed = 1; seed <= 5; ++seed) {
    CAPTURE(seed);
    const auto pts = cap_points(center, 0.03, kPi / 3, 0.0005, 300, seed);
    const auto cv_fit = fit_sphere_svd(pts);
    REQUIRE(cv_fit.ok);
    agrimot::SphereFitOptions algebraic_only;
    algebraic_only.max_iterations = 0;
    const auto core = agrimot::fit_sphere(pts, algebraic_only);
    REQUIRE(core.ok());
    CHECK((cv_fit.center - core.center).norm() < 1e-9);
    CHECK(cv_fit.radius == Approx(core.radius).margin(1e-9));
    // Refinement moves the centre by about the noise level, not more.
    const auto geometric = agrimot::fit_sphere(pts);
    REQUIRE(geometric.ok());
    CHECK((cv_fit.center - geometric.center).norm() < 0.003);
    CHECK(geometric.rms <= cv_fit.rms + 1e-12);  // the geometric fit minimises this rms
  }
}

TEST_CASE("degenerate and bad input to the cv::solve fit", "[opencv][sphere]") {
  const auto pts = cap_points({0, 0, 1}, 0.03, 1.0, 0, 3, 2);
  CHECK_FALSE(fit_sphere_svd(pts).ok);  // 3 points
  std::vector<Eigen::Vector3d> planar;
  for (int i = 0; i < 20; ++i) planar.emplace_back(std::cos(i), std::sin(i), 2.0);
  CHECK_FALSE(fit_sphere_svd(planar).ok);
  CHECK_FALSE(fit_sphere_svd(std::vector<Eigen::Vector3d>(10, Eigen::Vector3d(1, 2, 3))).ok);
  auto with_nan = cap_points({0, 0, 1}, 0.03, 1.0, 0, 10, 3);
  with_nan[4].y() = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(fit_sphere_svd(with_nan), Catch::Contains("point 4"));
}
